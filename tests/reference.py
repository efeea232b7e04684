"""A tiny brute-force implementation of design.md section 3, to check the ASP against.

It follows the definitions word for word: memoised search over subsequences, no ASP, no
shortcuts. Results use the same typed values as `aspexplain.explanation`. Beyond STRIPS it
follows design-adl.md: steps apply with the conditional effects that fire in the state they
read, a producer's effects are those that fired in the plan's run, and a consumer uses the
support of its formulas (written out here, apart from aspexplain's own).
"""

from __future__ import annotations

import heapq
from collections import deque
from decimal import Decimal
from functools import cache

from aspexplain.explanation import GOAL, INIT, CausalLink, Demander, Explanation, Link
from aspexplain.task.model import Atom, Fact, Formula, Step, Task


def unchanged(task: Task, fact: Fact) -> bool:
    """Whether no step of the plan has the fact's atom among its effects (unconditional,
    conditional whether they fire or not, and a durative step's end): a static fact, whose
    links are marked so (Link.static)."""
    for step in task.steps:
        effects = [step, *step.conditional, *([step.end] if step.end is not None else [])]
        if any(fact.atom in effect.add or fact.atom in effect.delete for effect in effects):
            return False
    return True


def support(formula: Formula, state: frozenset[Atom]) -> set[Fact]:
    """design-adl.md section 3: the literals that make a formula that holds true."""
    if isinstance(formula, Fact):
        return {formula}
    parts = formula.parts if formula.kind == "and" else [
        p for p in formula.parts if p.holds_in(state)]
    return {fact for part in parts for fact in support(part, state)}


class Reference:
    def __init__(self, task: Task) -> None:
        self.task = task
        self.n = len(task.steps)
        self.states = task.states()
        self.reaches = cache(self._reaches)

    def goal_holds(self, state: frozenset[Atom]) -> bool:
        return (all(f.holds_in(state) for f in self.task.goal)
                and all(f.holds_in(state) for f in self.task.goal_formulas))

    def _reaches(self, state: frozenset[Atom], first: int, skip: int = -1) -> bool:
        """Some subsequence of steps first.. (never `skip`), run from state, reaches the goal."""
        if first == self.n:
            return self.goal_holds(state)
        step = self.task.steps[first]
        if self.reaches(state, first + 1, skip):
            return True
        return (first != skip and step.applicable(state)
                and self.reaches(step.apply(state), first + 1, skip))

    def holding_facts(self, t: int) -> list[Fact]:
        return [Fact(a, a in self.states[t]) for a in self.task.atoms]

    def demanders(self) -> set[tuple[Fact, int]]:
        found = set()
        for t in range(self.n):
            for fact in self.holding_facts(t):
                flipped = self.states[t] ^ {fact.atom}
                if self.reaches(flipped, t + 1):
                    found.add((fact, t))
        return found

    def makes(self, j: int, fact: Fact) -> bool:
        """Whether step j makes `fact` in the plan's run: deletes first, then adds, with the
        conditional effects whose condition holds in s_j."""
        step, state = self.task.steps[j], self.states[j]
        fired = [c for c in step.conditional if all(p.holds_in(state) for p in c.condition)]
        adds = {*step.add, *(a for c in fired for a in c.add)}
        deletes = {*step.delete, *(a for c in fired for a in c.delete)}
        return fact.atom in adds if fact.positive else fact.atom in deletes - adds

    def producers(self, fact: Fact, t: int) -> list[int | str]:
        result: list[int | str] = []
        if fact.holds_in(self.task.init) and not any(
            self.makes(k, fact.negated()) for k in range(t)
        ):
            result.append(INIT)
        for j in range(t):
            if self.makes(j, fact) and not any(
                self.makes(k, fact.negated()) for k in range(j + 1, t)
            ):
                result.append(j)
        return result

    def uses(self, t: int) -> set[Fact]:
        """What consumer t uses: the support of its precondition and of the conditions of
        its effects that fire in the plan's run (the goal: of the goal)."""
        state = self.states[t]
        if t == self.n:
            formulas: list[Formula] = [*self.task.goal, *self.task.goal_formulas]
        else:
            step = self.task.steps[t]
            formulas = [*step.precondition, *step.formulas]
            for effect in step.conditional:
                if all(p.holds_in(state) for p in effect.condition):
                    formulas += effect.condition
        return {fact for formula in formulas for fact in support(formula, state)}

    def consumed(self) -> list[tuple[Fact, int]]:
        return [(f, t) for t in range(self.n + 1) for f in sorted(self.uses(t))]

    def consumer(self, t: int) -> int | str:
        return GOAL if t == self.n else t

    def causal_links(self) -> set[CausalLink]:
        links = set()
        for fact, t in self.consumed():
            producers = self.producers(fact, t)
            steps = [p for p in producers if p != INIT]
            nearest = max(steps) if steps else INIT
            links.add(CausalLink(nearest, str(fact), self.consumer(t)))
        return links

    def links(self) -> set[Link]:
        demanders = self.demanders()
        links = set()
        for fact, t in set(self.consumed()):
            if (fact, t) not in demanders:
                for p in self.producers(fact, t):
                    links.add(Link("E", p, str(fact), self.consumer(t),
                                   static=unchanged(self.task, fact)))
        for fact, t in demanders:
            for p in self.producers(fact, t):
                links.add(Link("D", p, str(fact), t, static=unchanged(self.task, fact)))
        return links

    def demander_records(self) -> set[Demander]:
        return {Demander(str(f), t) for f, t in self.demanders()}

    def superfluous_steps(self) -> set[int]:
        return {t for t in range(self.n) if self.reaches(self.task.init, 0, t)}

    def runs_to_goal(self, state: frozenset[Atom], steps: tuple[int, ...]) -> bool:
        """The steps, in order, are each applicable from `state` on, and reach the goal."""
        for j in steps:
            step = self.task.steps[j]
            if not step.applicable(state):
                return False
            state = step.apply(state)
        return self.goal_holds(state)

    def is_witness(self, fact: Fact, t: int, steps: tuple[int, ...]) -> bool:
        """`steps` is a witness of DEMANDER(fact, t): later steps in plan order that, run from
        s_t with `fact` negated, are applicable and reach the goal."""
        return (fact.holds_in(self.states[t]) and list(steps) == sorted(set(steps))
                and all(t < j < self.n for j in steps)
                and self.runs_to_goal(self.states[t] ^ {fact.atom}, steps))

    def fewest_steps(self, state: frozenset[Atom], first: int, skip: int = -1) -> int | None:
        """The fewest steps of a subsequence of steps first.. (never `skip`) that, run from
        `state`, reaches the goal; None when none does."""
        if first == self.n:
            return 0 if self.goal_holds(state) else None
        best = self.fewest_steps(state, first + 1, skip)
        step = self.task.steps[first]
        if first != skip and step.applicable(state):
            taken = self.fewest_steps(step.apply(state), first + 1, skip)
            if taken is not None and (best is None or taken + 1 < best):
                best = taken + 1
        return best

    def shortest_witness_length(self, fact: Fact, t: int) -> int | None:
        return self.fewest_steps(self.states[t] ^ {fact.atom}, t + 1)


def assert_agrees(explanation: Explanation, task: Task) -> None:
    """The links, causal links, demanders and superfluous steps of `explanation` are exactly
    the brute force's for `task`."""
    reference = Reference(task)
    assert set(explanation.links) == reference.links()
    assert set(explanation.causal_links) == reference.causal_links()
    assert set(explanation.demanders) == reference.demander_records()
    assert set(explanation.superfluous_steps) == reference.superfluous_steps()


class TemporalReference:
    """design-temporal.md section 4 word for word, by brute force over subsets of steps: the
    happenings and their order (section 2), the runs that keep steps whole at their own times,
    always keep the ends of the steps running, and check every invariant over its interval.
    Written apart from aspexplain's own timeline."""

    def __init__(self, task: Task) -> None:
        self.task = task
        self.n = len(task.steps)
        snaps = []
        for step in task.steps:
            if step.end is None:
                snaps.append((step.time, 1, step.index, "at"))
            else:
                snaps.append((step.time, 1, step.index, "start"))
                snaps.append((step.time + step.duration, 0, step.index, "end"))
        snaps.sort()
        self.happenings = [(time, step, kind) for time, _, step, kind in snaps]
        self.m = len(self.happenings)
        self.first = {step: k for k, (_, step, kind) in enumerate(self.happenings)
                      if kind != "end"}
        self.last = {step: k for k, (_, step, kind) in enumerate(self.happenings)
                     if kind == "end"}
        self.states = [task.init]
        for k in range(self.m):
            self.states.append(self._apply(self.states[-1], k))

    def _snap(self, k: int) -> tuple[list[Formula], tuple[Atom, ...], tuple[Atom, ...]]:
        _, j, kind = self.happenings[k]
        step = self.task.steps[j]
        if kind == "end":
            return [*step.end.precondition, *step.end.formulas], step.end.add, step.end.delete
        return [*step.precondition, *step.formulas], step.add, step.delete

    def _apply(self, state: frozenset[Atom], k: int) -> frozenset[Atom]:
        _, add, delete = self._snap(k)
        return (state - set(delete)) | set(add)

    def interval(self, j: int) -> range:
        """The states s_a..s_b in which step j's invariant must hold."""
        start = self.task.steps[j].time
        end = start + self.task.steps[j].duration
        a = max(k for k, h in enumerate(self.happenings) if h[0] == start) + 1
        b = min(k for k, h in enumerate(self.happenings) if h[0] == end)
        return range(a, b + 1)

    def _invariant(self, j: int) -> list[Formula]:
        step = self.task.steps[j]
        if step.invariant is None:
            return []
        return [*step.invariant.precondition, *step.invariant.formulas]

    def valid(self, state: frozenset[Atom], k: int, kept: set[int], running: set[int]) -> bool:
        """From s_k (`state`; k = -1: s_0 before every happening), the snaps after h_k of the
        kept steps and the ends of the running ones: every condition holds where applied,
        every kept or running invariant in every state of its interval from s_k on, and the
        goal at the end."""
        active = kept | running
        for p in range(max(k, 0), self.m + 1):
            for j in active:
                if (self.task.steps[j].end is not None and p in self.interval(j)
                        and not all(f.holds_in(state) for f in self._invariant(j))):
                    return False
            if p == self.m:
                break
            if p <= k:
                continue
            _, j, kind = self.happenings[p]
            if j in kept or (kind == "end" and j in running):
                condition, _, _ = self._snap(p)
                if not all(f.holds_in(state) for f in condition):
                    return False
                state = self._apply(state, p)
        return (all(f.holds_in(state) for f in self.task.goal)
                and all(f.holds_in(state) for f in self.task.goal_formulas))

    def _subsets(self, steps: list[int]) -> list[set[int]]:
        subsets: list[set[int]] = [set()]
        for step in steps:
            subsets += [s | {step} for s in subsets]
        return subsets

    def demanders(self) -> set[tuple[Fact, int]]:
        found = set()
        for i in range(self.n):
            k = self.first[i]
            later = [j for j in range(self.n) if self.first[j] > k]
            running = {j for j in self.last if self.first[j] < k < self.last[j]}
            state = self.states[k]
            for atom in self.task.atoms:
                fact = Fact(atom, atom in state)
                if any(self.valid(state ^ {atom}, k, kept, running)
                       for kept in self._subsets(later)):
                    found.add((fact, i))
        return found

    def superfluous_steps(self) -> set[int]:
        return {i for i in range(self.n)
                if any(self.valid(self.task.init, -1, kept, set())
                       for kept in self._subsets([j for j in range(self.n) if j != i]))}

    def consumers(self) -> list[tuple[int | str, str | None, int, list[Formula]]]:
        """(step or goal, snap, the state it reads, its formulas)."""
        found: list[tuple[int | str, str | None, int, list[Formula]]] = []
        for k, (_, j, kind) in enumerate(self.happenings):
            condition, _, _ = self._snap(k)
            found.append((j, None if kind == "at" else kind, k, condition))
        for j in self.last:
            if self._invariant(j):
                found.append((j, "over all", self.interval(j)[0], self._invariant(j)))
        found.append((GOAL, None, self.m, [*self.task.goal, *self.task.goal_formulas]))
        return found

    def makes(self, k: int, fact: Fact) -> bool:
        _, add, delete = self._snap(k)
        return fact.atom in add if fact.positive else (fact.atom in delete
                                                       and fact.atom not in add)

    def producers(self, fact: Fact, before: int) -> list[tuple[int | str, str | None]]:
        found: list[tuple[int | str, str | None]] = []
        if fact.holds_in(self.task.init) and not any(self.makes(k, fact.negated())
                                                     for k in range(before)):
            found.append((INIT, None))
        for k in range(before):
            if self.makes(k, fact) and not any(self.makes(x, fact.negated())
                                               for x in range(k + 1, before)):
                _, j, kind = self.happenings[k]
                found.append((j, None if kind == "at" else kind))
        return found

    def links(self) -> tuple[set[Link], set[CausalLink]]:
        demanders = self.demanders()
        links: set[Link] = set()
        causal: set[CausalLink] = set()
        for consumer, snap, read, formulas in self.consumers():
            state = self.states[read]
            used = {f for formula in formulas for f in support(formula, state)}
            starts = consumer != GOAL and snap in ("start", None)
            for fact in used:
                producers = self.producers(fact, read)
                steps = [p for p in producers if p[0] != INIT]
                nearest = max(steps, key=lambda p: self._position(p)) if steps else (INIT, None)
                causal.add(CausalLink(nearest[0], str(fact), consumer, nearest[1], snap))
                if starts and (fact, consumer) in demanders:
                    continue
                for producer, producer_snap in producers:
                    links.add(Link("E", producer, str(fact), consumer, producer_snap, snap,
                                   unchanged(self.task, fact)))
        for fact, i in demanders:
            snap = None if self.task.steps[i].end is None else "start"
            for producer, producer_snap in self.producers(fact, self.first[i]):
                links.add(Link("D", producer, str(fact), i, producer_snap, snap,
                                   unchanged(self.task, fact)))
        return links, causal

    def _position(self, producer: tuple[int | str, str | None]) -> int:
        step, snap = producer
        return self.last[int(step)] if snap == "end" else self.first[int(step)]


def assert_agrees_temporal(explanation: Explanation, task: Task) -> None:
    """As assert_agrees, for a temporal plan (design-temporal.md section 4)."""
    reference = TemporalReference(task)
    links, causal = reference.links()
    assert set(explanation.links) == links
    assert set(explanation.causal_links) == causal
    assert set(explanation.demanders) == {Demander(str(f), t) for f, t in reference.demanders()}
    assert set(explanation.superfluous_steps) == reference.superfluous_steps()


# -- planning (issue 25): the plans the planner and whynot must find, by plain search ----------

def shortest_plan_length(task: Task, start: frozenset[Atom], bound: int) -> int | None:
    """Breadth-first search: the fewest steps of the task's actions (its steps, taken as
    actions) from `start` to the goal, if at most `bound`."""
    seen = {start: 0}
    queue = deque([start])
    while queue:
        state = queue.popleft()
        if task.goal_holds(state):
            return seen[state]
        if seen[state] == bound:
            continue
        for action in task.steps:
            if action.applicable(state):
                after = action.apply(state)
                if after not in seen:
                    seen[after] = seen[state] + 1
                    queue.append(after)
    return None


def step_cost(action: Step) -> Decimal:
    """What an action costs: its cost under a metric, else 1."""
    return Decimal(1) if action.cost is None else action.cost


def cheapest_plan_cost(task: Task, start: frozenset[Atom],
                       bound: int | None = None) -> Decimal | None:
    """Uniform-cost search (Dijkstra): the least cost of a plan of the task's actions from
    `start` to the goal, of at most `bound` steps (None: of any length), if there is one.
    With a bound the nodes are (state, steps taken), since a cheap state reached in many
    steps may leave too few for the rest."""
    best: dict[tuple[frozenset[Atom], int], Decimal] = {}
    order = 0  # ties broken by insertion, so that states are never compared
    queue: list[tuple[Decimal, int, frozenset[Atom], int]] = [(Decimal(0), order, start, 0)]
    while queue:
        cost, _, state, depth = heapq.heappop(queue)
        key = (state, depth if bound is not None else 0)
        if key in best:
            continue
        best[key] = cost
        if task.goal_holds(state):
            return cost
        if bound is not None and depth == bound:
            continue
        for action in task.steps:
            if action.applicable(state):
                after = action.apply(state)
                next_key = (after, depth + 1 if bound is not None else 0)
                if next_key not in best:
                    order += 1
                    heapq.heappush(queue, (cost + step_cost(action), order, after, depth + 1))
    return None
