"""`python -m aspexplain`."""

import sys

from aspexplain.cli.run import main

if __name__ == "__main__":
    sys.exit(main())
