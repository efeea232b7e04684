"""The plan's own run beyond STRIPS: the Python front-end (plan_uses.py) gives link_windows.lp
exactly the fired/2 and uses/2 that asp/plan_uses.lp shows, on the ADL examples, on random
ADL problems and on ../shared/corpus-adl (skipped when absent)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings

from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.solve.plan_uses import plan_uses_facts
from aspexplain.task.model import Task
from aspexplain.task.sources import load
from conftest import CORPUS_ADL, EXAMPLES, Triple, corpus_triples
from test_differential_adl import RandomPlan, random_plans

ADL_TRIPLES = corpus_triples(CORPUS_ADL)


def _same(task: Task) -> str:
    python = plan_uses_facts(task)
    assert python == solver.plan_uses_asp(instance_facts(task))
    return python


@pytest.mark.parametrize("folder", ["lamp", "tidy"])
def test_examples_fired_and_uses_equal_asp(folder: str) -> None:
    path = EXAMPLES / folder
    task = load(path / "domain.pddl", path / "problem.pddl", path / "plan").task
    assert task.adl
    assert "uses(" in _same(task)


def test_lamp_is_design_adl_worked_example() -> None:
    """design-adl.md section 5: only the condition (not (on)) fires at step 0; step 0 uses
    (not (on)); read's precondition is a plain fact (pre/2), not a use."""
    path = EXAMPLES / "lamp"
    task = load(path / "domain.pddl", path / "problem.pddl", path / "plan").task
    facts = _same(task)
    assert 'uses(neg("(on)"),0).' in facts.splitlines()
    assert [line for line in facts.splitlines() if line.startswith("fired(")] == ["fired(1,0)."]


def test_strips_gives_nothing() -> None:
    path = EXAMPLES / "coke"
    task = load(path / "domain.pddl", path / "problem.pddl", path / "plan").task
    assert not task.adl and plan_uses_facts(task) == ""


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_random_adl_fired_and_uses_equal_asp(example: RandomPlan) -> None:
    task = load(example.domain, example.problem, example.plan).task
    if task.adl:
        _same(task)
    else:
        assert plan_uses_facts(task) == ""


@pytest.mark.skipif(not ADL_TRIPLES, reason=f"no ADL corpus at {CORPUS_ADL}")
@pytest.mark.parametrize("triple", ADL_TRIPLES, ids=lambda t: t.name)
def test_corpus_adl_fired_and_uses_equal_asp(triple: Triple) -> None:
    _same(load(triple.domain, triple.problem, triple.plan).task)
