"""A progress bar on stderr for long runs, shown only when stderr is a terminal."""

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
        self.enabled = self.stream.isatty()
        self.started = time.monotonic()
        self.drawn = False

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled or time.monotonic() - self.started < SHOW_AFTER_SECONDS:
            return
        filled = WIDTH * done // max(total, 1)
        percent = 100 * done // max(total, 1)
        self.stream.write(f"\raspexplain: deciding [{'#' * filled}{'.' * (WIDTH - filled)}] "
                          f"{percent:3d}%")
        self.stream.flush()
        self.drawn = True

    def __enter__(self) -> ProgressBar:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        if self.drawn:
            self.stream.write("\r" + " " * (WIDTH + 30) + "\r")
            self.stream.flush()
