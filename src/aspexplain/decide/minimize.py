"""A shortest valid subsequence of a plan (`aspexplain minimize`), by ASP optimisation.

asp/minimize.lp chooses the steps that stay (lib/subsequence.lp: each is applicable where it
stands, and the goal is reached) and minimizes their number (lib/fewest_steps.lp). What it
leaves out are superfluous steps, and the plan it keeps has none: a valid subsequence of it
that left out one more step would be a shorter valid subsequence of the plan. A temporal
plan's subset keeps its steps whole at their own times (asp/temporal_minimize.lp), and is
written with them.
"""

from __future__ import annotations

from typing import Any, NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.task.model import Task
from aspexplain.task.timeline import shown_time


class Minimized(NamedTuple):
    """The plan, the steps a shortest valid subsequence keeps, and whether it is proven
    shortest (a time limit can stop the search at the shortest found so far)."""

    plan: tuple[str, ...]
    kept: tuple[int, ...]
    optimal: bool = True
    # a temporal plan: each step's line as a planner writes it, `TIME: (a x) [DURATION]`;
    # a subset keeps the times (design-temporal.md 4)
    timed: tuple[str, ...] = ()

    @property
    def removed(self) -> tuple[int, ...]:
        kept = set(self.kept)
        return tuple(j for j in range(len(self.plan)) if j not in kept)

    def to_json(self) -> dict[str, Any]:
        return {"plan": list(self.plan), "minimized": [self.plan[j] for j in self.kept],
                "kept": list(self.kept),
                "removed": [{"step": j, "action": self.plan[j]} for j in self.removed],
                "optimal": self.optimal}

    def plan_file(self) -> str:
        """The kept steps as an IPC plan file, with a closing comment as planners write."""
        lines = [(self.timed or self.plan)[j] for j in self.kept]
        lines.append(f"; {len(self.kept)} of {len(self.plan)} steps kept: "
                     + ("a shortest valid subsequence" if self.optimal
                        else "the shortest valid subsequence found in time"))
        return "\n".join(lines) + "\n"

    def removed_line(self) -> str:
        """The removed steps, for stderr."""
        if not self.removed:
            return "removed no step: the plan has no superfluous step"
        named = ", ".join(f"{j} {self.plan[j]}" for j in self.removed)
        return f"removed {len(self.removed)} of {len(self.plan)} steps: {named}"


def minimize_task(task: Task, timeout: float | None = None) -> Minimized:
    """A shortest valid subsequence of the task's (valid) plan."""
    kept, optimal = solver.shortest_subsequence(instance_facts(task, flips=()), len(task.steps),
                                                Deadline(timeout))
    timed = tuple(f"{shown_time(step.time)}: {step}"
                  + ("" if step.duration is None else f" [{shown_time(step.duration)}]")
                  for step in task.steps if step.time is not None)
    return Minimized(tuple(str(step) for step in task.steps), kept, optimal, timed)
