"""Progress on standard error for long runs: one line that names the phase (reading,
grounding, deciding, links, words, writing, ...), with a bar where the phase knows its total.

The line is drawn by tqdm, the progress bar Python users know. tqdm rather than rich: it is one
small package with no dependencies of its own (rich brings pygments and markdown-it, and costs
start-up time), it draws exactly this one line, and it reads its width and encoding from the
stream. It is a runtime dependency beside clingo (issue 23: a maintained library rather than
a hand-written bar, on every install); where it cannot be imported the run is the same, with
no line.

Drawn only when standard error is a terminal, and only once the run has taken a second, so
short runs and every redirected or piped stderr get nothing. Standard error may be closed
(`2>&-`: `sys.stderr` is None) or fail while the run goes on (its terminal went away); the line
is only a courtesy, so it then draws nothing rather than end the run (issue 26).

`ASPEXPLAIN_PROGRESS_AFTER` (seconds) changes that second, for the tests, which run on a
pseudo-terminal with 0 rather than wait for a run to be slow.

A phase that knows its total (deciding) updates the bar; one that does not (grounding runs in
one call) still shows its name and the seconds it has taken: a ticker thread redraws the line
four times a second.
"""

from __future__ import annotations

import contextlib
import os
import sys
import time
from collections.abc import Iterator
from types import TracebackType
from typing import Any, TextIO

SHOW_AFTER_SECONDS = 1.0
TICK_SECONDS = 0.25
DRAW_EVERY_SECONDS = 0.1  # an update (done, total) redraws the line at most this often
_WITH_TOTAL = "aspexplain: {desc} {percentage:3.0f}%|{bar:30}| {elapsed}"
_WITHOUT_TOTAL = "aspexplain: {desc} {elapsed}"

_ACTIVE: list[Progress] = []  # the run's progress, so that a warning can clear its line first


class _Guarded:
    """A stream that stops writing, and never raises, once a write to it failed."""

    def __init__(self, stream: TextIO) -> None:
        self.stream = stream
        self.broken = False

    @property
    def encoding(self) -> str:
        return getattr(self.stream, "encoding", None) or "ascii"

    def write(self, text: str) -> int:
        if not self.broken:
            try:
                self.stream.write(text)
            except (OSError, ValueError, UnicodeError):
                self.broken = True
        return len(text)

    def flush(self) -> None:
        if not self.broken:
            try:
                self.stream.flush()
            except (OSError, ValueError):
                self.broken = True


class Progress:
    """The run's progress line. `phase(name, total)` is a context manager for each phase;
    calling the object with (done, total) updates the current phase's bar (the `progress`
    callback of `explain_task`). Off a terminal, or without tqdm, it does nothing."""

    def __init__(self, stream: TextIO | None = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = (self.stream is not None and _is_terminal(self.stream)
                        and _tqdm() is not None)
        self.started = time.monotonic()
        self.after = _show_after()
        self.name = ""
        self.done = 0
        self.total: int | None = None
        self.bar: Any = None
        self.drawn = 0.0  # when the line was last drawn
        # off a terminal nothing is drawn and no ticker runs: threading is not even imported
        # (a few milliseconds of every short run's start-up)
        self.lock: contextlib.AbstractContextManager[Any] = contextlib.nullcontext()
        self.stop: Any = None
        self.ticker: Any = None
        if self.enabled:
            import threading

            self.lock, self.stop = threading.Lock(), threading.Event()

    def __enter__(self) -> Progress:
        if self.enabled:
            import threading

            _ACTIVE.append(self)
            self.ticker = threading.Thread(target=self._tick, name="aspexplain-progress",
                                           daemon=True)
            self.ticker.start()
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        if not self.enabled:
            return
        self.stop.set()
        if self.ticker is not None:
            self.ticker.join()
        with self.lock:
            if self.bar is not None:
                self.bar.close()  # leave=False: the line is cleared
                self.bar = None
        _ACTIVE.remove(self)

    @contextlib.contextmanager
    def phase(self, name: str, total: int | None = None,
              shown: bool = True) -> Iterator[Progress]:
        """Show `name` while the block runs (and `total`'s bar, when it is known); not
        `shown`: no line meanwhile (the output goes to the same terminal)."""
        with self.lock:
            self.name, self.done, self.total = (name if shown else ""), 0, total
            if shown:
                self._draw(new_phase=True)
            elif self.bar is not None:
                self.bar.clear()
        yield self

    def writing(self, output: TextIO | None) -> contextlib.AbstractContextManager[Progress]:
        """The "writing" phase, its line not shown when `output` is a terminal (the same one,
        as a rule: the line would land in the middle of the output)."""
        return self.phase("writing", shown=output is None or not _is_terminal(output))

    def __call__(self, done: int, total: int) -> None:
        with self.lock:
            self.done, self.total = done, total
            if time.monotonic() - self.drawn >= DRAW_EVERY_SECONDS:  # else the ticker will
                self._draw()

    def clear(self) -> None:
        """Take the line away (a warning is about to be written); the ticker draws it again."""
        with self.lock:
            if self.bar is not None:
                self.bar.clear()

    def _tick(self) -> None:
        while not self.stop.wait(TICK_SECONDS):
            with self.lock:
                self._draw()

    def _draw(self, new_phase: bool = False) -> None:
        """Draw the line (the lock held): not before the run has taken a second."""
        if not self.enabled or not self.name:
            return
        if self.bar is None:
            if time.monotonic() - self.started < self.after:
                return
            self.bar = _tqdm()(file=_Guarded(self.stream), leave=False, dynamic_ncols=True,
                               mininterval=0, bar_format=_WITHOUT_TOTAL, desc=self.name)
            new_phase = True
        if new_phase:
            self.bar.set_description_str(self.name, refresh=False)
            self.bar.reset(total=self.total)
        self.bar.bar_format = _WITHOUT_TOTAL if self.total is None else _WITH_TOTAL
        if self.total is not None:
            self.bar.total = max(self.total, 1)
            self.bar.n = min(self.done, self.bar.total)
        self.bar.refresh()
        self.drawn = time.monotonic()


def clear_line() -> None:
    """Before a line is written to stderr: take the progress line away, if one is drawn."""
    for progress in _ACTIVE:
        progress.clear()


def _show_after() -> float:
    """The seconds a run takes before its line is drawn (ASPEXPLAIN_PROGRESS_AFTER)."""
    try:
        return max(0.0, float(os.environ.get("ASPEXPLAIN_PROGRESS_AFTER", SHOW_AFTER_SECONDS)))
    except ValueError:
        return SHOW_AFTER_SECONDS


def _tqdm() -> Any:
    """tqdm's bar class, or None when tqdm is not installed (the `progress` extra)."""
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm


def _is_terminal(stream: TextIO) -> bool:
    """Whether `stream` is a terminal; a closed or odd stream is not."""
    try:
        return stream.isatty()
    except (OSError, ValueError, AttributeError):
        return False
