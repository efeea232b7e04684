"""The task with its atoms numbered: literals as integers, states as bits.

Literals are integers: atom i is 2i (true) and 2i+1 (false), so x ^ 1 negates x. The runs of
each semantics (strips.py, adl.py) hold their literals as bits of one Python int, so that
testing and applying a step are a few and/or operations. The numbering here, the steps'
preconditions and effects as literals and the plan's states, is what they share.
"""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Iterable

from aspexplain.task.model import Fact, Task


def bits_of(literals: Iterable[int]) -> int:
    bits = 0
    for literal in literals:
        bits |= 1 << literal
    return bits


def ones(bits: int) -> list[int]:
    """The literals in `bits`, lowest first; the cost is per literal, not per bit of `bits`."""
    literals = []
    while bits:
        low = bits & -bits
        literals.append(low.bit_length() - 1)
        bits ^= low
    return literals


class Numbered:
    """The task with atoms numbered, so that states and runs are sets of small integers: what
    every semantics' runs share (strips.StripsRuns, adl.AdlRuns)."""

    def __init__(self, task: Task) -> None:
        self.task = task
        self.atoms = list(task.atoms)
        index = {atom: i for i, atom in enumerate(self.atoms)}
        self.fact_of = [Fact(a, positive) for a in self.atoms for positive in (True, False)]
        self.literal_of = {fact: i for i, fact in enumerate(self.fact_of)}
        self.pre = [tuple(self.literal_of[f] for f in s.precondition) for s in task.steps]
        self.eff = [tuple(self.literal_of[f] for f in s.effects()) for s in task.steps]
        self.undone = [tuple(literal ^ 1 for literal in eff) for eff in self.eff]
        self.goal = tuple(self.literal_of[f] for f in task.goal)
        self.goal_set = frozenset(self.goal)
        self.n = len(task.steps)
        self.last_producer = [-1] * (2 * len(self.atoms))
        self.consumers: list[list[int]] = [[] for _ in range(2 * len(self.atoms))]
        self.achievers: list[list[int]] = [[] for _ in range(2 * len(self.atoms))]
        for j in range(self.n):
            for literal in self.eff[j]:
                self.last_producer[literal] = j
                self.achievers[literal].append(j)
            for literal in self.pre[j]:
                self.consumers[literal].append(j)
        true = {index[a] for a in task.init}
        self.init = {2 * i + (i not in true) for i in range(len(self.atoms))}
        self.pre_bits = [bits_of(pre) for pre in self.pre]
        self.eff_bits = [bits_of(eff) for eff in self.eff]
        everything = (1 << 2 * len(self.atoms)) - 1
        self.keep_bits = [everything ^ bits_of(undone) for undone in self.undone]
        # both literals of every atom a step writes: what a run can no longer read from start
        self.touched_bits = [bits_of(e for literal in eff for e in (literal, literal ^ 1))
                             for eff in self.eff]
        self.goal_bits = bits_of(self.goal)
        # the goal literals by their last producer: which are missing first (decisions._Step)
        self.goal_by_last = sorted({(self.last_producer[g], g) for g in self.goal})
    def states_backwards(self) -> Iterable[tuple[int, set[int], int]]:
        """(t, s_t, s_t as bits) for t = n-1 down to 0; the set is reused, so copy what you
        keep."""
        state = set(self.init)
        changes: list[list[int]] = []
        for j in range(self.n):
            changed = [literal for literal in self.eff[j] if literal not in state]
            for literal in changed:
                state.discard(literal ^ 1)
                state.add(literal)
            changes.append(changed)
        bits = bits_of(state)
        for t in reversed(range(self.n)):
            for literal in changes[t]:
                state.discard(literal)
                state.add(literal ^ 1)
                bits ^= 1 << literal | 1 << (literal ^ 1)
            yield t, state, bits

    def first_consumer_after(self, literal: int, t: int) -> int:
        """The first step after t with `literal` as a precondition; n for the goal, else n+1."""
        consumers = self.consumers[literal]  # sorted, as built in plan order
        i = bisect_right(consumers, t)
        if i < len(consumers):
            return consumers[i]
        return self.n if literal in self.goal_set else self.n + 1

    def first_reader_after(self, literal: int, t: int) -> int:
        """The first step after t that reads the atom of `literal` either way (n: the goal,
        n+1: nothing reads it)."""
        return min(self.first_consumer_after(literal, t),
                   self.first_consumer_after(literal ^ 1, t))
