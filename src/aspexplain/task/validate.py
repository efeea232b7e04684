"""Simulate the plan and refuse an invalid one, naming the step and each unsatisfied fact."""

from __future__ import annotations

from typing import TYPE_CHECKING

from aspexplain.errors import InvalidPlanError, Location
from aspexplain.task.model import Atom, Task, why_false

if TYPE_CHECKING:
    from decimal import Decimal

__all__ = ["validate", "why_false"]


def validate(task: Task, plan_file: str, epsilon: Decimal | None = None) -> frozenset[Atom]:
    """Return the final state of a valid plan, or raise `InvalidPlanError` like VAL would.
    A temporal plan is checked over its happenings (timeline.validate_temporal), interfering
    snaps at least `epsilon` apart (timeline.EPSILON by default, VAL's).

    One state is kept and changed in place by each step's effects: a plan of 5,000 steps over
    16,000 atoms (visitall) would need gigabytes to keep every state.
    """
    if task.temporal:
        # the timeline (and decimal) is imported for a temporal plan only: issue 24's start-up
        from aspexplain.task.timeline import EPSILON, validate_temporal

        return validate_temporal(task, plan_file, EPSILON if epsilon is None else epsilon)
    state = set(task.init)
    for step in task.steps:
        unsatisfied = list(step.failed_equalities)
        unsatisfied += [str(f) for f in step.precondition if (f.atom in state) != f.positive]
        unsatisfied += [text for f in step.formulas for text in why_false(f, state)]
        if unsatisfied:
            raise InvalidPlanError(
                f"step {step.index} {step} is not applicable: unsatisfied "
                + ", ".join(unsatisfied),
                Location(plan_file, step.line),
            )
        if step.conditional:
            made = step.effects_in(state)
            state.difference_update(f.atom for f in made if not f.positive)
            state.update(f.atom for f in made if f.positive)
            continue
        added = set(step.add)
        state.difference_update(a for a in step.delete if a not in added)
        state.update(added)
    unmet = [str(f) for f in task.goal if (f.atom in state) != f.positive]
    unmet += [text for f in task.goal_formulas for text in why_false(f, state)]
    if unmet:
        raise InvalidPlanError(
            f"the goal is not reached after {len(task.steps)} step(s): unmet " + ", ".join(unmet),
            Location(plan_file),
        )
    return frozenset(state)
