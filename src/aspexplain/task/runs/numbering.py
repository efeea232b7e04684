"""The task with its atoms numbered: literals as integers, states as bits.

Literals are integers: atom i is 2i (true) and 2i+1 (false), so x ^ 1 negates x. The runs of
each semantics (strips.py, adl.py) hold their literals as bits of one Python int, so that
testing and applying a step are a few and/or operations. The numbering here, the steps'
preconditions and effects as literals and the plan's states, is what they share.
"""

from __future__ import annotations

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
    every semantics' runs share (strips.StripsRuns, adl.AdlRuns), and the plan's states from
    the effects each of them says its steps have in the plan (`eff`)."""

    def __init__(self, task: Task) -> None:
        self.task = task
        self.atoms = list(task.atoms)
        index = {atom: i for i, atom in enumerate(self.atoms)}
        self.fact_of = [Fact(a, positive) for a in self.atoms for positive in (True, False)]
        self.literal_of = {fact: i for i, fact in enumerate(self.fact_of)}
        self.n = len(task.steps)
        true = {index[a] for a in task.init}
        self.init = {2 * i + (i not in true) for i in range(len(self.atoms))}
        # set by each semantics' runs: the literals each step reads and makes in the plan
        self.pre: list[tuple[int, ...]] = []
        self.eff: list[tuple[int, ...]] = []

    # a witness may be tried on the questions of steps this many before its own (reuse.py
    # bounds it further); a semantics whose runs differ by step says less
    reuse_reach = 1 << 30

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
