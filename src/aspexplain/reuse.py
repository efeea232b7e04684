"""Witnesses reused: the kept steps of one answer, tried greedily on other questions.

Where the sound tests of decisions.py leave a question open, the search finds a witness for
it: the kept steps, a subsequence of the steps after the question's step that reaches the
goal. Questions of the same step, and of earlier steps, often have a witness close to one
already found (termes: the same detour left out, from a state that differs in one fact). So
before and during the search, a witness K found for one question is tried on the others:

- The greedy run over K runs the steps of K after the question's step in order, skipping any
  that is not applicable, from the question's start (s_t with the fact negated; s_t itself
  for the droppability question). If it reaches the goal, the steps it ran are a subsequence
  of the steps after t that does: the answer is yes, exactly as the search would have said.
- A question that no tried witness settles goes to the search as before, so a no is still
  only ever said by the search (or by the sound refutations before it).

Only a few of the latest witnesses are tried (`RECENT`): on termes p04 trying 4 left 420 of
1,639 yes answers to the search, trying 8 left 382 but cost more Python time than the 38
models it saved.
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Callable, Iterable, Sequence
from typing import Protocol

from aspexplain.solver import Question
from aspexplain.task import Fact

RECENT = 4


class Runs(Protocol):
    """What the pool needs of the numbered task (decisions._Literals)."""

    literal_of: dict[Fact, int]

    def greedy_over(self, steps: Sequence[int]) -> Callable[[int, int], bool]: ...


class WitnessPool:
    """The latest witnesses found, and the start state (as bits) of each step asked about."""

    def __init__(self, lits: Runs) -> None:
        self.lits = lits
        self.states: dict[int, int] = {}
        # each: the kept steps, and the greedy run over them (from a start, at an index)
        self.recent: list[tuple[tuple[int, ...], Callable[[int, int], bool]]] = []

    def start(self, question: Question) -> int:
        fact, t = question
        bits = self.states[t]
        if fact is None:
            return bits
        literal = self.lits.literal_of[fact]
        return (bits & ~(1 << literal)) | 1 << (literal ^ 1)

    def witnesses(self, question: Question,
                  witness: tuple[tuple[int, ...], Callable[[int, int], bool]]) -> bool:
        """Whether the greedy run over a witness's kept steps (those after the question's
        step) reaches the goal from the question's start."""
        kept, run = witness
        return run(self.start(question), bisect_right(kept, question[1]))

    def settle(self, questions: Sequence[Question]) -> set[Question]:
        """The questions (of one step) that one of the latest witnesses settles as yes."""
        recent = self.recent[::-1]
        return {q for q in questions if any(self.witnesses(q, w) for w in recent)}

    def found(self, kept: tuple[int, ...], others: Iterable[Question]) -> set[Question]:
        """Keep a witness the search found; return which of `others` it witnesses too."""
        witness = (kept, self.lits.greedy_over(kept))
        self.recent.append(witness)
        del self.recent[:-RECENT]
        return {q for q in others if self.witnesses(q, witness)}
