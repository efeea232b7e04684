"""Simulate the plan and refuse an invalid one, naming the step and each unsatisfied fact."""

from __future__ import annotations

from aspexplain.errors import InvalidPlanError, Location
from aspexplain.task import Atom, Task


def validate(task: Task, plan_file: str) -> frozenset[Atom]:
    """Return the final state of a valid plan, or raise `InvalidPlanError` like VAL would.

    One state is kept and changed in place by each step's effects: a plan of 5,000 steps over
    16,000 atoms (visitall) would need gigabytes to keep every state.
    """
    state = set(task.init)
    for step in task.steps:
        unsatisfied = list(step.failed_equalities)
        unsatisfied += [str(f) for f in step.precondition if (f.atom in state) != f.positive]
        if unsatisfied:
            raise InvalidPlanError(
                f"step {step.index} {step} is not applicable: unsatisfied "
                + ", ".join(unsatisfied),
                Location(plan_file, step.line),
            )
        added = set(step.add)
        state.difference_update(a for a in step.delete if a not in added)
        state.update(added)
    unmet = [str(f) for f in task.goal if (f.atom in state) != f.positive]
    if unmet:
        raise InvalidPlanError(
            f"the goal is not reached after {len(task.steps)} step(s): unmet " + ", ".join(unmet),
            Location(plan_file),
        )
    return frozenset(state)
