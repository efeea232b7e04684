"""The ground actions a planner needs: those reachable from a state, ignoring delete effects.

The planner (asp/plan.lp) chooses among ground actions, so every action that could ever be
applicable has to be grounded, and no more. Which those are is found by the relaxed
reachability that planners' grounders use: starting from the initial atoms, an action is
grounded when its positive precondition literals are all reachable atoms, and then every atom
it may add (its conditional effects' too) is reachable. Negative literals and the formulas'
negations are taken as satisfiable, so the set is an over-approximation: no action a plan can
use is missing.

The actions are grounded as the plan's steps are (task/grounding.py): each candidate is a
`PlanStep` handed to `ground`, so the planner's actions have exactly the preconditions and
effects that the explanation and the validator give the same step.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Iterator

from aspexplain.deadline import Deadline
from aspexplain.errors import Location, UnsupportedError
from aspexplain.pddl.domain import Action, Domain, Problem
from aspexplain.pddl.plan import PlanStep
from aspexplain.task.grounding import ground
from aspexplain.task.model import Atom, Fact, Formula, Step, Task

_HERE = Location("<planner>")
Key = tuple[str, tuple[str, ...]]  # an atom as lower-case keys: predicate and arguments


def _key(atom: Atom) -> Key:
    return atom.predicate.lower(), tuple(a.lower() for a in atom.args)


def _relaxed(formula: Formula, reached: set[Atom] | frozenset[Atom]) -> bool:
    """Whether `formula` may hold in some state whose true atoms are among `reached`."""
    if isinstance(formula, Fact):
        return not formula.positive or formula.atom in reached
    if formula.kind == "and":
        return all(_relaxed(part, reached) for part in formula.parts)
    return any(_relaxed(part, reached) for part in formula.parts)


def _may_add(step: Step) -> Iterator[Atom]:
    yield from step.add
    for effect in step.conditional:
        yield from effect.add


class _Bindings:
    """The parameter bindings of an action whose positive precondition literals are reached."""

    def __init__(self, domain: Domain, problem: Problem) -> None:
        self.domain = domain
        objects = {**domain.constants, **problem.objects}
        self.objects = sorted(objects)
        self.types = {key: typed.types for key, typed in objects.items()}
        self._of_type: dict[tuple[str, ...], list[str]] = {}

    def of_types(self, wanted: tuple[str, ...]) -> list[str]:
        found = self._of_type.get(wanted)
        if found is None:
            found = self._of_type[wanted] = [
                key for key in self.objects
                if any(self.domain.is_subtype(have, want)
                       for have in self.types[key] for want in wanted)]
        return found

    def of(self, action: Action, reached: dict[str, list[tuple[str, ...]]]) -> Iterator[
            tuple[str, ...]]:
        names = [p.name.text.lower() for p in action.parameters]
        positive = [lit.atom for lit in action.precondition
                    if lit.positive and lit.atom.predicate != "="]
        partial: list[dict[str, str]] = [{}]
        for template in positive:
            grown = []
            for binding in partial:
                for args in reached.get(template.predicate, ()):
                    if len(args) != len(template.terms):
                        continue
                    bound = dict(binding)
                    for term, arg in zip(template.terms, args, strict=True):
                        if not term.startswith("?"):
                            if term != arg:
                                break
                        elif bound.setdefault(term, arg) != arg:
                            break
                    else:
                        grown.append(bound)
            partial = grown
        choices = [self.of_types(p.types) for p in action.parameters]
        for binding in partial:
            if any(name in binding and binding[name] not in choice
                   for name, choice in zip(names, choices, strict=True)):
                continue
            free = [choice if name not in binding else [binding[name]]
                    for name, choice in zip(names, choices, strict=True)]
            yield from itertools.product(*free)


PLANS_SEQUENTIAL = "planning temporal domains is not supported"
# what follows it: for explain, report and why without a plan, and for whynot
GIVE_A_PLAN = "give a plan"
WHYNOT_SEQUENTIAL = "whynot plans its contrast, so it answers about sequential plans only"


def refuse_temporal(domain: Domain, then: str = "aspexplain plans sequential domains only") -> None:
    """The planner is sequential (asp/plan.lp chooses one instantaneous action a step): a
    domain with durative actions (design-temporal.md) is refused in one line at its first
    durative action, `PLANS_SEQUENTIAL` followed by `then`, rather than planned as if it had
    none or failing on the first plan checked."""
    for action in domain.actions.values():
        if action.durative is not None:
            raise UnsupportedError(f"durative action '{action.name.text}': {PLANS_SEQUENTIAL}"
                                   f"; {then}", action.name.location)


def reachable_actions(domain: Domain, problem: Problem, start: Iterable[Atom] | None = None,
                      deadline: Deadline | None = None) -> Task:
    """The problem as a task whose steps are every ground action reachable from `start` (the
    problem's initial state when None), in a fixed order: by action as the domain declares
    them, then by arguments. The task's init is `start`. Actions whose equalities fail, or
    whose precondition can never hold, are left out. A temporal domain: UnsupportedError."""
    refuse_temporal(domain)
    deadline = deadline or Deadline(None)
    base = ground(domain, problem, [], deadline)
    init = base.init if start is None else frozenset(start)
    reached: set[Atom] = set(init)
    by_predicate: dict[str, list[tuple[str, ...]]] = {}
    for atom in reached:
        key = _key(atom)
        by_predicate.setdefault(key[0], []).append(key[1])
    bindings = _Bindings(domain, problem)
    tried: set[tuple[str, tuple[str, ...]]] = set()
    waiting: list[Step] = []  # grounded, but not (yet) relaxed-applicable
    kept: dict[tuple[str, tuple[str, ...]], Step] = {}
    while True:
        fresh = [PlanStep(name, args, _HERE) for name, action in domain.actions.items()
                 for args in bindings.of(action, by_predicate) if (name, args) not in tried]
        tried.update((step.action, step.args) for step in fresh)
        deadline.check("grounding the planner's actions")
        if fresh:
            waiting += ground(domain, problem, fresh, deadline).steps
        grew = False
        still = []
        for step in waiting:
            if step.failed_equalities:
                continue
            if not (all(_relaxed(f, reached) for f in step.precondition)
                    and all(_relaxed(f, reached) for f in step.formulas)):
                still.append(step)
                continue
            kept[(step.action.lower(), tuple(a.lower() for a in step.args))] = step
            for atom in _may_add(step):
                if atom not in reached:
                    reached.add(atom)
                    key = _key(atom)
                    by_predicate.setdefault(key[0], []).append(key[1])
                    grew = True
        waiting = still
        if not grew and not fresh:
            break
    order = {name: i for i, name in enumerate(domain.actions)}
    steps = sorted(kept.values(), key=lambda s: (order[s.action.lower()], s.args))
    return Task.build(init, base.goal, (s._replace(index=i) for i, s in enumerate(steps)),
                      base.goal_formulas)


def relaxed_reachable(task: Task) -> frozenset[Atom]:
    """The atoms that some sequence of the task's actions may make true, ignoring deletes."""
    reached = set(task.init)
    grew = True
    while grew:
        grew = False
        for step in task.steps:
            if (all(_relaxed(f, reached) for f in step.precondition)
                    and all(_relaxed(f, reached) for f in step.formulas)):
                for atom in _may_add(step):
                    if atom not in reached:
                        reached.add(atom)
                        grew = True
    return frozenset(reached)


def unreachable_goals(task: Task) -> list[Formula]:
    """The goal facts and formulas that no sequence of actions can make true, even ignoring
    delete effects (a proof that there is no plan)."""
    reached = relaxed_reachable(task)
    goals: list[Formula] = [*task.goal, *task.goal_formulas]
    return [f for f in goals if not _relaxed(f, reached)]
