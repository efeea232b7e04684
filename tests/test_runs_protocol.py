"""The Runs interface (task/runs/protocol.py), one set of tests for every implementation.

Each implementation answers the deciders' questions about a random plan; every answer is held
against the definitions, worked out here by brute force (reference.py and plain runs over the
task's own steps). The STRIPS plans go through both implementations (STRIPS is ADL's special
case: the ADL runs must give the STRIPS answers), the ADL plans through the ADL one.
"""

from __future__ import annotations

from collections.abc import Callable

import pytest
from hypothesis import HealthCheck, given, settings

from aspexplain.deadline import Deadline
from aspexplain.task.model import Atom, Task
from aspexplain.task.runs import Runs, bits_of, runs_for
from aspexplain.task.runs.adl import AdlRuns
from aspexplain.task.runs.strips import StripsRuns
from aspexplain.task.sources import load
from conftest import EXAMPLES
from reference import Reference
from test_differential import random_plans as strips_plans
from test_differential_adl import random_plans as adl_plans

IMPLEMENTATIONS: dict[str, Callable[[Task], Runs]] = {
    "strips": StripsRuns,
    "adl": lambda task: AdlRuns(task, Deadline(None)),
}


def _bits(runs: Runs, state: frozenset[Atom]) -> int:
    """A state as the runs hold it: one literal (true or false) per atom."""
    return bits_of(runs.literal_of[fact] for fact in runs.fact_of
                   if fact.positive == (fact.atom in state))


def _greedy(task: Task, state: frozenset[Atom], steps: list[int]) -> frozenset[Atom]:
    for j in steps:
        if task.steps[j].applicable(state):
            state = task.steps[j].apply(state)
    return state


def _check(runs: Runs, task: Task) -> None:
    reference = Reference(task)
    n = len(task.steps)
    states = reference.states
    consumed = set(runs.goal)  # as decide.demanders keeps it: what steps t+1.. and the goal read
    for t, state, bits in runs.states_backwards():
        assert bits == _bits(runs, states[t])
        step = runs.step(bits, t)
        reaches = reference.reaches(states[t], t + 1)
        assert step.droppable in (None, reaches)
        # the negations left out in bulk are refuted
        asked = set(step.worth_asking(consumed, state))
        for fact in reference.holding_facts(t):
            negation = runs.literal_of[fact] ^ 1
            answer = step.demands(negation)
            demands = reference.reaches(states[t] ^ {fact.atom}, t + 1)
            assert answer in (None, demands)
            if negation in consumed and negation not in asked:
                assert not demands
        consumed.update(runs.pre[t])
        later = list(range(t + 1, n))
        greedy = reference.goal_holds(_greedy(task, states[t], later))
        assert runs.greedy_reaches(bits, t + 1) == greedy
        reached, _ = runs.greedy_reads(bits, later)
        assert reached == greedy
        if not runs.reaches_goal(runs.relaxed_final(bits, t + 1)):
            assert not reaches  # the relaxed run only refutes
        flips = [0] + [1 << runs.literal_of[f] | 1 << (runs.literal_of[f] ^ 1)
                       for f in reference.holding_facts(t)]
        mask = runs.greedy_over(later)(bits, flips, 0)
        for q, flip in enumerate(flips):
            start = states[t] if not flip else states[t] ^ {reference.holding_facts(t)[q - 1].atom}
            assert bool(mask >> q & 1) == reference.goal_holds(_greedy(task, start, later))
    superfluous = reference.superfluous_steps()
    assert not runs.necessary_steps(lambda: False) & superfluous
    for t, (relaxed, state, first) in enumerate(runs.starts_leaving_out()):
        without = [j for j in range(n) if j != t]
        greedy = reference.goal_holds(_greedy(task, states[0], without))
        assert runs.greedy_reaches(state, first, skip=t) == greedy
        if not runs.reaches_goal(runs.relaxed_final(relaxed, first, skip=t)):
            assert t not in superfluous


@pytest.mark.parametrize("name", IMPLEMENTATIONS)
@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.differing_executors])
@given(example=strips_plans())
def test_the_runs_of_strips_plans_keep_to_the_definitions(name: str, example) -> None:
    task = load(example.domain, example.problem, example.plan).task
    _check(IMPLEMENTATIONS[name](task), task)


# bytes the ADL runs may keep of the negated runs' results (adl.SPARE_MEMO): the default, and
# a few entries' worth, so that a run stops keeping them part of the way through
SPARE = {"default": None, "a few entries": 1_000}


@pytest.mark.parametrize("spare", SPARE)
@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.differing_executors])
@given(example=adl_plans())
def test_the_runs_of_adl_plans_keep_to_the_definitions(spare: str, example) -> None:
    task = load(example.domain, example.problem, example.plan).task
    runs = runs_for(task)
    assert isinstance(runs, AdlRuns) == task.adl  # a plan with no formulas is STRIPS
    if isinstance(runs, AdlRuns) and SPARE[spare] is not None:
        runs = AdlRuns(task, Deadline(None), spare_memo=SPARE[spare])
    _check(runs, task)


def test_runs_for_picks_the_semantics_of_the_task() -> None:
    strips = load(EXAMPLES / "coke" / "domain.pddl", EXAMPLES / "coke" / "problem.pddl",
                  EXAMPLES / "coke" / "plan").task
    tidy = load(EXAMPLES / "tidy" / "domain.pddl", EXAMPLES / "tidy" / "problem.pddl",
                EXAMPLES / "tidy" / "plan").task
    assert isinstance(runs_for(strips), StripsRuns)
    assert isinstance(runs_for(tidy), AdlRuns)
