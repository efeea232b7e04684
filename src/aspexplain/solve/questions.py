"""What the searches are asked: demander questions, and the witnesses reused between them."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Protocol

from aspexplain.task.model import Fact

# A demander question: does `fact` (None: nothing, i.e. is the step droppable) demand `step`?
Question = tuple[Fact | None, int]


class Reuse(Protocol):
    """Witnesses tried on other questions (reuse.WitnessPool): `settle` gives the questions
    (all of one step) a witness found earlier answers yes; `found` keeps the kept steps of a
    witness the search found for a question and gives which of `others` (of the same step)
    they witness too."""

    def settle(self, questions: Sequence[Question],
               late: Callable[[], bool] = lambda: False) -> set[Question]: ...

    def found(self, question: Question, kept: tuple[int, ...],
              others: Iterable[Question]) -> set[Question]: ...
