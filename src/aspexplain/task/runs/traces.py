"""The STRIPS runs from one start, made only as far as they are asked (strips.StripsRuns)."""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from typing import Protocol


class _Runs(Protocol):
    """What the traces read of the STRIPS runs."""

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
