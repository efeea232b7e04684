"""`aspexplain plan`: a shortest sequential plan, found in ASP (asp/plan.lp).

The actions reachable from the start state are grounded (reachable.py) and written as a
planning instance in the format of `aspexplain facts` (each action a step/2); clingo's
multi-shot solving grows the horizon until the goal is reached (solver.incremental_plan), so
the plan found has the fewest steps. Before it is returned, the plan is grounded again as a
user's plan would be and checked by the project's validator (task/validate.py).

With `:action-costs` and `(:metric minimize (total-cost))` each ground action carries its cost
(task/grounding.py), and the plan is the cheapest, not the shortest. Why the search finds it
(solver.incremental_plan, lib/plan_cost.lp): at each horizon n the model is the cheapest plan
of exactly n steps (a #minimize on cost), and horizons grow from the first that has a plan.
Once a plan of cost C is found, a cheaper plan costs at most C - 1 (costs are integers here,
scaled by a power of ten when some have decimals); if every action costs at least c_min > 0,
a plan of m steps costs at least m * c_min, so a cheaper one has m <= (C - 1) // c_min steps.
Horizons up to that bound (shrinking as cheaper plans are found) are solved asking for a cost
below C; when the bound is passed, no cheaper plan exists, of any length: the plan is the
cheapest (FOUND). Actions that cost 0 give no bound (any number of them costs nothing): then
the search stops at max_steps, and the plan is the cheapest of at most max_steps steps, not
proven the cheapest of all (UNPROVEN, exit 3 as for a time limit), unless it costs 0. Without
a metric every action costs 1, as in Fast Downward, so the cheapest plan is the shortest.
The plan file ends `; cost = N (unit cost)` when every action costs 1, else `; cost = N
(general cost)`, as Fast Downward writes it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from decimal import Decimal
from typing import Any, NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.errors import Location
from aspexplain.pddl.domain import Domain, Problem
from aspexplain.pddl.plan import PlanStep
from aspexplain.planning.reachable import reachable_actions, unreachable_goals
from aspexplain.solve import solver
from aspexplain.solve.instance import cost_scale, instance_facts, scaled_cost
from aspexplain.task.grounding import ground
from aspexplain.task.model import Atom, Step, Task, plan_cost
from aspexplain.task.validate import validate

DEFAULT_MAX_STEPS = 100

# why no plan was returned
FOUND = "found"
NO_PLAN = "no plan"  # proved: none of at most max_steps steps (or none at all)
TIMEOUT = "timeout"  # no plan found in time, or (with costs) the best found, not proven
UNPROVEN = "not proven optimal"  # the cheapest of at most max_steps steps, maybe not of all


class Planned(NamedTuple):
    """The outcome of planning: the plan's steps (as `(action arg ...)`), and `status`: FOUND
    (the plan has the fewest steps, or with costs is the cheapest: every shorter horizon was
    refuted, and every one at which a cheaper plan could be), NO_PLAN (no plan of at most
    `max_steps` steps; with `unsolvable`, none at all: the goal facts in `unreachable` cannot
    be made true even ignoring delete effects), UNPROVEN (with costs: the cheapest plan of at
    most `max_steps` steps, which a longer one might beat) or TIMEOUT (with costs, the steps
    are the best plan found before the time limit, if any)."""

    steps: tuple[str, ...]
    status: str
    max_steps: int
    actions: int = 0  # how many ground actions the planner chose among
    unreachable: tuple[str, ...] = ()
    planner: str = "asp"  # or "fast-downward"
    proof: str = ""  # NO_PLAN proved by other means than `unreachable`, worded
    # under a cost metric, the plan's cost (None: every step costs 1), and whether every
    # action costs 1 (Fast Downward's "unit cost")
    total: Decimal | None = None
    unit: bool = True
    # NO_PLAN within max_steps from Fast Downward with costs: its cheapest plan is longer,
    # which proves nothing of the dearer ones within the bound (worded)
    beyond: str = ""

    @property
    def found(self) -> bool:
        return self.status == FOUND

    @property
    def has_plan(self) -> bool:
        """Whether there are steps to print: a proven plan, or the best found unproven."""
        return self.found or self.status == UNPROVEN or (self.status == TIMEOUT
                                                         and bool(self.steps))

    @property
    def unsolvable(self) -> bool:
        return bool(self.unreachable)

    @property
    def costed(self) -> bool:
        """Whether plans are compared by cost (a metric), not by steps."""
        return self.total is not None

    @property
    def cost(self) -> Decimal | int:
        return len(self.steps) if self.total is None else self.total

    def plan_file(self) -> str:
        """The plan as an IPC plan file, saying which planner found it, with Fast Downward's
        closing cost comment."""
        found_by = ("Fast Downward (seq-opt-lmcut)" if self.planner == "fast-downward"
                    else "aspexplain's ASP planner (asp/plan.lp)")
        best = "the cheapest" if self.costed else "the fewest steps"
        if self.status == UNPROVEN:
            best = (f"the cheapest of at most {self.max_steps} steps, not proven the cheapest "
                    f"(a plan of more than {self.max_steps} steps might cost less)")
        elif self.status == TIMEOUT:
            best = "the cheapest found before the time limit, not proven the cheapest"
        kind = "unit cost" if self.unit else "general cost"
        return ("".join(f"{step}\n" for step in self.steps)
                + f"; {best}, found by {found_by}\n"
                + f"; cost = {shown_cost(self.cost)} ({kind})\n")

    def to_json(self) -> dict[str, Any]:
        cost = self.cost if self.has_plan else None
        return {"plan": list(self.steps), "status": self.status, "steps": len(self.steps),
                "cost": None if cost is None else json_cost(cost), "optimal": self.found,
                "metric": "total-cost" if self.costed else None,
                "max_steps": self.max_steps, "ground_actions": self.actions,
                "unreachable_goals": list(self.unreachable), "planner": self.planner}

    def why_none(self) -> str:
        """One line for a plan not found."""
        if self.proof:
            return f"no plan exists: {self.proof}"
        if self.unreachable:
            return ("no plan exists: the goal needs " + ", ".join(self.unreachable)
                    + ", which no sequence of actions makes true")
        if self.status == TIMEOUT:
            return "the time limit was reached before a plan was found"
        if self.beyond:
            return self.beyond
        return f"no plan of at most {self.max_steps} steps exists (--max-steps raises the bound)"


def shown_cost(cost: Decimal | int) -> str:
    """A cost as a plan file writes it: 12, 2.5 (no exponent, no trailing zeros)."""
    if isinstance(cost, int):
        return str(cost)
    return format(cost.normalize(), "f") if cost else "0"


def json_cost(cost: Decimal | int) -> int | float:
    """A cost as a JSON number: an integer when it is one."""
    if isinstance(cost, int) or cost == cost.to_integral_value():
        return int(cost)
    return float(cost)


def costed(actions: Task) -> bool:
    """Whether the task's actions carry costs (a cost metric)."""
    return any(step.cost is not None for step in actions.steps)


def _longest(actions: Task, scale: int) -> Callable[[int], int | None]:
    """For a cost metric: given the best cost found (scaled), the most steps a cheaper plan
    can have, or None when actions that cost 0 leave it unbounded (see the module's
    docstring)."""
    costs = [scaled_cost(step, scale) for step in actions.steps]
    positive = [c for c in costs if c > 0]
    zero = len(positive) < len(costs)

    def longest(best: int) -> int | None:
        if best <= 0:
            return -1  # nothing costs less than 0
        if zero or not positive:
            return None
        return (best - 1) // min(positive)

    return longest


def plan_actions(actions: Task, max_steps: int, deadline: Deadline) -> Planned:
    """A shortest plan (with costs, the cheapest) over the task's steps taken as the ground
    actions, from its init."""
    with_costs = costed(actions)
    unit = not with_costs or all(step.cost == 1 for step in actions.steps)
    base = Planned((), NO_PLAN, max_steps, len(actions.steps),
                   total=Decimal(0) if with_costs else None, unit=unit)
    unreachable = tuple(str(f) for f in unreachable_goals(actions))
    if unreachable:
        return base._replace(unreachable=unreachable)
    scale = cost_scale(actions) if with_costs else 1
    searched = solver.incremental_plan(instance_facts(actions, costs=True), max_steps, deadline,
                                       _longest(actions, scale) if with_costs else None)
    if searched.steps is None:
        return base._replace(status=NO_PLAN if searched.finished else TIMEOUT)
    chosen = [actions.steps[a] for a in searched.steps]
    status = (FOUND if searched.proven else UNPROVEN if searched.finished else TIMEOUT)
    return base._replace(steps=tuple(str(s) for s in chosen), status=status,
                         total=plan_cost(chosen) if with_costs else None)


def plan_steps(steps: Iterable[Step | str]) -> list[PlanStep]:
    """Steps, or their `(action arg ...)` text, as a plan file's steps, to ground again."""
    found = []
    for i, step in enumerate(steps):
        names = str(step).strip("()").split()
        found.append(PlanStep(names[0], tuple(names[1:]), Location("<planned>", i + 1)))
    return found


def checked(domain: Domain, problem: Problem, steps: Iterable[Step | str],
            start: Iterable[Atom] | None = None) -> Task:
    """The steps grounded as a user's plan and validated from `start` (the problem's init);
    a planned plan that the validator refuses is a bug of the planner, never the input's."""
    task = ground(domain, problem, plan_steps(steps))
    if start is not None:
        task = task._replace(init=frozenset(start))
    try:
        validate(task, "<planned>")
    except Exception as error:
        raise RuntimeError(f"the planner's plan is not valid ({error}): a bug in "
                           "aspexplain's planner") from None
    return task


def plan_problem(domain: Domain, problem: Problem, max_steps: int = DEFAULT_MAX_STEPS,
                 deadline: Deadline | None = None) -> tuple[Planned, Task | None]:
    """A shortest plan (with costs, the cheapest) for the problem, and, when one is found
    (also one not proven the cheapest), its ground task (validated)."""
    deadline = deadline or Deadline(None)
    planned = plan_actions(reachable_actions(domain, problem, deadline=deadline), max_steps,
                           deadline)
    if not planned.has_plan:
        return planned, None
    return planned, checked(domain, problem, planned.steps)
