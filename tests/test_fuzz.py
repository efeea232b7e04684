"""Fuzzing: mutated example files never crash the CLI, and output does not depend on hashing."""

from __future__ import annotations

import contextlib
import io
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aspexplain.cli.run import EXIT_INTERNAL, main
from conftest import CORPUS, EXAMPLES, REPO, corpus_triples
from test_bad_input import documented_exit_codes

SOURCES = {
    name: (EXAMPLES / folder / file).read_text()
    for name, folder, file in [
        ("coke-domain", "coke", "domain.pddl"),
        ("coke-problem", "coke", "problem.pddl"),
        ("coke-plan", "coke", "plan"),
        ("door-domain", "door", "domain.pddl"),
        ("door-problem", "door", "problem.pddl"),
        ("door-plan", "door", "plan"),
    ]
}
TOKEN = re.compile(r"\(|\)|[^\s()]+|\s+")


@st.composite
def mutated(draw: st.DrawFn, text: str) -> str:
    tokens = TOKEN.findall(text)
    for _ in range(draw(st.integers(min_value=1, max_value=4))):
        if not tokens:
            break
        i = draw(st.integers(0, len(tokens) - 1))
        operation = draw(st.sampled_from(["delete", "duplicate", "swap", "paren"]))
        if operation == "delete":
            del tokens[i]
        elif operation == "duplicate":
            tokens.insert(i, tokens[i])
        elif operation == "swap":
            j = draw(st.integers(0, len(tokens) - 1))
            tokens[i], tokens[j] = tokens[j], tokens[i]
        else:
            tokens.insert(i, draw(st.sampled_from(["(", ")", "(not", "?x", ":effect"])))
    return "".join(tokens)


@st.composite
def inputs(draw: st.DrawFn) -> dict[str, str]:
    example = draw(st.sampled_from(["coke", "door"]))
    files = {kind: SOURCES[f"{example}-{kind}"] for kind in ("domain", "problem", "plan")}
    victim = draw(st.sampled_from(sorted(files)))
    files[victim] = draw(mutated(files[victim]))
    return files


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(inputs(), st.sampled_from(["text", "json", "plan-explainer"]))
def test_mutated_inputs_give_a_documented_exit_and_no_traceback(files: dict[str, str],
                                                                 output: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for kind in ("domain", "problem", "plan"):
            path = Path(folder) / kind
            path.write_text(files[kind])
            paths.append(str(path))
        stdout, stderr = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            code = main(["explain", *paths, "--format", output])
    assert code != EXIT_INTERNAL, stderr.getvalue()
    assert code in documented_exit_codes()
    assert "Traceback" not in stderr.getvalue()
    if code:
        # warnings (liberties taken while reading) may come first; the error is one last line
        lines = stderr.getvalue().splitlines()
        errors = [line for line in lines if not line.startswith("aspexplain: warning:")]
        assert len(errors) == 1 and lines[-1] == errors[0], stderr.getvalue()
        assert stderr.getvalue().endswith("\n")
        assert stdout.getvalue() == ""


DETERMINISM_RUNS = [
    ["explain", "examples/door"],
    ["explain", "examples/door", "--format", "json"],
    ["explain", "examples/coke", "--format", "plan-explainer"],
    ["explain", "examples/coke", "--links", "causal"],
    ["facts", "examples/door"],
]
if corpus_triples():
    depot = CORPUS / "depot"
    DETERMINISM_RUNS.append(["explain", str(depot / "domain.pddl"), str(depot / "p01.pddl"),
                             str(depot / "p01.plan"), "--format", "json"])


@pytest.mark.parametrize("args", DETERMINISM_RUNS, ids=lambda a: "-".join(a[:2] + a[-1:]))
def test_output_is_byte_identical_under_any_hash_seed(args: list[str]) -> None:
    outputs = set()
    for seed in ("0", "1", "4242", "random"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        result = subprocess.run([sys.executable, "-m", "aspexplain", *args], cwd=REPO, env=env,
                                capture_output=True, check=True)
        outputs.add(result.stdout)
    assert len(outputs) == 1
