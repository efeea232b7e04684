"""What the deciders decided: demanders, superfluous steps, what was left undecided, and how."""

from __future__ import annotations

from collections import Counter

from aspexplain.task.model import Fact

# The ways a question (a demander question, or whether a step is superfluous) gets settled:
# the sound tests (relevance; a relaxed run that refutes; a greedy run that witnesses; the
# necessity fixpoint), a witness the search found for another question (reuse.py), the search.
PATHS = ("relevance", "relaxed", "greedy", "necessity", "reuse", "search")


class Decisions:
    """What was decided: demanders and superfluous steps, and the questions left undecided.
    Filled in as they are decided (the deadline may look at them meanwhile).

    `paths` counts the questions each of PATHS settled, for the tests and benchmarks that
    must know which code paths a plan took; it is not part of what was decided, so two
    Decisions that differ only there are equal. The relaxed count leaves out the questions
    that the bound on the last producer refutes in bulk (_Step.worth_asking)."""

    def __init__(self) -> None:
        self.demanders: set[tuple[Fact, int]] = set()
        self.superfluous_steps: set[int] = set()
        self.undecided: set[tuple[Fact, int]] = set()
        self.undecided_steps: set[int] = set()
        self.unexamined_steps: set[int] = set()
        self.paths: Counter[str] = Counter()

    def _decided(self) -> dict[str, object]:
        return {k: v for k, v in vars(self).items() if k != "paths"}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Decisions) and self._decided() == other._decided()

    __hash__ = None  # type: ignore[assignment]  # it changes as questions are decided

    def __repr__(self) -> str:
        return f"Decisions({', '.join(f'{k}={v!r}' for k, v in self._decided().items())})"
