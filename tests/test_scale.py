"""Staying exact at scale: the fast path equals the plain ASP search; generated families; the
time limit (the progress line: test_progress.py)."""

from __future__ import annotations

import json
import sys

import pytest

import aspexplain
from aspexplain.api import explain_task
from aspexplain.task.sources import load
from conftest import REPO, Triple, corpus_triples, needs_corpus, run_cli
from reference import Reference

sys.path.insert(0, str(REPO / "benchmarks"))
from families import doors, paper_demanders, random_3cnf, sat_reduction, satisfiable

EXACTNESS_MAX_STEPS = 30  # longer: the benchmark's exactness part
TRIPLES = corpus_triples()


@needs_corpus()
@pytest.mark.parametrize("triple", [t for t in TRIPLES if t.length <= EXACTNESS_MAX_STEPS],
                         ids=lambda t: t.name)
def test_fast_path_equals_plain_asp_search(triple: Triple) -> None:
    task = load(triple.domain, triple.problem, triple.plan).task
    assert explain_task(task) == explain_task(task, shortcuts=False)


# that the long corpus plans are explained completely, test_witness.py's corpus test asserts
# as it explains each of them (explaining them twice was a tenth of the suite)


@pytest.mark.parametrize("seed", range(12))
def test_sat_reduction_demander_iff_satisfiable(seed: int) -> None:
    variables = 3 + seed % 4
    clauses = random_3cnf(variables, 4.26, seed)
    problem = sat_reduction(clauses, variables)
    explanation = aspexplain.explain(problem.domain, problem.problem, problem.plan)
    demands = aspexplain.Demander("(p)", 0) in explanation.demanders
    assert demands == satisfiable(clauses, variables)


def test_sat_reduction_covers_both_answers() -> None:
    answers = {satisfiable(random_3cnf(3 + s % 4, 4.26, s), 3 + s % 4) for s in range(12)}
    assert answers == {True, False}


@pytest.mark.parametrize("k", [1, 2])
def test_doors_family_agrees_with_paper_algorithm_and_reference(k: int) -> None:
    problem = doors(k)
    task = load(problem.domain, problem.problem, problem.plan).task
    explanation = explain_task(task)
    baseline = {aspexplain.Demander(str(f), t) for f, t in paper_demanders(task, 60)}
    assert set(explanation.demanders) == baseline == Reference(task).demander_records()
    assert len(explanation.plan) == 3 * k


def test_timeout_reports_undecided_with_exit_3(tmp_path) -> None:
    problem = sat_reduction(random_3cnf(20, 4.26, 1), 20)
    for name, text in (("domain.pddl", problem.domain), ("problem.pddl", problem.problem),
                       ("plan", problem.plan)):
        (tmp_path / name).write_text(text)
    result = run_cli("explain", str(tmp_path), "--format", "json", "--timeout", "0.001")
    assert result.returncode == 3
    assert "time limit of 0.001 s was reached" in result.stderr
    undecided = json.loads(result.stdout)["undecided"]
    assert undecided["facts"] or undecided["steps"] or undecided["superfluous"]
    text = run_cli("explain", str(tmp_path), "--timeout", "0.001")
    assert text.returncode == 3
    assert "Undecided (the time limit was reached):" in text.stdout
    assert run_cli("explain", str(tmp_path), "--timeout", "0").returncode == 2
