"""The contrastive questions of `aspexplain whynot` (issue 25): "why not B instead of step S?",
"why not without B?" and "why not without step S?".

- `instead`: keep the steps before S, do B there, and plan the rest (fewest steps; with
  action costs and `(:metric minimize (total-cost))`, the cheapest rest, so the cheapest plan
  that does B at S). The
  verdict is NOT_APPLICABLE (B's unsatisfied preconditions in s_S, each with what made it so:
  the last earlier step that made it false, or Init), NO_PLAN (B can be done, but no plan of
  at most `max_steps` steps in all reaches the goal from there; the goal facts that cannot be
  reached even alone within the bound are named) or PLAN (the contrast plan).
- `without`: the shortest (with costs, the cheapest) plan that never does B (PLAN), or
  NO_PLAN.
- `skip`: the plan without step S: VALID, or INVALID with the validator's message.

Here are only the plans and verdicts; the explanation of B in the contrast plan, and the
words, come from the stages above (api.whynot, words/whynot.py).
"""

from __future__ import annotations

from decimal import Decimal
from typing import Any, NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.errors import InvalidPlanError, PlanError, UsageError
from aspexplain.pddl.domain import Domain, Problem
from aspexplain.pddl.plan import parse_compact
from aspexplain.planning.planner import (
    TIMEOUT,
    UNPROVEN,
    Planned,
    checked,
    json_cost,
    plan_actions,
)
from aspexplain.planning.reachable import reachable_actions
from aspexplain.task.grounding import ground
from aspexplain.task.model import Atom, Fact, Formula, Step, Task, plan_cost
from aspexplain.task.validate import validate, why_false

INSTEAD, WITHOUT, SKIP = "instead", "without", "skip"
NOT_APPLICABLE, NO_PLAN, PLAN, VALID, INVALID = (
    "not-applicable", "no-plan", "plan", "valid", "invalid")
INIT = "init"


class Unmet(NamedTuple):
    """An unsatisfied precondition of B: the fact (or a formula's failing part, as VAL
    names it) and what in the plan made it so: a step number, INIT, or None for what no
    state can satisfy (a failed equality) or a formula that no one step falsified."""

    fact: str
    made_by: int | str | None


class Contrast(NamedTuple):
    """The answer to one contrastive question; see the module docstring."""

    question: str  # INSTEAD, WITHOUT or SKIP
    step: int | None  # S (None for WITHOUT)
    action: str  # B (for SKIP, the step left out)
    given: tuple[str, ...]  # the user's plan
    verdict: str
    max_steps: int
    unmet: tuple[Unmet, ...] = ()
    out_of_reach: tuple[str, ...] = ()
    contrast: tuple[str, ...] | None = None
    message: str | None = None  # SKIP, INVALID: the validator's message
    unsolvable: bool = False  # NO_PLAN of any length: a goal cannot be made true at all
    # under a cost metric (action costs): plans are compared by cost, not by steps
    costed: bool = False
    given_cost: Decimal | int = 0  # the given plan's cost (its steps without a metric)
    contrast_cost: Decimal | int | None = None
    # False for a contrast plan that is the cheapest of at most max_steps steps only (actions
    # that cost 0, or a bound past max_steps, leave a longer, cheaper one possible)
    proven: bool = True

    @property
    def first_difference(self) -> int | None:
        """The first step where the contrast plan and the given plan differ (None: none)."""
        if self.contrast is None:
            return None
        for i, (a, b) in enumerate(zip(self.contrast, self.given, strict=False)):
            if a != b:
                return i
        return None if len(self.contrast) == len(self.given) else min(
            len(self.contrast), len(self.given))

    def to_json(self) -> dict[str, Any]:
        return {
            "question": self.question, "step": self.step, "action": self.action,
            "verdict": self.verdict,
            "given": {"plan": list(self.given), "steps": len(self.given),
                      "cost": json_cost(self.given_cost)},
            "metric": "total-cost" if self.costed else None,
            "unmet": [{"fact": u.fact, "made_by": u.made_by} for u in self.unmet],
            "max_steps": self.max_steps, "out_of_reach": list(self.out_of_reach),
            "contrast": None if self.contrast is None else {
                "plan": list(self.contrast), "steps": len(self.contrast),
                "cost": json_cost(len(self.contrast) if self.contrast_cost is None
                                  else self.contrast_cost),
                "optimal": self.proven},
            "first_difference": self.first_difference, "message": self.message,
            "unsolvable": self.unsolvable,
        }


def ground_action(domain: Domain, problem: Problem, text: str, option: str) -> Step:
    """B, given as `(action arg ...)`, grounded in the problem (a bad name: one line)."""
    steps = parse_compact(text, option)
    if len(steps) != 1:
        raise UsageError(f"{option} '{text}': give one action, such as '(move a b)'")
    try:
        return ground(domain, problem, steps).steps[0]
    except PlanError as error:  # said of B, not of a plan's "step 0"
        raise PlanError(error.message.removeprefix("step 0 "), error.location) from None


def _last_falsifier(task: Task, fact: Fact, before: int) -> int | str:
    """The last step before `before` that made `fact` false in the plan's run, else INIT."""
    wanted = fact.negated()
    for j in range(before - 1, -1, -1):
        if wanted in task.made(j):
            return j
    return INIT


def _unmet(task: Task, action: Step, state: frozenset[Atom], at: int) -> list[Unmet]:
    found = [Unmet(text, None) for text in action.failed_equalities]
    for fact in action.precondition:
        if not fact.holds_in(state):
            found.append(Unmet(str(fact), _last_falsifier(task, fact, at)))
    facts = {str(Fact(a, p)): Fact(a, p) for a in task.atoms for p in (True, False)}
    for formula in action.formulas:
        for text in why_false(formula, set(state)):
            part = facts.get(text)
            found.append(Unmet(text, None if part is None else _last_falsifier(task, part, at)))
    return found


def _unit(actions: Task) -> Task:
    """The actions without their costs: whether a goal can be reached at all needs no
    cheapest plan, only the shortest."""
    return actions._replace(steps=tuple(s._replace(cost=None) for s in actions.steps))


def _out_of_reach(actions: Task, max_steps: int, deadline: Deadline) -> tuple[str, ...]:
    """The goal facts (and formulas) that no plan of at most max_steps steps makes true, each
    planned for alone."""
    actions = _unit(actions)
    goals: list[Formula] = [*actions.goal, *actions.goal_formulas]
    missing = []
    for goal in goals:
        alone = (actions._replace(goal=(goal,), goal_formulas=()) if isinstance(goal, Fact)
                 else actions._replace(goal=(), goal_formulas=(goal,)))
        planned = plan_actions(alone, max_steps, deadline)
        if not planned.found and planned.status != TIMEOUT:
            missing.append(str(goal))
    return tuple(missing)


def _base(question: str, step: int | None, action: str, task: Task, verdict: str,
          max_steps: int, costed: bool) -> Contrast:
    steps = task.steps
    return Contrast(question, step, action, tuple(str(s) for s in steps), verdict, max_steps,
                    costed=costed, given_cost=plan_cost(steps) if costed else len(steps))


def _with_plan(base: Contrast, contrast: tuple[str, ...], task: Task, planned: Planned
               ) -> Contrast:
    """The PLAN verdict: the contrast plan, with its cost from its ground task."""
    return base._replace(verdict=PLAN, contrast=contrast,
                         contrast_cost=plan_cost(task.steps) if base.costed else len(contrast),
                         proven=planned.status != UNPROVEN)


def instead(domain: Domain, problem: Problem, task: Task, step: int, action_text: str,
            max_steps: int, deadline: Deadline | None = None) -> tuple[Contrast, Task | None]:
    """Why not B instead of step `step`? With a contrast plan, also its ground task."""
    deadline = deadline or Deadline(None)
    given = tuple(str(s) for s in task.steps)
    action = ground_action(domain, problem, action_text, "--instead")
    if str(action).lower() == given[step].lower():
        raise UsageError(f"--instead {action}: step {step} already is {given[step]}")
    state = task.states()[step]
    base = _base(INSTEAD, step, str(action), task, NOT_APPLICABLE, max_steps, problem.metric)
    if not action.applicable(state):
        return base._replace(unmet=tuple(_unmet(task, action, state, step))), None
    after = action.apply(state)
    left = max(0, max_steps - step - 1)
    actions = reachable_actions(domain, problem, after, deadline)
    # with costs, the cheapest rest: the steps before and B are fixed, so the cheapest plan
    # that does B at `step`
    planned = plan_actions(actions, left, deadline)
    if planned.status == TIMEOUT:
        return base._replace(verdict=TIMEOUT), None
    if not planned.has_plan:
        return base._replace(verdict=NO_PLAN, unsolvable=planned.unsolvable,
                             out_of_reach=_out_of_reach(actions, left, deadline)), None
    contrast = (*given[:step], str(action), *planned.steps)
    contrast_task = checked(domain, problem, contrast)
    return _with_plan(base, contrast, contrast_task, planned), contrast_task


def without(domain: Domain, problem: Problem, task: Task, action_text: str, max_steps: int,
            deadline: Deadline | None = None) -> tuple[Contrast, Task | None]:
    """Why not without B? The shortest (with costs, the cheapest) plan that never does B."""
    deadline = deadline or Deadline(None)
    action = ground_action(domain, problem, action_text, "--without")
    banned = str(action).lower()
    actions = reachable_actions(domain, problem, deadline=deadline)
    kept = [s for s in actions.steps if str(s).lower() != banned]
    actions = Task.build(actions.init, actions.goal,
                         (s._replace(index=i) for i, s in enumerate(kept)),
                         actions.goal_formulas)
    base = _base(WITHOUT, None, str(action), task, NO_PLAN, max_steps, problem.metric)
    planned = plan_actions(actions, max_steps, deadline)
    if planned.status == TIMEOUT:
        return base._replace(verdict=TIMEOUT), None
    if not planned.has_plan:
        return base._replace(unsolvable=planned.unsolvable,
                             out_of_reach=_out_of_reach(actions, max_steps, deadline)), None
    contrast_task = checked(domain, problem, planned.steps)
    return _with_plan(base, planned.steps, contrast_task, planned), contrast_task


def skip(task: Task, step: int) -> Contrast:
    """Why not without step `step`? The plan without it, checked by the validator (steps
    numbered as in the whole plan)."""
    given = tuple(str(s) for s in task.steps)
    rest = tuple(s for s in task.steps if s.index != step)
    base = _base(SKIP, step, given[step], task, VALID, len(given),
                 any(s.cost is not None for s in task.steps))
    base = base._replace(contrast=tuple(str(s) for s in rest),
                         contrast_cost=plan_cost(rest) if base.costed else len(rest))
    try:
        validate(task._replace(steps=rest), "")
    except InvalidPlanError as error:
        return base._replace(verdict=INVALID, message=error.message)
    return base
