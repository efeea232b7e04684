"""The runs of a temporal plan (design-temporal.md 4), and the sound tests of one step on them:
the Runs and StepTests of runs/protocol.py for durative actions.

A step is the unit of choice (kept whole: both snaps at their own times), and the happenings
are the points of time: a run from the state s_k that the start of step t reads (h_k) applies
the snaps after h_k of the kept steps, and always the ends of the steps running at h_k (they
cannot be undone); every kept or running step's invariant must hold in the states of its
interval from s_k on. Step t itself never runs.

Which tests stay, and why they stay sound for time:
- Relevance. `pre[t]` holds the literals read at the happenings from the one after the start
  of step t-1 through the start of step t (the ends in between, with the invariants of the
  steps whose interval ends there), and `goal` the goal's literals with those read after the
  last start. So what decide_all gathers as `consumed` before asking about step t is every
  literal a snap, an invariant or the goal may read after h_k, in the negated state s_k
  included (an invariant whose interval reaches s_k is counted there). A fact whose atom none
  of them reads changes no condition of any run from s_k; one read only positively (formulas
  in negation normal form, effects unconditional) can only help when true, as in STRIPS.
- Refutation. The relaxed run adds the effects of every snap whose condition holds over its
  set of literals: a later step's start, and its end if its start fired; the running steps'
  ends and invariants must hold over the set, or no run can be valid (every real run holds
  only literals of the set at each happening). A goal that is not in the final set refutes.
- Witness. The greedy runs are real runs: one takes every later step whose start condition
  holds, one takes none; each checks every snap it runs, the running ends and every
  invariant of its interval. A run that passes and reaches the goal is a valid subset.
- Reused witnesses: only among the questions of one step (reuse_reach 0). A witness found
  for a later step keeps no step running at its own start that is running at the earlier
  one, nor the steps that start in between and run across it, so its kept steps are no run
  from the earlier start; within one step, the kept steps with the same running steps are.
- Necessity. A step is in every valid subset when it is the only step whose snaps make a
  literal that is false initially and that a step in every valid subset (or the goal) needs
  as a literal conjunct of a condition or an invariant: no state of a run without it holds
  that literal. (A conjunct of a formula may be dispensable, so formulas add nothing.)
- Superfluous steps: the runs that leave out step t start at s_0 over every other step.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from types import CodeType
from typing import NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.task.model import Fact, Junction, Snap, Task
from aspexplain.task.runs.formulas import Node, Tree, compile_tree
from aspexplain.task.runs.numbering import Numbered, bits_of, ones
from aspexplain.task.runs.protocol import GreedyRuns
from aspexplain.task.timeline import Timeline


class _Condition(NamedTuple):
    mask: int
    nodes: tuple[Node, ...]
    reads: int  # the literals it reads

    def holds(self, bits: int) -> bool:
        if bits & self.mask != self.mask:
            return False
        return not self.nodes or all(n(bits) for n in self.nodes)


class _Snap(NamedTuple):
    step: int
    kind: str  # start, end, at
    condition: _Condition
    clear: int  # the literals it clears (of the atoms it writes)
    made: int  # the literals it sets
    writes: int  # both literals of every atom it writes


TRUE = _Condition(0, (), 0)


class TemporalRuns(Numbered):
    """A temporal task with its atoms numbered and its happenings compiled (Runs)."""

    reuse_reach = 0

    def __init__(self, task: Task, deadline: Deadline | None = None) -> None:
        super().__init__(task)
        self.deadline = deadline or Deadline(None)
        self._codes: dict[str, CodeType] = {}  # compile_tree's, per shape
        self.timeline = timeline = Timeline(task)
        self.m = timeline.m
        self.snaps = [self._snap(h.step, h.snap, timeline.snap(k))
                      for k, h in enumerate(timeline.happenings)]
        self.invariants: dict[int, _Condition] = {}
        for i, step in enumerate(task.steps):
            if step.invariant is not None and (step.invariant.precondition
                                               or step.invariant.formulas):
                self.invariants[i] = self._condition(step.invariant)
        self.intervals = timeline.interval
        self.start_at = timeline.start_at
        self.end_at = timeline.end_at
        self.durative = [step.end is not None for step in task.steps]
        # what is read at each happening: its snap's condition, and the invariants of the
        # steps whose interval ends in the state it reads (relevance; see the module's text)
        read_at = [s.condition.reads for s in self.snaps] + [0]
        for i, condition in self.invariants.items():
            read_at[self.intervals[i][1]] |= condition.reads
        firsts = [self.start_at[t] for t in range(self.n)] + [self.m]
        self.pre = []
        for t in range(self.n):
            low = firsts[t - 1] + 1 if t else 0
            reads = 0
            for k in range(low, firsts[t] + 1):
                reads |= read_at[k]
            self.pre.append(tuple(ones(reads)))
        tail = 0
        for k in range((firsts[self.n - 1] + 1) if self.n else 0, self.m + 1):
            tail |= read_at[k]
        goal_literals = [self.literal_of[f] for f in task.goal_literals()]
        self.goal_condition = _Condition(
            bits_of(self.literal_of[f] for f in task.goal),
            tuple(self._node(f) for f in task.goal_formulas), bits_of(goal_literals))
        self.goal = tuple(dict.fromkeys([*goal_literals, *ones(tail)]))
        # the plan's states at each start (states_backwards)
        self._states = self._plan_states()
        # per literal, the last happening that makes it (-1: none): a goal literal that no
        # happening after h_k makes cannot come back once negated there (TemporalStep)
        self.last_maker = [-1] * (2 * len(self.atoms))
        for k, snap in enumerate(self.snaps):
            for literal in ones(snap.made):
                self.last_maker[literal] = k
        # per happening p, the invariants that hold in s_p: (step, condition)
        self.checked_at: list[list[tuple[int, _Condition]]] = [[] for _ in range(self.m + 1)]
        for i, condition in self.invariants.items():
            a, b = self.intervals[i]
            for p in range(a, b + 1):
                self.checked_at[p].append((i, condition))

    # -- compiling -------------------------------------------------------------------------

    def _node(self, formula: Junction) -> Node:
        return compile_tree(self._tree(formula), self._codes)

    def _tree(self, formula: Junction) -> Tree:
        self.deadline.poll(1 + len(formula.parts), lambda: "compiling the plan's formulas")
        facts = [p for p in formula.parts if isinstance(p, Fact)]
        nodes = tuple(self._tree(p) for p in formula.parts if isinstance(p, Junction))
        return formula.kind == "and", bits_of(self.literal_of[f] for f in facts), nodes

    def _condition(self, snap: Snap) -> _Condition:
        mask = bits_of(self.literal_of[f] for f in snap.precondition)
        reads = bits_of(self.literal_of[f] for f in snap.literals())
        nodes = tuple(self._node(f) for f in snap.formulas)
        if snap.failed_equalities:
            nodes += (lambda bits: False,)
        return _Condition(mask, nodes, reads)

    def _snap(self, step: int, kind: str, snap: Snap) -> _Snap:
        index = self.literal_of
        added = set(snap.add)
        pos = bits_of(index[Fact(a)] for a in snap.add)
        neg = bits_of(index[Fact(a, False)] for a in snap.delete if a not in added)
        made = pos | neg
        return _Snap(step, kind, self._condition(snap), (pos << 1) | (neg >> 1), made,
                     made | (pos << 1) | (neg >> 1))

    def _plan_states(self) -> list[int]:
        """s_k (as bits) of the plan's run at each step's start."""
        bits = bits_of(self.init)
        at: list[int] = [0] * self.n
        for snap in self.snaps:
            if snap.kind != "end":
                at[snap.step] = bits
            bits = (bits & ~snap.clear) | snap.made
        return at

    # -- the plan --------------------------------------------------------------------------

    def states_backwards(self) -> Iterable[tuple[int, set[int], int]]:
        for t in reversed(range(self.n)):
            bits = self._states[t]
            yield t, set(ones(bits)), bits

    def step(self, bits: int, t: int) -> TemporalStep:
        return TemporalStep(self, bits, t)

    def reaches_goal(self, final: int) -> bool:
        return self.goal_condition.holds(final)

    def running_at(self, k: int) -> list[int]:
        return [i for i in range(self.n)
                if self.durative[i] and self.start_at[i] < k < self.end_at[i]]

    # -- the runs --------------------------------------------------------------------------

    def greedy(self, bits: int, k: int, take: Callable[[int], bool],
               read: list[int] | None = None) -> bool:
        """The real run from s_k (h_k, k = -1: from s_0 before every happening): the ends of
        the steps running at h_k, and each later step that `take` allows and whose start
        condition holds; whether it is valid and reaches the goal. `read` (one int) gathers
        the start literals the run read before it wrote them."""
        state, written, seen = bits, 0, 0
        active = set(self.running_at(k)) if k >= 0 else set()
        for p in range(max(k, 0), self.m + 1):  # s_k itself, negated, holds invariants too
            for i, condition in self.checked_at[p]:
                if i in active:
                    if not condition.holds(state):
                        return False
                    seen |= condition.reads & ~written
            if p == self.m:
                break
            if p <= k:
                continue
            snap = self.snaps[p]
            if snap.kind == "end":
                if snap.step not in active:
                    continue
                active.discard(snap.step)
            elif not take(snap.step) or not snap.condition.holds(state):
                continue
            elif snap.kind == "start":
                active.add(snap.step)
            if not snap.condition.holds(state):
                return False
            seen |= snap.condition.reads & ~written
            state = (state & ~snap.clear) | snap.made
            written |= snap.writes
        if read is not None:
            read[0] = seen | (self.goal_condition.reads & ~written)
        return self.reaches_goal(state)

    def relaxed(self, literals: int, k: int, take: Callable[[int], bool]) -> int:
        """The relaxed run from the literals of s_k: the literals it ends with, or 0 when a
        running step's end or invariant cannot hold in any run (then nothing is reached)."""
        running = set(self.running_at(k)) if k >= 0 else set()
        started: set[int] = set()
        for p in range(max(k, 0), self.m + 1):
            for i, condition in self.checked_at[p]:
                if i in running and not condition.holds(literals):
                    return 0
            if p == self.m:
                break
            if p <= k:
                continue
            snap = self.snaps[p]
            if snap.kind == "end":
                if snap.step in running:
                    if not snap.condition.holds(literals):
                        return 0
                    running.discard(snap.step)
                elif snap.step not in started or not snap.condition.holds(literals):
                    continue
            elif not take(snap.step) or not snap.condition.holds(literals):
                continue
            elif snap.kind == "start":
                started.add(snap.step)
            literals |= snap.made
        return literals

    def _from(self, t: int) -> tuple[int, Callable[[int], bool]]:
        """Where the runs about step t start, and which steps they may take: those that
        start after it."""
        k = self.start_at[t]
        start_at = self.start_at
        return k, lambda i: start_at[i] > k

    def relaxed_final(self, start: int, first: int, skip: int = -1) -> int:
        """From s_0 over every step but `skip` (the superfluous test: first is 0)."""
        return self.relaxed(start, -1, lambda i: i != skip and i >= first)

    def greedy_reaches(self, start: int, first: int, skip: int = -1) -> bool:
        return (self.greedy(start, -1, lambda i: i != skip and i >= first)
                or self.greedy(start, -1, lambda i: False))

    def greedy_over(self, steps: Sequence[int], after: int = -1) -> GreedyRuns:
        """The greedy runs from step `after`'s start over the kept `steps` (the running ends
        always run), one start at a time."""
        def run(base: int, flips: Sequence[int], first: int) -> int:
            kept = set(steps[first:])
            k = self.start_at[after] if after >= 0 else -1
            reached = 0
            for q, flip in enumerate(flips):
                if self.greedy(base ^ flip, k, kept.__contains__):
                    reached |= 1 << q
            return reached

        return run

    def greedy_reads(self, start: int, steps: Iterable[int], after: int = -1
                     ) -> tuple[bool, int]:
        kept = set(steps)
        k = self.start_at[after] if after >= 0 else -1
        read = [0]
        reached = self.greedy(start, k, kept.__contains__, read)
        return reached, read[0] if reached else (1 << 2 * len(self.atoms)) - 1

    def necessary_steps(self, passed: Callable[[], bool]) -> set[int]:
        makers: dict[int, set[int]] = {}
        for snap in self.snaps:
            for literal in ones(snap.made):
                makers.setdefault(literal, set()).add(snap.step)
        init = bits_of(self.init)
        needed: list[int] = list(ones(self.goal_condition.mask))
        necessary: set[int] = set()
        seen: set[int] = set()
        while needed and not passed():
            literal = needed.pop()
            if literal in seen or init >> literal & 1:
                continue
            seen.add(literal)
            found = makers.get(literal, set())
            if len(found) != 1:
                continue
            (step,) = found
            if step in necessary:
                continue
            necessary.add(step)
            for k in (self.start_at[step], self.end_at[step]):
                needed += ones(self.snaps[k].condition.mask)
            if step in self.invariants:
                needed += ones(self.invariants[step].mask)
        return necessary

    def starts_leaving_out(self) -> Iterator[tuple[int, int, int]]:
        start = bits_of(self.init)
        for _ in range(self.n):
            yield start, start, 0


class TemporalStep:
    """The tests of the questions about step t of a temporal plan, from s_k (h_k its start)."""

    def __init__(self, lits: TemporalRuns, bits: int, t: int) -> None:
        self.lits, self.bits, self.t = lits, bits, t
        self.k, self.take = lits._from(t)
        if not lits.reaches_goal(lits.relaxed(bits, self.k, self.take)):
            self.droppable: bool | None = False
        elif self._greedy(bits):
            self.droppable = True
        else:
            self.droppable = None

    def _greedy(self, bits: int) -> bool:
        lits = self.lits
        return (lits.greedy(bits, self.k, self.take)
                or lits.greedy(bits, self.k, lambda i: False))

    def worth_asking(self, consumed: set[int], state: set[int]) -> list[int]:
        return [n for n in consumed if n not in state]

    def demands(self, negation: int) -> bool | None:
        lits = self.lits
        held = negation ^ 1
        if lits.goal_condition.mask >> held & 1 and lits.last_maker[held] <= self.k:
            return False  # a goal literal that nothing after h_k makes again
        flipped = self.bits ^ (1 << negation | 1 << (negation ^ 1))
        if not lits.reaches_goal(lits.relaxed(flipped, self.k, self.take)):
            return False
        if self._greedy(flipped):
            return True
        return None
