"""Bad input: one clear line on stderr and a documented exit code, never a traceback.

Each folder in tests/bad/ is a case: the files it holds replace those of examples/coke, and
`case.toml` gives the arguments (default: explain DOMAIN PROBLEM PLAN), the exit code and the
start of the message. `{case}`, `{domain}`, `{problem}` and `{plan}` stand for paths.
"""

from __future__ import annotations

import re
import subprocess
import tomllib
from pathlib import Path

import pytest

from conftest import EXAMPLES, REPO, run_cli

BAD = Path(__file__).resolve().parent / "bad"
CASES = sorted(p.name for p in BAD.iterdir() if (p / "case.toml").is_file())


def documented_exit_codes() -> set[int]:
    table = (REPO / "README.md").read_text().split("### Exit codes", 1)[1].split("\n\n", 2)[1]
    return {int(code) for code in re.findall(r"^\| (\d+) \|", table, flags=re.MULTILINE)}


def _relative(path: Path) -> str:
    return str(path.relative_to(REPO))


def _fill(text: str, paths: dict[str, str]) -> str:
    for key, path in paths.items():
        text = text.replace(f"{{{key}}}", path)
    return text


def test_there_are_enough_cases() -> None:
    assert len(CASES) >= 40


@pytest.mark.parametrize("name", CASES)
def test_bad_input(name: str) -> None:
    folder = BAD / name
    case = tomllib.loads((folder / "case.toml").read_text())
    paths = {"case": _relative(folder)}
    for key, file in (("domain", "domain.pddl"), ("problem", "problem.pddl"), ("plan", "plan")):
        own = folder / file
        paths[key] = _relative(own if own.exists() else EXAMPLES / "coke" / file)
    args = [_fill(a, paths) for a in case.get("args", ["explain", "{domain}", "{problem}",
                                                        "{plan}"])]
    if (folder / "lexicon.toml").is_file():
        args += ["--lexicon", _relative(folder / "lexicon.toml")]
    result = run_cli(*args)
    message = _fill(case["message"], paths)
    if not message.startswith("aspexplain:"):
        message = f"aspexplain: {message}"
    assert result.returncode == case["exit"], result.stderr
    assert case["exit"] in documented_exit_codes()
    assert result.stderr.startswith(message), result.stderr
    assert result.stderr.count("\n") == 1
    assert "Traceback" not in result.stderr
    assert result.stdout == ""


def test_nesting_100000_deep_is_one_line(tmp_path: Path) -> None:
    domain = tmp_path / "domain.pddl"
    domain.write_text("(define (domain d)\n(:predicates " + "(" * 100_000 + ")" * 100_000 + "))\n")
    result = run_cli("validate", str(domain), str(EXAMPLES / "coke" / "problem.pddl"),
                     str(EXAMPLES / "coke" / "plan"))
    assert result.returncode == 2
    assert result.stderr.startswith(f"aspexplain: {domain}:2:")
    assert result.stderr.count("\n") == 1


def test_a_problem_over_the_limit_is_refused_unread(tmp_path: Path) -> None:
    problem = tmp_path / "problem.pddl"
    with problem.open("wb") as out:
        out.truncate(250 * 2**20)  # sparse: only its size is looked at
    result = run_cli("explain", str(EXAMPLES / "coke" / "domain.pddl"), str(problem),
                     str(EXAMPLES / "coke" / "plan"))
    assert result.returncode == 2
    assert result.stderr == (f"aspexplain: {problem}: is 250.0 MB, over the input limit of 200 MB "
                             "(--max-input-mb raises it)\n")


COKE = EXAMPLES / "coke"


def _one_short_line(result: subprocess.CompletedProcess[str], location: str = "") -> None:
    """Exit 2 and one line, of at most 300 characters besides `location`, where a name was cut."""
    assert result.returncode == 2, result.stderr[:500]
    assert result.stderr.startswith("aspexplain: ")
    assert result.stderr.count("\n") == 1
    assert len(result.stderr) - len(location) <= 300, result.stderr
    assert "\N{HORIZONTAL ELLIPSIS}" in result.stderr
    assert result.stdout == ""


def test_an_unknown_action_of_100k_characters_is_one_short_line(tmp_path: Path) -> None:
    plan = tmp_path / "plan"
    plan.write_text(f"(Serve coke)\n({'a' * 100_000} coke)\n")
    result = run_cli("validate", str(COKE / "domain.pddl"), str(COKE / "problem.pddl"), str(plan))
    _one_short_line(result, str(plan))
    assert result.stderr.startswith(f"aspexplain: {plan}:2:1: step 1 (aaa")
    assert "unknown action 'aaa" in result.stderr


def test_a_megabyte_name_in_the_domain_is_one_short_line(tmp_path: Path) -> None:
    name = "b" * 2**20
    domain = tmp_path / "domain.pddl"
    action = f"(:action {name} :parameters () :precondition (and) :effect (and))\n"
    domain.write_text(f"(define (domain {name}) (:requirements :strips)\n(:predicates (p))\n"
                      + action * 2 + ")\n")  # declared twice: a message naming it twice
    result = run_cli("validate", str(domain), str(COKE / "problem.pddl"), str(COKE / "plan"))
    _one_short_line(result, 2 * str(domain))  # here and where it was first declared
    assert "is declared twice (first at" in result.stderr


def test_every_run_of_a_message_is_cut_and_so_is_the_line() -> None:
    from aspexplain.errors import LINE_MAX, SHOWN_MAX, AspexplainError, Location, brief, cut

    assert cut("short") == "short"
    long = cut("x" * 10_000 + "'")
    assert len(long) == SHOWN_MAX and long.endswith("x'") and "\N{HORIZONTAL ELLIPSIS}" in long
    assert brief("a " * 100) == "a " * 100  # short runs stay whole, however many
    assert len(brief("a " * 10_000)) == LINE_MAX
    error = AspexplainError(f"unknown action '{'y' * 10**6}'", Location("z" * 10**4, 1, 2))
    assert len(str(error)) <= 2 * SHOWN_MAX + 40
    assert str(error).endswith("yyy'")
