"""A wall-clock limit for one explanation (`--timeout`), shared by every phase that can be long.

The work after the demander search (links, words) cannot be skipped, and grounding a program in
clingo cannot be interrupted. So the search stops early enough to leave room for the links, and
a grounding is started only when its estimated cost fits. The estimates are linear in the size
of the instance; the constant was measured on the largest inputs of the benchmark (hanoi with
2,559 steps grounds link_windows.lp at about 50 microseconds per instance line).
"""

from __future__ import annotations

import time
from collections.abc import Callable

SECONDS_PER_INSTANCE_LINE = 50e-6
# the links and words of each demander found (visitall, 4,482 steps: 144,000 demanders cost
# 9.8 s of links and 2.8 s of words)
SECONDS_PER_DEMANDER = 90e-6
# how far a phase that cannot be interrupted may run past the deadline: half of the one second
# the CLI promises beyond --timeout, the other half being the links and words
GROUNDING_SLACK = 0.5


def grounding_estimate(program: str) -> float:
    """Seconds that grounding an encoding on this program (instance facts) is expected to take."""
    return SECONDS_PER_INSTANCE_LINE * program.count("\n")


class Deadline:
    """A wall-clock limit (None: no limit)."""

    def __init__(self, seconds: float | None) -> None:
        self.end = None if seconds is None else time.monotonic() + seconds

    def left(self) -> float | None:
        return None if self.end is None else self.end - time.monotonic()

    def passed(self) -> bool:
        left = self.left()
        return left is not None and left <= 0

    def affords(self, seconds: float) -> bool:
        """Whether work that takes `seconds` and cannot be interrupted may start now."""
        left = self.left()
        return left is None or left + GROUNDING_SLACK >= seconds

    def earlier(self, seconds: float) -> Deadline:
        """This deadline moved `seconds` earlier (no limit stays no limit)."""
        moved = Deadline(None)
        moved.end = None if self.end is None else self.end - seconds
        return moved

    def reserving(self, room: Callable[[], float]) -> Deadline:
        """This deadline moved earlier by `room()`, asked anew at every look: room for work
        that comes after and grows with what is found before it."""
        return _Reserving(self.end, room)


class _Reserving(Deadline):
    def __init__(self, end: float | None, room: Callable[[], float]) -> None:
        super().__init__(None)
        self.end, self.room = end, room

    def left(self) -> float | None:
        return None if self.end is None else self.end - self.room() - time.monotonic()
