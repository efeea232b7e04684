"""The benchmark's DPLL, which checks the 3SAT reduction's answers, against brute force."""

from __future__ import annotations

import itertools
import sys

from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import REPO

sys.path.insert(0, str(REPO / "benchmarks"))
from families import dpll, random_3cnf


def _brute_force(clauses: list, variables: int) -> bool:
    for values in itertools.product((False, True), repeat=variables):
        if all(any(values[abs(lit) - 1] == (lit > 0) for lit in clause) for clause in clauses):
            return True
    return False


@settings(max_examples=200, deadline=None)
@given(variables=st.integers(3, 8), ratio=st.sampled_from((2.0, 4.26, 6.0)),
       seed=st.integers(0, 10_000))
def test_dpll_agrees_with_brute_force(variables: int, ratio: float, seed: int) -> None:
    clauses = random_3cnf(variables, ratio, seed=seed)
    assert dpll(clauses) == _brute_force(clauses, variables)
