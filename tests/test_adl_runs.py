"""What the ADL runs keep or run together, held against what they stand for.

- AdlRuns.settling, the sets that settle a step's precondition where two runs differ,
  against their definitions over sets of literals, worked out here from the task's own
  formulas. The sets are kept across the runs of different steps t by the literals the
  precondition reads, so the bases asked come in families that differ in one literal: a key
  that left out a literal the precondition reads would hand one base another's set.
- The greedy and relaxed runs of many negations taken together (AdlStep._greedy_together,
  _relaxed_together) against the same runs one at a time."""

from __future__ import annotations

import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import aspexplain.task.runs.adl as adl
from aspexplain.deadline import Deadline
from aspexplain.task.model import Fact, Formula, Step
from aspexplain.task.runs.adl import AdlRuns, AdlStep
from aspexplain.task.sources import load
from conftest import EXAMPLES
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


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_runs_taken_together_answer_as_each_run_alone(example) -> None:
    task = load(example.domain, example.problem, example.plan).task
    runs = AdlRuns(task, Deadline(None))
    for t, state, bits in runs.states_backwards():
        step = runs.step(bits, t)
        negations = sorted(n ^ 1 for n in state)
        alone = AdlStep(runs, bits, t)
        greedy = step._greedy_together(negations)
        relaxed = step._relaxed_together(negations)
        for q, negation in enumerate(negations):
            greedy_alone = alone._flipped_greedy_alone(negation)
            relaxed_alone = alone._flipped_relaxed_alone(negation)
            assert bool(greedy >> q & 1) == greedy_alone
            assert bool(relaxed >> q & 1) == relaxed_alone
            # a run taken together with no other: where it does nothing at a step that the
            # run from s_t does something at, they differ from then on
            assert step._greedy_together([negation]) == greedy_alone
            assert step._relaxed_together([negation]) == relaxed_alone


def test_a_batch_that_cannot_compile_in_time_leaves_the_runs_alone(monkeypatch) -> None:
    """Compiling a step for many runs is one call no poll can cut: when the time left does
    not afford it, the batch gives up (None) and each run goes alone, with the same answer."""
    paths = (EXAMPLES / "tidy" / name for name in ("domain.pddl", "problem.pddl", "plan"))
    task = load(*paths).task
    runs = AdlRuns(task, Deadline(3600))
    monkeypatch.setattr(adl, "SECONDS_PER_COMPILED_PART", 3600.0)  # an hour a part
    too_long = [k for k in range(runs.n) if not runs.sliceable(k)]  # those with formulas
    asked = 0
    for t, state, bits in runs.states_backwards():
        step = runs.step(bits, t)
        negations = sorted(n ^ 1 for n in state)
        if any(not runs.sliceable(k) for k in range(t + 1, runs.n)):
            assert step._greedy_together(negations) is None
            asked += 1
        alone = AdlStep(runs, bits, t)
        step._greedy.wait(negations)
        for negation in negations:
            assert step.flipped_greedy_reaches(negation) == alone._flipped_greedy_alone(negation)
    assert asked
    assert too_long and all(runs._sliced[k] is None for k in too_long)  # never compiled

