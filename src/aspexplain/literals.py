"""The task with atoms numbered, and the runs over its steps that decisions.py's tests use.

Literals are integers: atom i is 2i (true) and 2i+1 (false), so x ^ 1 negates x. The relaxed
and greedy runs hold their literals as bits of one Python int, so that testing and applying a
step are a few and/or operations. decisions_adl.py extends the runs beyond STRIPS.

Catching up with the plan. `needed[j]` is what the plan's steps j.. and the goal read of s_j:
the literals that a step k >= j requires (or the goal, k = n) whose atom no step j..k-1
writes (needed[n] is the goal; needed[j] is pre(j) and what needed[j+1] has of the atoms step
j leaves alone). A run that holds needed[j] before step j runs every step j.. and reaches the
goal, relaxed or greedy, because it holds needed[k] before each step k >= j. Say it holds
needed[k]; then step k is applicable (pre(k) is in needed[k]) and runs. A literal of
needed[k+1] whose atom step k leaves alone is in needed[k], and stays (the greedy run writes
only the atoms of eff(k); the relaxed run removes nothing). One whose atom step k writes holds
in s_{k+1}: induction from s_n, which holds the goal, as the plan is valid (pre(k) is in s_k,
and s_k and s_{k+1} agree on the atoms step k leaves alone); so it is step k's effect on that
atom, which both runs now hold. needed[j] is within s_j, so this stops at least wherever
holding s_j did, and much earlier where a run differs from the plan only in literals nothing
later reads (visitall: the robot's other cells, which the plan never asks to be empty).
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Callable, Iterable, Sequence

from aspexplain.task import Fact, Task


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


_BLOCK = 64  # steps per block of made_between
_DENSE = 4  # relaxed_without runs step by step once unfired steps come closer than this


class Literals:
    """The task with atoms numbered, so that states and runs are sets of small integers."""

    adl = False  # decisions_adl.AdlLiterals: formulas and conditional effects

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
        if self.adl:
            return  # decisions_adl.py has its own runs
        # per position j: what steps j.. can make true, and what they need of s_j (early exits)
        self.made_after = [0] * (self.n + 1)
        self.needed = [0] * (self.n + 1)
        self.needed[self.n] = self.goal_bits
        for j in range(self.n - 1, -1, -1):
            self.made_after[j] = self.made_after[j + 1] | self.eff_bits[j]
            self.needed[j] = self.pre_bits[j] | (self.needed[j + 1] & ~self.touched_bits[j])
        # the plan's state s_j, for where the relaxed run without a step stops firing
        self.plan_bits = [bits_of(self.init)]
        for j in range(self.n):
            self.plan_bits.append((self.plan_bits[j] & self.keep_bits[j]) | self.eff_bits[j])
        self._blocks: tuple[list[int], list[int], list[int]] | None = None  # made_between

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

    def relaxed_final(self, start: int, first: int, skip: int = -1) -> int:
        """The literals (as bits) the relaxed run from `start` holds after the last step, or,
        when it stops early (every 16 steps), enough of them to tell whether it reaches the
        goal: it stops when a goal literal is missing that no step left makes (it stays
        missing), and when its literals hold `needed[j]` with `skip` behind (every step left
        fires, as in the plan, and the plan reaches the goal: see `needed`)."""
        literals = start
        pre, eff, goal = self.pre_bits, self.eff_bits, self.goal_bits
        made, needed = self.made_after, self.needed
        for j in range(first, self.n):
            if not j & 15:
                if goal & ~literals & ~made[j]:
                    return literals
                if skip < j and not needed[j] & ~literals:
                    return literals | made[j]
            if j != skip and pre[j] & literals == pre[j]:
                literals |= eff[j]
        return literals

    def relaxed_without(self, t: int, state: int) -> RelaxedTrace:
        """The relaxed run from s_t (`state`, as bits) over the steps after t.

        Where steps fire one after another it needs no run: the literals before step j are
        those before the stretch began and what its steps made (made_between), and where the
        stretch ends follows from the plan's states. The plan is valid, so every precondition
        of step j holds in s_j, and every literal of s_j is in s_p or made by one of steps
        p..j-1. So if the run holds R before step p and steps p..j-1 all fire, step j lacks
        precondition l exactly when l is in s_p but not in R (`missing`, s_p's bits less R's)
        and none of steps p..j-1 makes it. The first step that does not fire is then the
        earliest first consumer from p on of a missing literal that comes no later than that
        literal's first achiever from p on (a step that consumes and makes l lacks it before
        it runs). The next stretch begins after that step, from the same literals. Where such
        steps come close together, working them out costs more than the run: from there on,
        the run is made step by step, and only as far as it is asked (RelaxedTrace).
        """
        n, plan = self.n, self.plan_bits
        literals, start = state, t + 1
        starts: list[int] = []
        held: list[int] = []
        unfired: set[int] = set()
        while True:
            stop = n
            for literal in ones(plan[start] & ~literals):
                consumers, achievers = self.consumers[literal], self.achievers[literal]
                i, k = bisect_left(consumers, start), bisect_left(achievers, start)
                if i < len(consumers) and consumers[i] < stop and (
                        k == len(achievers) or consumers[i] <= achievers[k]):
                    stop = consumers[i]
            starts.append(start)
            held.append(literals)
            if stop == n:
                return RelaxedTrace(self, starts, held, unfired, n,
                                    literals | self.made_after[start])
            literals |= self.made_between(start, stop)
            if stop - start < _DENSE:
                return RelaxedTrace(self, starts, held, unfired, stop, literals)
            unfired.add(stop)
            start = stop + 1

    def made_between(self, first: int, stop: int) -> int:
        """The literals (as bits) that steps first..stop-1 make, all of them: the ORs of
        whole blocks of _BLOCK steps and of each block's heads and tails, made on first use,
        give it in at most 2 * _BLOCK + n / _BLOCK ORs."""
        if stop - first <= 2 * _BLOCK:
            made = 0
            for eff in self.eff_bits[first:stop]:
                made |= eff
            return made
        if self._blocks is None:
            self._blocks = self._block_ors()
        whole, tails, heads = self._blocks
        made = tails[first] | heads[stop]
        for block in whole[first // _BLOCK + 1:stop // _BLOCK]:
            made |= block
        return made

    def _block_ors(self) -> tuple[list[int], list[int], list[int]]:
        """Per block of _BLOCK steps, what it makes; per step j, what steps j..(the end of
        j's block) make (tails), and what the steps of j's block before j make (heads; one
        more entry, for the end of the plan)."""
        eff, n = self.eff_bits, self.n
        whole: list[int] = []
        tails, heads = [0] * n, [0] * (n + 1)
        for start in range(0, n, _BLOCK):
            stop = min(start + _BLOCK, n)
            made = 0
            for j in range(start, stop):
                heads[j] = made
                made |= eff[j]
            whole.append(made)
            if stop == n and n % _BLOCK:
                heads[n] = made
            made = 0
            for j in range(stop - 1, start - 1, -1):
                made |= eff[j]
                tails[j] = made
        return whole, tails, heads

    def earliest_missing(self, missing: int) -> list[tuple[int, int]]:
        """Of the goal literals in `missing` (bits), the two with the earliest last producers,
        as (last producer, literal). A bit test of a big int costs its size, so with many
        missing the bits are read as bytes once and the goal scanned in that order."""
        if missing.bit_count() <= 2:
            return sorted((self.last_producer[g], g) for g in ones(missing))
        view = missing.to_bytes((2 * len(self.atoms) + 7) // 8, "little")
        earliest = []
        for last, g in self.goal_by_last:
            if view[g >> 3] >> (g & 7) & 1:
                earliest.append((last, g))
                if len(earliest) == 2:
                    break
        return earliest

    def first_reader_after(self, literal: int, t: int) -> int:
        """The first step after t that reads the atom of `literal` either way (n: the goal,
        n+1: nothing reads it)."""
        return min(self.first_consumer_after(literal, t),
                   self.first_consumer_after(literal ^ 1, t))

    def greedy_reaches(self, start: int, first: int, skip: int = -1) -> bool:
        """Whether the greedy run from `start` (bits) reaches the goal. Every 16 steps it
        stops when a goal literal is false that no step left makes (no), and when it holds
        `needed[j]` with `skip` behind (it runs the rest of the plan: yes, see `needed`)."""
        literals = start
        pre, eff, keep, goal = self.pre_bits, self.eff_bits, self.keep_bits, self.goal_bits
        made, needed = self.made_after, self.needed
        for j in range(first, self.n):
            if not j & 15:
                if goal & ~literals & ~made[j]:
                    return False
                if skip < j and not needed[j] & ~literals:
                    return True
            if j != skip and pre[j] & literals == pre[j]:
                literals = (literals & keep[j]) | eff[j]
        return self.reaches_goal(literals)

    def departure(self, fact: int, t: int, trace: GreedyTrace) -> tuple[int, int] | None:
        """Where the greedy run from s_t with literal `fact` negated leaves the greedy run from
        s_t itself (`trace`, from step t + 1): the first step that reads the atom (n: the goal)
        and the literals the negated run holds there. None when a step the run from s_t runs
        writes the atom before anything reads it: from there on the two runs are one. The
        trace is made only up to that first reader."""
        negation = fact ^ 1
        read = self.first_reader_after(fact, t)
        for achievers in (self.achievers[fact], self.achievers[negation]):
            for j in achievers[bisect_right(achievers, t):]:
                if j >= read:
                    break
                if trace.ran(j):
                    return None
        first = min(read, self.n)
        return first, (trace.before(first) & ~(1 << fact)) | 1 << negation

    def greedy_over(self, steps: Sequence[int]) -> Callable[[int, Sequence[int], int], int]:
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
        pre = [self.pre[j] for j in steps]
        eff = [self.eff[j] for j in steps]
        undone = [self.undone[j] for j in steps]
        goal, literals = self.goal, 2 * len(self.atoms)
        made = set()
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

    def greedy_reads(self, start: int, steps: Iterable[int]) -> tuple[bool, int]:
        """Whether the greedy run over `steps` from `start` reaches the goal, and the start
        literals (as bits) it read before anything overwrote them. From a start that agrees
        with `start` on those, the steps it ran are applicable in turn and do the same."""
        literals, written, read = start, 0, 0
        pre, eff, keep, touched = self.pre_bits, self.eff_bits, self.keep_bits, self.touched_bits
        for j in steps:
            if pre[j] & literals == pre[j]:
                read |= pre[j] & ~written
                literals = (literals & keep[j]) | eff[j]
                written |= touched[j]
        read |= self.goal_bits & ~written
        return self.reaches_goal(literals), read

    def reaches_goal(self, final: int) -> bool:
        return final & self.goal_bits == self.goal_bits


class RelaxedTrace:
    """Literals.relaxed_without's run from s_t. Up to `cut`, the steps after t fire in
    stretches, each from one of `starts` with the literals `held` there and each ended by a
    step that does not fire (`unfired`). From `cut` on it is made step by step, only as far as
    it is asked. before(j) is what it holds before step j (j = n: after the last step); step
    j fired exactly when its preconditions are among those."""

    def __init__(self, lits: Literals, starts: list[int], held: list[int], unfired: set[int],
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

    def __init__(self, lits: Literals, start: int, first: int) -> None:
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
