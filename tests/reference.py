"""A tiny brute-force implementation of design.md section 3, to check the ASP against.

It follows the definitions word for word: memoised search over subsequences, no ASP, no
shortcuts. Results use the same typed values as `aspexplain.explanation`. Beyond STRIPS it
follows design-adl.md: steps apply with the conditional effects that fire in the state they
read, a producer's effects are those that fired in the plan's run, and a consumer uses the
support of its formulas (written out here, apart from aspexplain's own).
"""

from __future__ import annotations

from functools import cache

from aspexplain.explanation import GOAL, INIT, CausalLink, Demander, Explanation, Link
from aspexplain.task.model import Atom, Fact, Formula, Task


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
                    links.add(Link("E", p, str(fact), self.consumer(t)))
        for fact, t in demanders:
            for p in self.producers(fact, t):
                links.add(Link("D", p, str(fact), t))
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
