"""The runs: a ground task's atoms numbered, and the relaxed and greedy runs over its steps.

Takes a `Task` (task.py); gives its `Runs` (protocol.py), the one interface the deciders
(decisions.py, superfluous.py, reuse.py) ask, with one implementation per semantics:
strips.StripsRuns (bit-set runs, the necessity fixpoint), adl.AdlRuns (formulas compiled
to tests of the bits, conditional effects) and temporal.TemporalRuns (durative actions: the
runs over happenings, steps kept whole). `runs_for` picks the implementation; it is the
only place that tells the semantics apart.

Public names: runs_for, Runs, StepTests, GreedyRuns, bits_of, ones.
"""

from __future__ import annotations

from aspexplain.deadline import Deadline
from aspexplain.task.model import Task
from aspexplain.task.runs.numbering import bits_of, ones
from aspexplain.task.runs.protocol import GreedyRuns, Runs, StepTests
from aspexplain.task.runs.strips import StripsRuns

__all__ = ["GreedyRuns", "Runs", "StepTests", "bits_of", "ones", "runs_for"]


def runs_for(task: Task, deadline: Deadline | None = None) -> Runs:
    """The runs of the task's semantics: temporal when its steps have times (task.temporal),
    ADL when it goes beyond STRIPS (task.adl), whose compilation of the formulas polls
    `deadline`."""
    if task.temporal:
        # imported here: a sequential plan's start-up does not load the temporal runs
        from aspexplain.task.runs.temporal import TemporalRuns

        return TemporalRuns(task, deadline)
    if task.adl:
        # imported here too: a STRIPS plan's start-up does not load the formulas' compiler
        from aspexplain.task.runs.adl import AdlRuns

        return AdlRuns(task, deadline)
    return StripsRuns(task)
