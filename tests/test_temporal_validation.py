"""Temporal validation (design-temporal.md sections 2-3) against VAL: every case of
tests/data/temporal-val gets the verdict the spec gives, which is VAL's (KCL-Planning/VAL
`Validate -t 0.001`, recorded in VERDICTS.tsv) but where the README there says why not; the
messages people read are goldens (MESSAGES.txt); and where a VAL binary is at hand
(ASPEXPLAIN_VAL, or `Validate` on the PATH), it is run again on every case and corpus plan.
"""

from __future__ import annotations

import csv
import os
import shutil
import subprocess

import pytest

from conftest import DATA, REPO, run_cli

CASES = DATA / "temporal-val"
MESSAGES = CASES / "MESSAGES.txt"
CORPUS_TEMPORAL = REPO.parent / "shared" / "corpus-temporal"
# where VAL and design-temporal.md differ, and why (CASES / "README.md"): VAL -t 0.001 puts
# snaps in one happening only within t/10, so interfering snaps 0.0005 apart pass there
VAL_DIFFERS = {"mc-interfere-0.0005": "invalid"}


def _verdicts() -> dict[str, dict[str, str]]:
    with (CASES / "VERDICTS.tsv").open(newline="") as table:
        return {row["case"]: row for row in csv.DictReader(table, delimiter="\t")}


VERDICTS = _verdicts()


def _inputs(case: str) -> list[str]:
    folder = CASES / case
    return [str((folder / name).relative_to(REPO)) for name in ("domain.pddl", "problem.pddl",
                                                                 "plan")]


@pytest.mark.parametrize("case", sorted(VERDICTS))
def test_verdict_is_the_specs_and_vals(case: str) -> None:
    row = VERDICTS[case]
    spec = row["expected_by_spec"].split(":")[0].split()[0]
    result = run_cli("validate", *_inputs(case))
    ours = "valid" if result.returncode == 0 else "invalid"
    assert ours == spec, result.stderr
    assert ours == VAL_DIFFERS.get(case, row["val_verdict"])
    if ours == "invalid":
        # an invalid plan exits 1; a durative step without a duration is bad input (2)
        assert result.returncode == (2 if case == "door-no-duration" else 1)
        assert result.stderr.count("\n") == 1 + result.stderr.count("warning:")


def messages() -> str:
    """Each invalid case's message, after its name: what MESSAGES.txt holds."""
    lines = []
    for case in sorted(VERDICTS):
        result = run_cli("validate", *_inputs(case))
        if result.returncode:
            said = [line for line in result.stderr.splitlines() if "warning:" not in line]
            lines.append(f"{case}\n  {said[0]}")
    return "\n".join(lines) + "\n"


def test_messages_match_golden() -> None:
    assert messages() == MESSAGES.read_text()


def test_the_design_examples_message() -> None:
    # design-temporal.md section 3, word for word after the place
    result = run_cli("validate", *_inputs("door-close-early"))
    assert result.stderr.endswith(": step 1 (move office lab) [2.01\N{EN DASH}7.01]: over all "
                                  "(open) fails at 4.5, after the end of step 2 (close-door)\n")


def test_epsilon_sets_how_far_apart_interfering_snaps_must_be() -> None:
    inputs = _inputs("mc-interfere-0.002")
    assert run_cli("validate", *inputs).returncode == 0
    wider = run_cli("validate", "--epsilon", "0.01", *inputs)
    assert wider.returncode == 1
    assert "at least 0.01 apart (--epsilon)" in wider.stderr
    close = _inputs("mc-interfere-0.0005")
    assert run_cli("validate", "--epsilon", "0.0001", *close).returncode == 0
    same_time = _inputs("mc-two-mends-same-time")
    assert run_cli("validate", "--epsilon", "0", *same_time).returncode == 1


def _val() -> str | None:
    named = os.environ.get("ASPEXPLAIN_VAL")
    if named:
        return named if os.access(named, os.X_OK) else None
    return shutil.which("Validate")


@pytest.mark.skipif(_val() is None, reason="no VAL binary (set ASPEXPLAIN_VAL to KCL-Planning/"
                    "VAL's Validate, built from source with cmake)")
def test_val_still_gives_the_recorded_verdicts() -> None:
    val = _val()
    assert val is not None
    triples = [(case, [str(CASES / case / n) for n in ("domain.pddl", "problem.pddl", "plan")])
               for case in sorted(VERDICTS)]
    if CORPUS_TEMPORAL.is_dir():
        with (CORPUS_TEMPORAL / "INDEX.tsv").open(newline="") as index:
            for row in csv.DictReader(index, delimiter="\t"):
                triples.append((row["plan_file"], [str(CORPUS_TEMPORAL / row[key]) for key in
                                                   ("domain_file", "problem", "plan_file")]))
    for name, paths in triples:
        ran = subprocess.run([val, "-t", "0.001", *paths], capture_output=True, text=True,
                             timeout=60)
        vals = "valid" if ran.returncode == 0 and "Plan valid" in ran.stdout else "invalid"
        expected = VERDICTS[name]["val_verdict"] if name in VERDICTS else "valid"
        assert vals == expected, name
        ours = run_cli("validate", *paths)
        assert ("valid" if ours.returncode == 0 else "invalid") == VAL_DIFFERS.get(name, vals)

