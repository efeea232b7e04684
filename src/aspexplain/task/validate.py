"""Simulate the plan and refuse an invalid one, naming the step and each unsatisfied fact."""

from __future__ import annotations

from aspexplain.errors import InvalidPlanError, Location
from aspexplain.task.model import Atom, Fact, Formula, Task


def why_false(formula: Formula, state: set[Atom]) -> list[str]:
    """The parts of a false formula that fail, as VAL names them: each false fact of an
    `and`, the first false instance of a `forall`, and a whole `or` (every disjunct false)."""
    if isinstance(formula, Fact):
        return [] if formula.holds_in(state) else [str(formula)]
    if formula.holds_in(state):
        return []
    if formula.kind == "or":
        return [str(formula)]
    failing = [part for part in formula.parts if not part.holds_in(state)]
    if formula.quantified:
        failing = failing[:1]
    return [text for part in failing for text in why_false(part, state)]


def validate(task: Task, plan_file: str) -> frozenset[Atom]:
    """Return the final state of a valid plan, or raise `InvalidPlanError` like VAL would.

    One state is kept and changed in place by each step's effects: a plan of 5,000 steps over
    16,000 atoms (visitall) would need gigabytes to keep every state.
    """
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
