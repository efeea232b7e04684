"""Simulate the plan and refuse an invalid one, naming the step and each unsatisfied fact."""

from __future__ import annotations

from aspexplain.errors import InvalidPlanError, Location
from aspexplain.task import Atom, Task


def validate(task: Task, plan_file: str) -> list[frozenset[Atom]]:
    """Return the states s_0 .. s_n of a valid plan, or raise `InvalidPlanError` like VAL would."""
    state = task.init
    states = [state]
    for step in task.steps:
        unsatisfied = list(step.failed_equalities)
        unsatisfied += [str(f) for f in step.precondition if not f.holds_in(state)]
        if unsatisfied:
            raise InvalidPlanError(
                f"step {step.index} {step} is not applicable: unsatisfied "
                + ", ".join(unsatisfied),
                Location(plan_file, step.line),
            )
        state = step.apply(state)
        states.append(state)
    unmet = [str(f) for f in task.goal if not f.holds_in(state)]
    if unmet:
        raise InvalidPlanError(
            f"the goal is not reached after {len(task.steps)} step(s): unmet " + ", ".join(unmet),
            Location(plan_file),
        )
    return states
