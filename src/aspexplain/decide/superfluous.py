"""Superfluous steps: which steps some valid subsequence of the whole plan leaves out.

decide_all (decisions.py) calls `decide_superfluous` once its questions are answered. The
sound shortcuts are the runs' (runs/protocol.py): necessity proves a step is in every valid
subsequence; a step the search found droppable, or whose greedy run without it reaches the
goal, is superfluous; the relaxed run without it refutes; the rest go to the ASP search
(solver.omittable).
"""

from __future__ import annotations

from collections.abc import Callable, Container

from aspexplain.deadline import Deadline
from aspexplain.decide.decided import Decisions
from aspexplain.solve import solver
from aspexplain.task.runs import Runs


def decide_superfluous(lits: Runs, instance: Callable[[], str], shortcuts: bool,
                       droppable: dict[int, bool], decisions: Decisions, deadline: Deadline,
                       steps: Container[int] | None = None) -> None:
    """Steps some valid subsequence of the whole plan leaves out, into `decisions`; the runs
    that leave out step t start where the runs say (Runs.starts_leaving_out). With `steps`,
    only whether those steps are superfluous. `instance` writes the instance the search
    grounds, when there are steps left for it: its runs negate nothing."""
    open_steps: list[int] = []
    paths = decisions.paths
    necessary = lits.necessary_steps(deadline.passed) if shortcuts else set()
    for t, (relaxed, state, first) in enumerate(lits.starts_leaving_out()):
        if steps is not None and t not in steps:
            continue
        # what is settled without work is settled even after the deadline
        if t in necessary:
            paths["necessity"] += 1
            continue
        if shortcuts and droppable.get(t):
            decisions.superfluous_steps.add(t)  # the question the demanders' tests settled
        elif deadline.passed():
            decisions.undecided_steps.add(t)
        elif not shortcuts:
            open_steps.append(t)
        elif not lits.reaches_goal(lits.relaxed_final(relaxed, first, skip=t)):
            paths["relaxed"] += 1
        elif lits.greedy_reaches(state, first, skip=t):
            paths["greedy"] += 1
            decisions.superfluous_steps.add(t)
        else:
            open_steps.append(t)
    answers = solver.omittable(instance(), open_steps, deadline) if open_steps else {}
    paths["search"] += len(answers)
    for t in open_steps:
        if t not in answers:
            decisions.undecided_steps.add(t)
        elif answers[t]:
            decisions.superfluous_steps.add(t)
