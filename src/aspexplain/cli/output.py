"""Standard output, written and flushed at once: a write error is seen where it happens."""

from __future__ import annotations

import sys

STDIN = "-"  # as an input, standard input; as -o, standard output


class OutputError(Exception):
    """Standard output cannot be written (a full disk, a closed pipe): the user's environment."""

    def __init__(self, message: str, error: Exception) -> None:
        super().__init__(message)
        self.error = error


def write(text: str) -> None:
    """Write to stdout and flush now, so a write error is seen here, not at exit."""
    if sys.stdout is None:  # started with standard output closed (>&-)
        raise OutputError("standard output is closed", ValueError("closed"))
    try:
        sys.stdout.write(text)
        sys.stdout.flush()
    except OSError as error:
        raise OutputError(error.strerror or str(error), error) from None
    except UnicodeEncodeError as error:
        raise OutputError(f"standard output's encoding ({error.encoding}) cannot encode "
                           f"{error.object[error.start:error.end]!r}; set PYTHONIOENCODING=utf-8",
                           error) from None
