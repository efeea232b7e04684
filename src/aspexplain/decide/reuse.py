"""Witnesses reused: the kept steps of one answer, tried on other questions.

Where the sound tests of decisions.py leave a question open, the search finds a witness for
it: the kept steps, a subsequence of the steps after the question's step that reaches the
goal. Questions of the same step, and of earlier steps, often have a witness close to one
already found (termes: the same detour left out, from a state that differs in one fact). So
before and during the search, a witness K found for one question q is tried on others:

- Same reads. The run of K from q's start reads some start literals before any step of K
  writes them (the preconditions of its steps, and the goal). A question whose start agrees
  with q's on all of those runs K the same way, step by step, to the goal: yes. This costs one
  and/or per question, so it is tried on every open question of q's step.
- Greedy run. The greedy run over K runs the steps of K after the question's step in order,
  skipping any that is not applicable, from the question's start (s_t with the fact negated;
  s_t itself for the droppability question). If it reaches the goal, the steps it ran are a
  subsequence of the steps after t that does: yes. It costs a run over K, made for all the
  tried questions of a step at once (Runs.greedy_over), and it is tried on at most
  `TRIED` questions per witness found, and with the `RECENT` latest witnesses on the
  questions of each step before the search starts on it, those found for a question at most
  `REACH` steps after it (the greedy run leaves out the steps in between; on termes p04, 798
  of the 802 questions settled so had a witness from 1 to 4 steps after theirs, while a third
  of the runs tried were with witnesses from further away). Before that run, the same reads
  test is tried too (one and/or): the steps of K all come after the question's step.

A question that no tried witness settles goes to the search as before, so a no is still only
ever said by the search (or by the sound refutations before it). On termes p04 the search
finds 624 models for its 1,701 yes answers (`benchmarks/run.py`, the models column), where it
found one per yes answer before. In trials on termes p04, trying the 8 latest witnesses
instead of 4 saved about 40 models but cost more Python time than they did (before the runs
were made together); same reads found 85% of what the greedy run found among one step's
questions.
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Callable, Iterable, Sequence
from typing import NamedTuple

from aspexplain.solve.questions import Question
from aspexplain.task.runs import GreedyRuns, Runs

RECENT = 4
TRIED = 64
REACH = 4


class _Witness(NamedTuple):
    step: int  # the step of the question it was found for: kept holds only later steps
    kept: tuple[int, ...]
    start: int  # the start it was found from
    read: int  # the start literals its run reads before writing them
    # the greedy runs over kept from the starts base ^ flips[q], at an index: a mask of those
    # that reach the goal (Runs.greedy_over)
    run: GreedyRuns


class WitnessPool:
    """The latest witnesses found, and the start state (as bits) of each step asked about;
    `reused` counts the questions they settled (Decisions.paths)."""

    def __init__(self, lits: Runs) -> None:
        self.lits = lits
        self.states: dict[int, int] = {}
        self.recent: list[_Witness] = []
        self.reused = 0

    def start(self, question: Question) -> int:
        fact, t = question
        bits = self.states[t]
        if fact is None:
            return bits
        literal = self.lits.literal_of[fact]
        return (bits & ~(1 << literal)) | 1 << (literal ^ 1)

    def greedy(self, questions: Sequence[Question], witness: _Witness) -> set[Question]:
        """Which of the questions (all of one step) the greedy run over a witness's kept
        steps (those after that step) takes to the goal from the question's start: one
        run of them all at once."""
        if not questions:
            return set()
        base = self.states[questions[0][1]]
        reached = witness.run(base, [self.start(q) ^ base for q in questions],
                              bisect_right(witness.kept, questions[0][1]))
        return {q for i, q in enumerate(questions) if reached >> i & 1}

    def settle(self, questions: Sequence[Question],
               late: Callable[[], bool] = lambda: False) -> set[Question]:
        """The questions (the search asks one step's) that one of the latest witnesses
        settles as yes; once `late()` says so (it is asked before each witness's runs), the
        rest are left to the search."""
        yes = self._settle(questions, late)
        self.reused += len(yes)
        return yes

    def _settle(self, questions: Sequence[Question], late: Callable[[], bool]) -> set[Question]:
        by_step: dict[int, list[Question]] = {}
        for question in questions:
            by_step.setdefault(question[1], []).append(question)
        yes: set[Question] = set()
        for t, asked in by_step.items():
            reach = min(REACH, self.lits.reuse_reach)
            recent = [w for w in reversed(self.recent) if t <= w.step <= t + reach]
            starts = {q: self.start(q) for q in asked}
            yes.update(q for q in asked
                       if any(not (starts[q] ^ w.start) & w.read for w in recent))
            for w in recent:
                if late():
                    return yes
                yes |= self.greedy([q for q in asked if q not in yes], w)
        return yes

    def found(self, question: Question, kept: tuple[int, ...],
              others: Iterable[Question]) -> set[Question]:
        """Keep the witness the search found for `question`; return which of `others` (of
        the same step) it witnesses too."""
        start = self.start(question)
        t = question[1]
        witness = _Witness(t, kept, start, self.lits.greedy_reads(start, kept, t)[1],
                           self.lits.greedy_over(kept, t))
        self.recent.append(witness)
        del self.recent[:-RECENT]
        yes: set[Question] = set()
        tried: list[Question] = []
        for other in others:
            if not (self.start(other) ^ start) & witness.read:
                yes.add(other)
            elif len(tried) < TRIED:
                tried.append(other)
        yes |= self.greedy(tried, witness)
        self.reused += len(yes)
        return yes
