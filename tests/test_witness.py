"""Witnesses: every demander has one, and each is checked by running it (tests/reference.py).

A witness of DEMANDER(e, t) is a subsequence of steps t+1.. that, run from s_t with e negated,
is applicable and reaches the goal. The default ones come from the greedy run or an answer
set, pruned; `--shortest-witness` ones from an ASP optimisation, and must be as short as the
brute force's shortest.
"""

from __future__ import annotations

import json

import pytest
from hypothesis import HealthCheck, given, settings

from aspexplain.api import explain_task
from aspexplain.decide.witness import witnesses
from aspexplain.errors import InvalidPlanError
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.task.model import Atom, Fact, Task
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from aspexplain.words.why import demander_witnesses, fact_index
from conftest import CORPUS_ADL, EXAMPLES, Triple, corpus_triples, needs_corpus, run_cli
from reference import Reference, TemporalReference
from test_differential import RandomPlan, random_plans
from test_examples import RUNS

SHORTEST_MAX_STEPS = 30  # the corpus plans whose shortest witnesses are computed too
SAMPLED_FROM = 40  # steps: a longer corpus plan has a sample of its witnesses checked
WITNESS_SAMPLE = 40  # demanders


def _example_tasks() -> dict[str, Task]:
    tasks = {}
    for run, (folder, problem, _) in RUNS.items():
        path = EXAMPLES / folder
        tasks[run] = load(path / "domain.pddl", path / problem, path / "plan").task
    return tasks


EXAMPLE_TASKS = _example_tasks()


def _check_witnesses(task: Task, shortest: bool = False, shortcuts: bool = True,
                     sample: int | None = None) -> dict[tuple[str, int], tuple[int, ...]]:
    """Every demander's witness (with `sample`, those of at most that many demanders, evenly
    spaced in the explanation's order), each checked by running it; keyed by (fact, step)."""
    explanation = explain_task(task)
    # the plan is explained completely, a paragraph per step (for the corpus's long plans
    # this is the only place that says so: explaining them is the cost of this test)
    assert explanation.complete
    assert len(explanation.explanations) >= len(task.steps)
    demanders = list(explanation.demanders)
    if sample is not None and len(demanders) > sample:
        demanders = [demanders[i * len(demanders) // sample] for i in range(sample)]
    if shortcuts and len(demanders) == len(explanation.demanders):
        found = demander_witnesses(task, explanation, shortest)
    else:
        facts = fact_index(task)
        found = witnesses(task, instance_facts(task),
                          [(facts[d.fact], d.step) for d in demanders], shortest,
                          shortcuts=shortcuts)
    assert {(str(f), t) for f, t in found} == {(d.fact, d.step) for d in demanders}
    if task.temporal:
        # design-temporal.md 4: the kept steps, whole and at their own times, with the ends
        # of the steps running at the start of t, from the state it reads with fact negated
        reference = TemporalReference(task)
        for (fact, t), steps in found.items():
            k = reference.first[t]
            running = {j for j in reference.last if reference.first[j] < k < reference.last[j]}
            state = reference.states[k]
            assert fact.holds_in(state) and all(reference.first[j] > k for j in steps)
            assert reference.valid(state ^ {fact.atom}, k, set(steps), running), (fact, t)
        return {(str(fact), t): steps for (fact, t), steps in found.items()}
    states = task.states()
    for (fact, t), steps in found.items():
        assert runs_from_negated(task, states[t], fact, t, steps), (str(fact), t, steps)
    return {(str(fact), t): steps for (fact, t), steps in found.items()}


def runs_from_negated(task: Task, state: frozenset[Atom], fact: Fact, t: int,
                      steps: tuple[int, ...]) -> bool:
    """The steps, later than t and in plan order, form a valid plan from `state` (s_t) with
    `fact`, which holds there, negated: validate.py's simulation says so."""
    if not (fact.holds_in(state) and list(steps) == sorted(set(steps))
            and all(t < j < len(task.steps) for j in steps)):
        return False
    flipped = task._replace(init=state ^ {fact.atom},
                      steps=tuple(task.steps[j] for j in steps))
    try:
        validate(flipped, "<witness>")
    except InvalidPlanError:
        return False
    return True


@pytest.mark.parametrize("run", sorted(EXAMPLE_TASKS))
def test_every_example_demander_has_a_valid_witness(run: str) -> None:
    default = _check_witnesses(EXAMPLE_TASKS[run])
    shortest = _check_witnesses(EXAMPLE_TASKS[run], shortest=True)
    assert all(len(shortest[key]) <= len(steps) for key, steps in default.items())


def test_door_witnesses_are_those_of_the_issue() -> None:
    """D(Init, not labOpen, 0): moving alone would have sufficed; with the robot in the lab
    already, nothing more was needed before step 0, and closing the door before step 1."""
    found = _check_witnesses(EXAMPLE_TASKS["door"])
    assert found == {("(not (labOpen))", 0): (1,), ("(not (inLab))", 0): (),
                     ("(not (inLab))", 1): (2,), ("(not (soundProtected))", 2): ()}


@needs_corpus()
@pytest.mark.parametrize("triple", corpus_triples(), ids=lambda t: t.name)
def test_every_corpus_demander_has_a_valid_witness(triple: Triple) -> None:
    """Every demander's witness of a plan of at most SAMPLED_FROM steps; of a longer plan, an
    evenly spaced sample of WITNESS_SAMPLE demanders' (visitall p06's 9,980 witnesses hold 8.5
    million steps: checking them all was a tenth of the suite, and repeats one check)."""
    task = load(triple.domain, triple.problem, triple.plan).task
    default = _check_witnesses(task, sample=WITNESS_SAMPLE if triple.length > SAMPLED_FROM
                               else None)
    if triple.length <= SHORTEST_MAX_STEPS:
        shortest = _check_witnesses(task, shortest=True)
        assert all(len(shortest[key]) <= len(steps) for key, steps in default.items())


ADL_MAX_STEPS = 25  # the ADL corpus plans whose witnesses (all from the ASP) are checked


@pytest.mark.skipif(not corpus_triples(CORPUS_ADL), reason=f"no ADL corpus at {CORPUS_ADL}")
@pytest.mark.parametrize("triple", [t for t in corpus_triples(CORPUS_ADL)
                                    if t.length <= ADL_MAX_STEPS], ids=lambda t: t.name)
def test_every_adl_corpus_demander_has_a_valid_witness(triple: Triple) -> None:
    """Conditional effects and formulas: validate.py's ADL simulation checks each witness."""
    _check_witnesses(load(triple.domain, triple.problem, triple.plan).task)


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_witnesses_are_valid_and_shortest_ones_minimal(example: RandomPlan) -> None:
    task = load(example.domain, example.problem, example.plan).task
    default = _check_witnesses(task)
    reference = Reference(task)
    for (fact, t), steps in default.items():  # the brute force's check agrees
        assert reference.is_witness(reference_fact(task, fact), t, steps)
    _check_witnesses(task, shortcuts=False)  # every witness from an answer set
    shortest = _check_witnesses(task, shortest=True)
    facts = fact_index(task)
    for (fact, t), steps in shortest.items():
        assert len(steps) == reference.shortest_witness_length(facts[fact], t)
        assert len(steps) <= len(default[fact, t])
    # solver.witness_steps grounds its questions in chunks of WITNESS_CHUNK: with chunks of
    # one, each step's questions are a program of their own
    least = solver.WITNESS_CHUNK
    solver.WITNESS_CHUNK = 1
    try:
        for (fact, t), steps in _check_witnesses(task, shortcuts=False).items():
            assert reference.is_witness(facts[fact], t, steps)
        for (fact, t), steps in _check_witnesses(task, shortest=True).items():
            assert len(steps) == reference.shortest_witness_length(facts[fact], t)
    finally:
        solver.WITNESS_CHUNK = least


def reference_fact(task: Task, fact: str) -> Fact:
    return fact_index(task)[fact]


def test_json_gives_every_demander_and_d_link_its_witness() -> None:
    result = run_cli("explain", str(EXAMPLES / "door"), "--why", "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    witness = {(d["fact"], d["step"]): d["witness"] for d in data["demanders"]}
    assert witness[("(not (labOpen))", 0)] == [1]
    for link in data["links"]:
        if link["type"] == "D":
            assert link["witness"] == witness[(link["fact"], link["consumer"])]
        else:
            assert "witness" not in link
    plain = json.loads(run_cli("explain", str(EXAMPLES / "door"), "--format", "json").stdout)
    assert all("witness" not in d for d in plain["demanders"])
