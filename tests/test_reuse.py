"""Witnesses reused across questions (reuse.py): sound against the brute force, and used."""

from __future__ import annotations

from collections.abc import Callable

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aspexplain.decide import demanders as decisions
from aspexplain.decide.demanders import decide_all
from aspexplain.decide.reuse import WitnessPool
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.solve.questions import Question
from aspexplain.task.model import Atom, Fact
from aspexplain.task.runs import runs_for
from aspexplain.task.sources import load
from conftest import corpus_triples, needs_corpus
from reference import Reference
from test_differential import RandomPlan, random_plans
from test_differential_adl import RandomPlan as AdlPlan
from test_differential_adl import random_plans as adl_plans


def _check_the_pool(example: RandomPlan | AdlPlan, data: st.DataObject) -> None:
    task = load(example.domain, example.problem, example.plan).task
    if not task.steps:
        return
    reference = Reference(task)
    lits = runs_for(task)
    pool = WitnessPool(lits)
    for t, _, bits in lits.states_backwards():
        pool.states[t] = bits

    def start(fact: Fact | None, t: int) -> frozenset[Atom]:
        return reference.states[t] if fact is None else reference.states[t] ^ {fact.atom}

    def questions(t: int) -> list[Question]:
        return [(fact, t) for fact in [None, *reference.holding_facts(t)]]

    every = [q for t in range(len(task.steps)) for q in questions(t)]
    yes = {q for q in every if reference.reaches(start(*q), q[1] + 1)}
    for _ in range(3):
        question = data.draw(st.sampled_from(every))
        later = range(question[1] + 1, len(task.steps))
        kept = tuple(data.draw(st.lists(st.sampled_from(later), unique=True).map(sorted))
                     if later else ())
        if not reference.runs_to_goal(start(*question), kept):
            continue  # the search only ever hands over witnesses
        assert pool.found(question, kept, questions(question[1])) <= yes
        assert pool.settle(every) <= yes


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans(), st.data())
def test_a_reused_witness_says_yes_only_where_a_subsequence_reaches_the_goal(
        example: RandomPlan, data: st.DataObject) -> None:
    _check_the_pool(example, data)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(adl_plans(), st.data())
def test_a_reused_adl_witness_says_yes_only_where_a_subsequence_reaches_the_goal(
        example: AdlPlan, data: st.DataObject) -> None:
    # the pool is written once against both semantics' runs (runs.runs_for)
    _check_the_pool(example, data)


TERMES = [t for t in corpus_triples() if t.name in ("termes/p01", "termes/p03")]


@needs_corpus()
def test_reused_witnesses_settle_termes_questions_as_the_search_alone_does(monkeypatch) -> None:
    """On termes (where the greedy run seldom finds the witness) the pool settles questions
    that would go to the search, and every answer is the search's own."""
    settled = []
    original = WitnessPool.settle
    search_alone = solver.decide

    def counting(self: WitnessPool, questions: list[Question],
                 late: Callable[[], bool]) -> set[Question]:
        answer = original(self, questions, late)
        settled.append(len(answer))
        return answer

    for triple in TERMES:
        task = load(triple.domain, triple.problem, triple.plan).task
        instance = instance_facts(task)
        monkeypatch.setattr(WitnessPool, "settle", counting)
        reusing = decide_all(task, instance)
        monkeypatch.undo()
        monkeypatch.setattr(decisions.solver, "decide",
                            lambda i, q, d, p=lambda: None, reuse=None, specialise=None:
                            search_alone(i, q, d, p, specialise=specialise))
        searching = decide_all(task, instance)
        monkeypatch.undo()
        assert reusing == searching
    assert sum(settled) > 0
