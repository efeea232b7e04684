"""The STRIPS runs from one start, made only as far as they are asked, and from many starts at
once (strips.StripsRuns)."""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Sequence
from typing import Protocol

from aspexplain.task.model import Atom
from aspexplain.task.runs.numbering import ones
from aspexplain.task.runs.protocol import GreedyRuns


class _Runs(Protocol):
    """What the traces read of the STRIPS runs."""

    atoms: list[Atom]
    pre: list[tuple[int, ...]]
    eff: list[tuple[int, ...]]
    undone: list[tuple[int, ...]]
    goal: tuple[int, ...]
    pre_bits: list[int]
    eff_bits: list[int]
    keep_bits: list[int]

    def made_between(self, first: int, stop: int) -> int: ...


class RelaxedTrace:
    """StripsRuns.relaxed_without's run from s_t. Up to `cut`, the steps after t fire in
    stretches, each from one of `starts` with the literals `held` there and each ended by a
    step that does not fire (`unfired`). From `cut` on it is made step by step, only as far as
    it is asked. before(j) is what it holds before step j (j = n: after the last step); step
    j fired exactly when its preconditions are among those."""

    def __init__(self, lits: _Runs, starts: list[int], held: list[int], unfired: set[int],
                 cut: int, literals: int) -> None:
        self.lits, self.starts, self.held, self.unfired = lits, starts, held, unfired
        self.cut = cut
        self.after = [literals]  # the literals before steps cut, cut + 1, ...: made so far

    def before(self, j: int) -> int:
        if j < self.cut:
            i = bisect_right(self.starts, j) - 1
            return self.held[i] | self.lits.made_between(self.starts[i], j)
        after = self.after
        if j - self.cut >= len(after):
            made = self.cut + len(after) - 1  # the next step to run
            literals = after[-1]
            keep = after.append  # ints are immutable: this keeps a reference, no copy
            for pre, eff in zip(self.lits.pre_bits[made:j], self.lits.eff_bits[made:j],
                                strict=True):
                if pre & literals == pre:
                    literals |= eff
                keep(literals)
        return after[j - self.cut]

    def fired(self, j: int) -> bool:
        """Whether step j (after t) fired."""
        if j < self.cut:
            return j not in self.unfired
        pre = self.lits.pre_bits[j]
        return pre & self.before(j) == pre


class GreedyTrace:
    """The greedy run from `start` over the steps `first`.., made only as far as it is
    asked: before(j) is what it holds before step j (j = n: after the last step), ran(j)
    whether it ran step j, and `steps` the steps it ran so far, in order."""

    def __init__(self, lits: _Runs, start: int, first: int) -> None:
        self.lits, self.first = lits, first
        self.held = [start]  # the literals before steps first, first + 1, ...: made so far
        self.steps: list[int] = []

    def before(self, j: int) -> int:
        held = self.held
        if j - self.first >= len(held):
            made = self.first + len(held) - 1  # the next step to run
            lits, literals, ran = self.lits, held[-1], self.steps.append
            keep = held.append
            for k, pre, eff, kept in zip(range(made, j), lits.pre_bits[made:j],
                                         lits.eff_bits[made:j], lits.keep_bits[made:j],
                                         strict=True):
                if pre & literals == pre:
                    ran(k)
                    literals = (literals & kept) | eff
                keep(literals)
        return held[j - self.first]

    def ran(self, j: int) -> bool:
        self.before(j + 1)
        steps = self.steps
        i = bisect_left(steps, j)
        return i < len(steps) and steps[i] == j


def greedy_over(lits: _Runs, steps: Sequence[int]) -> GreedyRuns:
    """The greedy runs over `steps` (in order), many at once: run(base, flips, i) runs
    from each start base ^ flips[q], beginning at steps[i], and bit q of what it returns
    tells whether that run reaches the goal.

    The runs are held by literal, not by run: each literal has a mask of the runs in
    which it holds, so a step is tested and applied for all of them in a few and/or
    operations on small ints, where one run at a time costs that for each. (The pool of
    reuse.py tries one witness on up to 64 questions of one step, whose starts differ
    from the step's state in one atom each.) Every 16 steps, a run gives up when a goal
    literal is false in it and none of the steps left makes it: no later step can put
    it back, so the run cannot end in the goal."""
    pre = [lits.pre[j] for j in steps]
    eff = [lits.eff[j] for j in steps]
    undone = [lits.undone[j] for j in steps]
    goal, literals = lits.goal, 2 * len(lits.atoms)
    made: set[int] = set()
    stuck: list[tuple[int, ...]] = [()] * (len(steps) + 1)  # at i: goal none of steps[i:] make
    for i in range(len(steps) - 1, -1, -1):
        made.update(eff[i])
        if not i & 15:
            stuck[i] = tuple(g for g in goal if g not in made)

    def run(base: int, flips: Sequence[int], first: int) -> int:
        alive = (1 << len(flips)) - 1
        holds = [0] * literals
        for literal in ones(base):
            holds[literal] = alive
        for q, flip in enumerate(flips):
            for literal in ones(flip):
                holds[literal] ^= 1 << q
        for i in range(first, len(steps)):
            if not i & 15:
                for g in stuck[i]:
                    alive &= holds[g]
                if not alive:
                    return 0
            applies = alive
            for literal in pre[i]:
                applies &= holds[literal]
            if applies:
                for literal in undone[i]:
                    holds[literal] &= ~applies
                for literal in eff[i]:
                    holds[literal] |= applies
        for g in goal:
            alive &= holds[g]
        return alive

    return run
