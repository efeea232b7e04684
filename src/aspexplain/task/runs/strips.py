"""The STRIPS runs (Runs) and the sound tests of one step on them (StepTests).

The relaxed and greedy runs hold their literals as bits of one Python int (numbering.py), so
that testing and applying a step are a few and/or operations. adl.py has the runs beyond
STRIPS.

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
from collections.abc import Callable, Iterable, Iterator, Sequence

from aspexplain.task.model import Task
from aspexplain.task.runs.necessity import necessary_steps
from aspexplain.task.runs.numbering import Numbered, bits_of, ones
from aspexplain.task.runs.protocol import GreedyRuns, by_the_runs
from aspexplain.task.runs.traces import GreedyTrace, RelaxedTrace, greedy_over

_BLOCK = 64  # steps per block of made_between
_DENSE = 4  # relaxed_without runs step by step once unfired steps come closer than this


class StripsRuns(Numbered):
    """The runs over a STRIPS task's steps (Runs)."""

    def __init__(self, task: Task) -> None:
        super().__init__(task)
        self.pre = [tuple(self.literal_of[f] for f in s.precondition) for s in task.steps]
        self.eff = [tuple(self.literal_of[f] for f in s.effects()) for s in task.steps]
        self.undone = [tuple(literal ^ 1 for literal in eff) for eff in self.eff]
        self.goal = tuple(self.literal_of[f] for f in task.goal)
        self.goal_set = frozenset(self.goal)
        self.last_producer = [-1] * (2 * len(self.atoms))
        self.consumers: list[list[int]] = [[] for _ in range(2 * len(self.atoms))]
        self.achievers: list[list[int]] = [[] for _ in range(2 * len(self.atoms))]
        for j in range(self.n):
            for literal in self.eff[j]:
                self.last_producer[literal] = j
                self.achievers[literal].append(j)
            for literal in self.pre[j]:
                self.consumers[literal].append(j)
        self.pre_bits = [bits_of(pre) for pre in self.pre]
        self.eff_bits = [bits_of(eff) for eff in self.eff]
        everything = (1 << 2 * len(self.atoms)) - 1
        self.keep_bits = [everything ^ bits_of(undone) for undone in self.undone]
        # both literals of every atom a step writes: what a run can no longer read from start
        self.touched_bits = [bits_of(e for literal in eff for e in (literal, literal ^ 1))
                             for eff in self.eff]
        self.goal_bits = bits_of(self.goal)
        # the goal literals by their last producer: which are missing first (StripsStep)
        self.goal_by_last = sorted({(self.last_producer[g], g) for g in self.goal})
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

    def step(self, bits: int, t: int) -> StripsStep:
        return StripsStep(self, bits, t)

    def necessary_steps(self, passed: Callable[[], bool]) -> set[int]:
        return necessary_steps(self, passed)

    def starts_leaving_out(self) -> Iterator[tuple[int, int, int]]:
        """The relaxed and greedy runs that leave out step t start at t: before it, both run
        every step as the plan does (each step j < t is applicable in the plan's state s_j,
        which the relaxed run's literals include and the greedy run's are), so there the
        relaxed run holds s_0 and the effects of steps 0..t-1, and the greedy run holds s_t.
        Neither could have stopped before t: no goal literal is missing that no step makes
        (the plan reaches the goal), and the stop on what the plan needs looks only past the
        step left out."""
        relaxed = bits_of(self.init)
        for t in range(self.n):
            if t:
                relaxed |= self.eff_bits[t - 1]
            yield relaxed, self.plan_bits[t], t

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

    def greedy_over(self, steps: Sequence[int], after: int = -1) -> GreedyRuns:
        """The greedy runs over `steps`, many at once (traces.greedy_over)."""
        return greedy_over(self, steps)

    def greedy_reads(self, start: int, steps: Iterable[int], after: int = -1
                     ) -> tuple[bool, int]:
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


class StripsStep:
    """What the tests need to know about one step t, computed once (StepTests): the sound
    tests of decide.demanders' docstring, on the STRIPS runs."""

    LOOKED_AT = 64  # goal literals _missing looks at one by one before it reads them all

    def __init__(self, lits: StripsRuns, bits: int, t: int) -> None:
        self.lits, self.bits, self.t = lits, bits, t
        self.relaxed = lits.relaxed_without(t, bits)
        self._greedy: GreedyTrace | None = None
        self._greedy_asked = False
        self.missing = self._missing()
        # whether the greedy run without step t reaches the goal: not if the relaxed run
        # misses it (the greedy run only ever holds literals the relaxed run holds)
        self.greedy_reaches_goal = not self.missing and lits.greedy_reaches(self.bits, t + 1)
        if self.missing:
            self.droppable: bool | None = False
        else:
            self.droppable = True if self.greedy_reaches_goal else None

    def _missing(self) -> list[tuple[int, int]]:
        """The (at most two) goal facts the relaxed run without step t misses whose last
        producers come first, with those producers: StripsRuns.earliest_missing of the run's
        final literals, with the run made only as far as it takes to tell.

        The relaxed run removes nothing, so a goal literal is in its final literals exactly
        when it is in them after its last producer, or, if no step after t makes it, in s_t.
        Those of s_t come first (their last producers are at most t), all at once; the rest
        are looked at in the order of their last producers, each where its last producer has
        run, until two are missing. In visitall, where the run without t fires no later step
        until the robot comes back to its cell, that is a few steps after t, not the plan's
        end; if that takes many goal literals, the run is made to the end and read as one.
        """
        lits, t = self.lits, self.t
        missing = lits.earliest_missing(lits.goal_bits & ~self.bits & ~lits.made_after[t + 1])
        by_last = lits.goal_by_last
        later = bisect_left(by_last, (t + 1, -1))
        for last, goal in by_last[later:later + self.LOOKED_AT]:
            if len(missing) == 2:
                return missing
            # step `last` makes the goal literal: it holds after it if the step fired
            if not (self.relaxed.fired(last) or self.relaxed.before(last) >> goal & 1):
                missing.append((last, goal))
        if len(missing) == 2 or later + self.LOOKED_AT >= len(by_last):
            return missing
        return lits.earliest_missing(lits.goal_bits & ~self.relaxed.before(lits.n))

    def worth_asking(self, consumed: set[int], state: set[int]) -> list[int]:
        """The negations (consumed later, false in s_t) that `demands` does not refute by its
        first bound alone, found in bulk rather than by a question each.

        With a goal fact g missing from the relaxed run without t, and p its last producer, a
        negation other than g whose first consumer after t comes after p is refuted (see
        `demands`). So only the preconditions of steps t+1..p, and g, are worth asking: when
        those are fewer than the consumed literals, they are what is asked.
        """
        if self.missing:
            last, goal = self.missing[0]
            pre = self.lits.pre
            window = {goal}
            budget = len(consumed)
            for j in range(self.t + 1, last + 1):
                budget -= len(pre[j])
                if budget < 0:
                    break
                window.update(pre[j])
            else:
                return [n for n in sorted(window) if n not in state]
        return [n for n in consumed if n not in state]

    def demands(self, negation: int) -> bool | None:
        """Does the fact negation ^ 1, holding before t, demand t? None: search must tell."""
        lits, t = self.lits, self.t
        first = lits.first_consumer_after(negation, t)
        # facts that fire only thanks to `negation` come from steps >= first
        for last_producer, goal in self.missing:
            if goal != negation:
                if last_producer < first:
                    return False
                break
        return by_the_runs(self, negation)

    def flipped_relaxed_reaches(self, negation: int) -> bool:
        """Whether the relaxed run from s_t with negation ^ 1 negated reaches the goal.

        Up to the first step that reads the atom either way, it fires the steps the run from
        s_t fires, so it starts there, from that run's literals: the negated fact taken out
        (unless a step that fired before put it back) and its negation put in.
        """
        lits, t, run = self.lits, self.t, self.relaxed
        fact = negation ^ 1
        first = min(lits.first_reader_after(fact, t), lits.n)
        literals = run.before(first)
        achievers = lits.achievers[fact]
        back = any(run.fired(j) for j in
                   achievers[bisect_right(achievers, t):bisect_left(achievers, first)])
        if not back:
            literals &= ~(1 << fact)
        literals |= 1 << negation
        return lits.reaches_goal(lits.relaxed_final(literals, first))

    def flipped_greedy_reaches(self, negation: int) -> bool:
        """Whether the greedy run from s_t with negation ^ 1 negated reaches the goal.

        It runs as the greedy run from s_t until a step reads the atom, or one that runs
        writes it (StripsRuns.departure). A write first makes the two runs equal from there on;
        a read first is where it starts, from that run's literals with the fact negated. The
        run from s_t is kept from the second question that gets here (for one alone, the
        question's own run stops early where that run could not: 3SAT's steps ask one each),
        and made only up to the first readers asked about (GreedyTrace); where the two runs
        are one, whether it reaches the goal is known from the start (`greedy_reaches_goal`).
        """
        lits, t = self.lits, self.t
        if self._greedy is None:
            if not self._greedy_asked:
                self._greedy_asked = True
                fact = negation ^ 1
                return lits.greedy_reaches((self.bits & ~(1 << fact)) | 1 << negation, t + 1)
            self._greedy = GreedyTrace(lits, self.bits, t + 1)
        departure = lits.departure(negation ^ 1, t, self._greedy)
        if departure is None:
            return self.greedy_reaches_goal
        first, literals = departure
        return lits.greedy_reaches(literals, first)
