"""Regenerate the examples' golden outputs: run deliberately, then review the diff like code.

    python tests/update_goldens.py
"""

from __future__ import annotations

import sys

from conftest import EXAMPLES, run_cli
from test_examples import RUNS


def main() -> int:
    for folder, problem, expected in RUNS.values():
        path = EXAMPLES / folder
        result = run_cli("explain", str(path / "domain.pddl"), str(path / problem),
                         str(path / "plan"), "--format", "json")
        if result.returncode != 0:
            print(result.stderr, file=sys.stderr)
            return 1
        (path / expected).write_text(result.stdout)
        print(f"wrote {(path / expected).relative_to(EXAMPLES.parent)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
