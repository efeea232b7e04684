"""A progress bar on stderr for long runs, shown only when stderr is a terminal.

Standard error may be closed (`2>&-`: `sys.stderr` is None) or fail while the run goes on;
the bar is only a courtesy, so it then draws nothing rather than end the run (issue 26).
"""

from __future__ import annotations

import sys
import time
from types import TracebackType
from typing import TextIO

SHOW_AFTER_SECONDS = 1.0
WIDTH = 30


class ProgressBar:
    """Call it with (done, total); it draws nothing for the first second, or off a terminal."""

    def __init__(self, stream: TextIO | None = None) -> None:
        self.stream = stream or sys.stderr
        self.enabled = self.stream is not None and _is_terminal(self.stream)
        self.started = time.monotonic()
        self.drawn = False

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled or time.monotonic() - self.started < SHOW_AFTER_SECONDS:
            return
        filled = WIDTH * done // max(total, 1)
        percent = 100 * done // max(total, 1)
        self.drawn = self._draw(f"\raspexplain: deciding [{'#' * filled}{'.' * (WIDTH - filled)}] "
                                f"{percent:3d}%")

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        if self.drawn:
            self._draw("\r" + " " * (WIDTH + 30) + "\r")

    def _draw(self, text: str) -> bool:
        """Write `text` now; if stderr fails (its terminal went away), stop drawing."""
        try:
            self.stream.write(text)
            self.stream.flush()
        except (OSError, ValueError):
            self.enabled = False
            return False
        return True


def _is_terminal(stream: TextIO) -> bool:
    """Whether `stream` is a terminal; a closed or odd stream is not."""
    try:
        return stream.isatty()
    except (OSError, ValueError, AttributeError):
        return False
