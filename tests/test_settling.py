"""AdlRuns.settling, the sets that settle a step's precondition where two runs differ, held
against their definitions over sets of literals, worked out here from the task's own
formulas. The sets are kept across the runs of different steps t by the literals the
precondition reads, so the bases asked come in families that differ in one literal: a key
that left out a literal the precondition reads would hand one base another's set."""

from __future__ import annotations

import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aspexplain.deadline import Deadline
from aspexplain.task.model import Fact, Formula, Step
from aspexplain.task.runs.adl import AdlRuns
from aspexplain.task.sources import load
from test_differential_adl import random_plans


def _holds(formula: Formula, literals: set[Fact]) -> bool:
    """A formula in negation normal form over a set of literals: a literal holds when it is
    in the set (both of an atom's may be)."""
    if isinstance(formula, Fact):
        return formula in literals
    parts = (_holds(part, literals) for part in formula.parts)
    return all(parts) if formula.kind == "and" else any(parts)


def _precondition(step: Step, literals: set[Fact]) -> bool:
    return (all(f in literals for f in step.precondition)
            and all(_holds(f, literals) for f in step.formulas))


def _check(runs: AdlRuns, step: Step, base: int) -> None:
    k = step.index
    facts = runs.fact_of
    over = {facts[i] for i in range(len(facts)) if base >> i & 1}
    every = range(len(facts))
    if _precondition(step, over):
        critical = runs.settling(k, base, True, True)
        for i in every:
            if base >> i & 1:
                assert bool(critical >> i & 1) == (not _precondition(step, over - {facts[i]}))
        support = runs.settling(k, base, True, False)
        assert support & ~base == 0
        assert _precondition(step, {facts[i] for i in every if support >> i & 1})
    else:
        enabling = runs.settling(k, base, False, True)
        for i in every:
            if not base >> i & 1:
                assert bool(enabling >> i & 1) == _precondition(step, over | {facts[i]})
        needs = runs.settling(k, base, False, False)
        assert not _precondition(step, over | {facts[i] for i in every if not needs >> i & 1})


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans(), st.randoms(use_true_random=False))
def test_the_sets_that_settle_a_precondition_keep_to_their_definitions(
        example, draw: random.Random) -> None:
    task = load(example.domain, example.problem, example.plan).task
    runs = AdlRuns(task, Deadline(None))
    literals = len(runs.fact_of)
    for step in task.steps:
        reads = runs.precondition_reads[step.index]
        for _ in range(4):
            base = draw.getrandbits(literals) if literals else 0
            _check(runs, step, base)
            # the same base but for one literal the precondition reads
            for i in range(literals):
                if reads >> i & 1:
                    _check(runs, step, base ^ 1 << i)
