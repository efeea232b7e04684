"""The benchmark's measuring child (`benchmarks/run.py --share`) runs on a bundled example.

It times the solver module's functions by name, so renaming one breaks the benchmark; that
should show here, not when someone next measures."""

from __future__ import annotations

import subprocess
import sys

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
