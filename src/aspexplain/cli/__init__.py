"""The command line: `aspexplain COMMAND ...` (the console script and `python -m aspexplain`).

Takes the arguments. Gives the output on standard output, one line per error on standard
error, and the exit code (exitcodes.py). parser.py builds the parser and its help, usage.py
refuses the options that do not go together, run.py reads the inputs and runs the command,
why.py and words.py run `why`/`minimize` and the wording commands.

Public surface: main.
"""

from aspexplain.cli.run import main

__all__ = ["main"]
