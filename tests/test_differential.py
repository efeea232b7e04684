"""Property: on random small plans, the ASP gives exactly what the brute-force reference gives.

Random problems have negative preconditions and goals, atoms both added and deleted by one
step, and re-produced facts. They are written as PDDL text and explained through the public
API, so the reader and grounding are exercised too; the plain ASP search (no shortcuts) is
compared as well.
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import aspexplain
from aspexplain import solver
from aspexplain.api import explain_task
from aspexplain.sources import load
from reference import assert_agrees

OBJECTS = ("a", "b")
ATOMS = ("(p a)", "(p b)", "(q)", "(r a b)", "(r b a)")


@dataclass(frozen=True)
class RandomPlan:
    domain: str
    problem: str
    plan: str


def _pddl_literal(atom: str, positive: bool) -> str:
    return atom if positive else f"(not {atom})"


@st.composite
def random_plans(draw: st.DrawFn) -> RandomPlan:
    atoms = draw(st.lists(st.sampled_from(ATOMS), min_size=2, max_size=4, unique=True))
    state = {a for a in atoms if draw(st.booleans())}
    init = sorted(state)
    actions, plan = [], []
    for index in range(draw(st.integers(min_value=0, max_value=7))):
        # preconditions are drawn from what holds now, so the plan is valid by construction
        pre = [(a, a in state) for a in atoms if draw(st.booleans())]
        add = [a for a in atoms if draw(st.integers(0, 2)) == 0]
        delete = [a for a in atoms if draw(st.integers(0, 2)) == 0]
        state = (state - set(delete)) | set(add)
        precondition = " ".join(_pddl_literal(a, v) for a, v in pre)
        effect = " ".join([*add, *(f"(not {a})" for a in delete)])
        actions.append(
            f"(:action act{index} :parameters ()"
            f" :precondition (and {precondition}) :effect (and {effect}))"
        )
        plan.append(f"(act{index})")
    goal = [(a, a in state) for a in atoms if draw(st.booleans())]
    domain = (
        "(define (domain random) (:requirements :strips :negative-preconditions)"
        f" (:constants {' '.join(OBJECTS)}) (:predicates (p ?x) (q) (r ?x ?y)) "
        + " ".join(actions) + ")"
    )
    problem = (
        f"(define (problem random-p) (:domain random) (:init {' '.join(init)})"
        f" (:goal (and {' '.join(_pddl_literal(a, v) for a, v in goal)})))"
    )
    return RandomPlan(domain, problem, ";".join(plan))


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_asp_equals_brute_force(example: RandomPlan) -> None:
    explanation = aspexplain.explain(example.domain, example.problem, example.plan)
    assert_agrees(explanation, load(example.domain, example.problem, example.plan).task)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_plain_search_equals_shortcuts(example: RandomPlan) -> None:
    task = load(example.domain, example.problem, example.plan).task
    assert explain_task(task, shortcuts=False) == explain_task(task)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_the_search_grounded_a_step_at_a_time_equals_brute_force(example: RandomPlan) -> None:
    # solver.decide grounds the steps in chunks of CHUNK candidates: with one candidate, each
    # step's questions are a program of their own, for the plain search and the fast path
    task = load(example.domain, example.problem, example.plan).task
    chunk = solver.CHUNK
    solver.CHUNK = 1
    try:
        for shortcuts in (False, True):
            assert_agrees(explain_task(task, shortcuts=shortcuts), task)
    finally:
        solver.CHUNK = chunk
