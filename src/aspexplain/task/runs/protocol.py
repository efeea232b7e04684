"""What the deciders ask of a semantics' runs: one interface, one implementation per semantics.

The callers (decide.demanders, decide.superfluous, decide.reuse) are written once against
`Runs` and `StepTests`; strips.StripsRuns and adl.AdlRuns implement them (a new semantics
joins by implementing them too, and runs_for choosing it). Every test the runs make is sound:
a relaxed run that misses the goal refutes, a greedy run that reaches it witnesses, and the
rest is left to the search.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import Protocol

from aspexplain.task.model import Fact

# the greedy runs over a witness's kept steps, from many starts at once: run(base, flips, i)
# runs from each start base ^ flips[q], beginning at kept[i]; bit q of what it returns tells
# whether that run reaches the goal
GreedyRuns = Callable[[int, Sequence[int], int], int]


class StepTests(Protocol):
    """The sound tests of the questions about one step t, from the runs from s_t (`bits`),
    computed once for all of them."""

    t: int
    bits: int
    # whether the later steps reach the goal from s_t itself: True (a greedy run does), False
    # (the relaxed run misses it), None (the search must tell)
    droppable: bool | None

    def worth_asking(self, consumed: set[int], state: set[int]) -> list[int]:
        """The negations (of facts of s_t) that are read later and not refuted in bulk."""
        ...

    def demands(self, negation: int) -> bool | None:
        """Does the fact negation ^ 1, holding before t, demand t? None: search must tell."""
        ...


class Runs(Protocol):
    """A task with its atoms numbered (numbering.Numbered) and the runs over its steps."""

    n: int
    fact_of: list[Fact]
    literal_of: dict[Fact, int]
    pre: list[tuple[int, ...]]  # per step, the literals it reads
    goal: tuple[int, ...]  # the literals the goal reads

    def states_backwards(self) -> Iterable[tuple[int, set[int], int]]:
        """(t, s_t, s_t as bits) for t = n-1 down to 0; the set is reused."""
        ...

    def step(self, bits: int, t: int) -> StepTests:
        """The tests of the questions about step t, whose state s_t is `bits`."""
        ...

    def reaches_goal(self, final: int) -> bool: ...

    def relaxed_final(self, start: int, first: int, skip: int = -1) -> int:
        """The literals of the relaxed run from `start` over steps first.. (never `skip`), or
        enough of them to tell whether it reaches the goal."""
        ...

    def greedy_reaches(self, start: int, first: int, skip: int = -1) -> bool:
        """Whether the greedy run from `start` over steps first.. (never `skip`) reaches the
        goal."""
        ...

    # how many steps after a witness's step its kept steps may be tried as a witness of
    # another step's questions (reuse.py); 0: only the questions of its own step
    reuse_reach: int

    def greedy_over(self, steps: Sequence[int], after: int = -1) -> GreedyRuns:
        """The greedy runs over `steps` (all after step `after`, the witness's), from many
        starts at once (GreedyRuns)."""
        ...

    def greedy_reads(self, start: int, steps: Iterable[int], after: int = -1
                     ) -> tuple[bool, int]:
        """Whether the greedy run over `steps` (all after step `after`) from `start` reaches
        the goal, and the start literals it read before anything overwrote them."""
        ...

    def necessary_steps(self, passed: Callable[[], bool]) -> set[int]:
        """Steps in every valid subsequence of the plan (a sound subset; `passed()` says
        when to stop looking)."""
        ...

    def starts_leaving_out(self) -> Iterator[tuple[int, int, int]]:
        """For t = 0, 1, ...: (relaxed literals, greedy state, first step) from which the
        relaxed and greedy runs that leave out step t start."""
        ...


class _FlippedRuns(Protocol):
    def flipped_relaxed_reaches(self, negation: int) -> bool: ...

    def flipped_greedy_reaches(self, negation: int) -> bool: ...


def by_the_runs(step: _FlippedRuns, negation: int) -> bool | None:
    """The end of `demands` (of every StepTests): no when the relaxed run with the fact
    negated misses the goal, yes when the greedy run reaches it, else None."""
    if not step.flipped_relaxed_reaches(negation):
        return False
    if step.flipped_greedy_reaches(negation):
        return True
    return None
