"""A wall-clock limit for one explanation (`--timeout`), shared by every phase that can be long.

The work after the demander search (links, words) cannot be skipped, and grounding a program in
clingo cannot be interrupted. So the search stops early enough to leave room for the links, and
a grounding is started only when its estimated cost fits. The estimates are linear in the size
of the instance; the constant was measured on the largest inputs of the benchmark (hanoi with
2,559 steps grounds link_windows.lp at about 50 microseconds per instance line).

The limit counts from the start of the command. What comes before the search (grounding the
plan's steps, quantifiers expanded; writing the instance; compiling the ADL formulas) grows
with the input, not with what is decided, and has nothing to show when it is cut: it polls
the deadline every POLL_EVERY units of work (`Deadline.poll`), and stops the run with a
TimeLimitError. A small task never reaches a poll, so it is always prepared in full.

The phases themselves (reading, grounding, deciding, ...) are named to whoever shows the run's
progress through a `Phase`: a callable that takes the phase's name and gives the context
manager the phase runs in (the command line's is show/progress.py's; `no_phase` shows nothing).
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from contextlib import AbstractContextManager

from aspexplain.errors import TimeLimitError

Phase = Callable[[str], AbstractContextManager[object]]


def no_phase(name: str) -> AbstractContextManager[object]:
    """A phase of the run that shows nothing: the default where a caller may show progress."""
    return contextlib.nullcontext()


SECONDS_PER_INSTANCE_LINE = 50e-6
# the links and words of each demander found (visitall, 4,482 steps: 144,000 demanders cost
# 9.8 s of links and 2.8 s of words)
SECONDS_PER_DEMANDER = 90e-6
# how far a phase that cannot be interrupted may run past the deadline: half of the one second
# the CLI promises beyond --timeout, the other half being the links and words
GROUNDING_SLACK = 0.5
# units of work (bindings of a quantifier, formula nodes, instance lines) between two looks at
# the clock before the search: a few milliseconds of work, a negligible cost per look
POLL_EVERY = 4096


def grounding_estimate(program: str) -> float:
    """Seconds that grounding an encoding on this program (instance facts) is expected to take."""
    return SECONDS_PER_INSTANCE_LINE * program.count("\n")


class Deadline:
    """A wall-clock limit (None: no limit)."""

    def __init__(self, seconds: float | None) -> None:
        self.seconds = seconds
        self.end = None if seconds is None else time.monotonic() + seconds
        self._work = 0

    def left(self) -> float | None:
        return None if self.end is None else self.end - time.monotonic()

    def passed(self) -> bool:
        left = self.left()
        return left is not None and left <= 0

    def _over(self) -> bool:
        """Whether the limit itself has passed: a reserving deadline's room is left for the
        links after the search, and the work before the search may use it (its estimate is
        of the search's end, not of the time the links will take)."""
        return self.end is not None and self.end <= time.monotonic()

    def affords(self, seconds: float) -> bool:
        """Whether work that takes `seconds` and cannot be interrupted may start now."""
        left = self.left()
        return left is None or left + GROUNDING_SLACK >= seconds

    def check(self, doing: str) -> None:
        """Stop the run (TimeLimitError) if the deadline has passed, `doing` saying where:
        for work before anything is decided, which has nothing to show when it is cut."""
        if self._over():
            raise self._stop(f"was reached while {doing}")

    def poll(self, work: int, doing: Callable[[], str]) -> None:
        """`check` once every POLL_EVERY units of `work` done since the last look; `doing`
        is called only to word the message."""
        if self.end is None:
            return
        self._work += work
        if self._work >= POLL_EVERY:
            self._work = 0
            if self._over():
                raise self._stop(f"was reached while {doing()}")

    def starting(self, work: int, seconds_per_unit: float, doing: str) -> None:
        """Before `work` units that cannot be polled (one call into Python's compiler): stop
        the run if they are many (POLL_EVERY or more) and would end past the limit and its
        slack. Little work always starts, as a poll would let it."""
        if self.end is None or work < POLL_EVERY:
            return
        if self.end + GROUNDING_SLACK - time.monotonic() < work * seconds_per_unit:
            raise self._stop(f"leaves too little time for {doing}")

    def _stop(self, what: str) -> TimeLimitError:
        return TimeLimitError(f"the time limit of {self.seconds or 0:g} s {what}, before "
                              "anything was decided (a larger --timeout gives the run more time)")

    def earlier(self, seconds: float) -> Deadline:
        """This deadline moved `seconds` earlier (no limit stays no limit)."""
        moved = Deadline(None)
        moved.seconds = self.seconds
        moved.end = None if self.end is None else self.end - seconds
        return moved

    def reserving(self, room: Callable[[], float]) -> Deadline:
        """This deadline moved earlier by `room()`, asked anew at every look: room for work
        that comes after and grows with what is found before it."""
        return _Reserving(self.seconds, self.end, room)


class _Reserving(Deadline):
    def __init__(self, seconds: float | None, end: float | None,
                 room: Callable[[], float]) -> None:
        super().__init__(None)
        self.seconds, self.end, self.room = seconds, end, room

    def left(self) -> float | None:
        return None if self.end is None else self.end - self.room() - time.monotonic()
