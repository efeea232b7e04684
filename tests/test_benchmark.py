"""The benchmark's measuring child (`benchmarks/run.py --share`) runs on a bundled example.

It times the solver module's functions by name, so renaming one breaks the benchmark; that
should show here, not when someone next measures."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO


def test_the_clingo_share_is_measured_on_the_coke_example() -> None:
    coke = REPO / "examples" / "coke"
    result = subprocess.run(
        [sys.executable, str(REPO / "benchmarks" / "run.py"), "--share",
         str(coke / "domain.pddl"), str(coke / "problem.pddl"), str(coke / "plan")],
        capture_output=True, text=True, check=False, timeout=120)
    assert result.returncode == 0, result.stderr
    cpu, share, models = result.stdout.split()
    assert float(cpu) > 0
    assert 0 < float(share) < 1  # grounding alone is clingo's; the words are Python's
    assert int(models) >= 0



@pytest.mark.parametrize("seed", [10, 13])  # satisfiable, unsatisfiable
def test_the_phases_are_measured_on_a_3sat_reduction(tmp_path: Path, seed: int) -> None:
    # Whether (p) demands step 0 is the reduction's one question that only the search can
    # answer: the sound tests leave it open, and the child's search says yes exactly when
    # the formula is satisfiable.
    sys.path.insert(0, str(REPO / "benchmarks"))
    from families import dpll, random_3cnf, sat_reduction

    clauses = random_3cnf(10, 4.26, seed=seed)
    problem = sat_reduction(clauses, 10)
    for name, text in (("domain.pddl", problem.domain), ("problem.pddl", problem.problem),
                       ("plan", problem.plan)):
        (tmp_path / name).write_text(text)
    result = subprocess.run(
        [sys.executable, str(REPO / "benchmarks" / "run.py"), "--phases",
         *(str(tmp_path / name) for name in ("domain.pddl", "problem.pddl", "plan"))],
        capture_output=True, text=True, check=False, timeout=120)
    assert result.returncode == 0, result.stderr
    steps, tests, open_questions, sample, yes, median_ms = result.stdout.split()
    assert int(steps) == len(problem.plan.splitlines())
    assert float(tests) > 0 and float(median_ms) > 0
    assert (int(open_questions), int(sample)) == (1, 1)
    assert int(yes) == dpll(clauses)
