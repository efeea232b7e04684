"""The command line as a user runs it: commands, formats, one-line errors and exit codes."""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from conftest import EXAMPLES, run_cli
from test_bad_input import documented_exit_codes

COKE = EXAMPLES / "coke"


def test_version_and_help() -> None:
    version = run_cli("--version")
    assert version.returncode == 0
    assert version.stdout.startswith("aspexplain ")
    helped = run_cli("--help")
    assert helped.returncode == 0
    for command in ("explain", "validate", "facts"):
        assert command in helped.stdout


def test_console_script_is_installed() -> None:
    script = shutil.which("aspexplain", path=str(Path(sys.executable).parent))
    assert script is not None
    result = subprocess.run([script, "validate", str(COKE)], capture_output=True, text=True,
                            check=False)
    assert (result.returncode, result.stdout) == (0, "valid\n")


def test_explain_prints_the_explanation_text() -> None:
    result = run_cli("explain", str(COKE))
    assert result.returncode == 0
    assert result.stdout == (COKE / "expected.txt").read_text()
    json_text = run_cli("explain", str(COKE), "--format", "json").stdout
    assert '"explanations": [' in json_text


def test_three_inputs_with_compact_plan_equal_the_folder() -> None:
    folder = run_cli("explain", str(COKE), "--format", "json")
    compact = run_cli("explain", str(COKE / "domain.pddl"), str(COKE / "problem.pddl"),
                      "(serve COKE);(refillfridge coke)", "--format", "json")
    assert compact.returncode == 0
    assert json.loads(compact.stdout) == json.loads(folder.stdout)


def test_validate_reports_invalid_plan_in_one_line() -> None:
    result = run_cli("validate", str(COKE / "domain.pddl"), str(COKE / "problem.pddl"),
                     "(Serve coke);(Serve coke)")
    assert result.returncode == 1
    assert result.stdout == ""
    assert result.stderr == ("aspexplain: <plan>:1: step 1 (Serve coke) is not applicable: "
                             "unsatisfied (inFridge coke)\n")


def test_explain_refuses_an_invalid_plan(tmp_path: Path) -> None:
    plan = tmp_path / "plan"
    plan.write_text("(Serve coke)\n")
    result = run_cli("explain", str(COKE / "domain.pddl"), str(COKE / "problem.pddl"), str(plan))
    assert result.returncode == 1
    assert result.stderr.count("\n") == 1
    assert "goal is not reached after 1 step(s): unmet (inFridge coke)" in result.stderr


def test_facts_writes_the_instance() -> None:
    result = run_cli("facts", str(COKE))
    assert result.returncode == 0
    assert 'pre(neg("(inFridge coke)"),1).' in result.stdout.splitlines()


def test_bad_usage_is_one_line_exit_2() -> None:
    for args in (["explain", "a", "b"], ["explode"], []):
        result = run_cli(*args)
        assert result.returncode == 2, args
        assert result.stderr.count("\n") == 1, result.stderr
        assert "Traceback" not in result.stderr


def test_missing_and_unreadable_inputs(tmp_path: Path) -> None:
    missing = run_cli("explain", str(tmp_path / "nowhere"))
    assert missing.returncode == 2
    assert missing.stderr == f"aspexplain: {tmp_path / 'nowhere'}: is not a folder; give " \
                             "DOMAIN PROBLEM PLAN or a FOLDER\n"
    syntax = tmp_path / "domain.pddl"
    syntax.write_text("(define (domain d)\n  (:predicates (p))\n  (:action a :parameters ()\n")
    result = run_cli("explain", str(syntax), str(COKE / "problem.pddl"), str(COKE / "plan"))
    assert result.returncode == 2
    assert result.stderr == f"aspexplain: {syntax}:3:3: '(' is never closed\n"


def test_chair_folder_asks_for_the_problem() -> None:
    result = run_cli("explain", str(EXAMPLES / "chair"))
    assert result.returncode == 2
    assert "hallway.pddl, out-of-office.pddl" in result.stderr


def _copy_coke(folder: Path, names: dict[str, str]) -> dict[str, Path]:
    """examples/coke's domain, problem and plan under new names in `folder`."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = {}
    for kind, name in names.items():
        source = {"domain": "domain.pddl", "problem": "problem.pddl", "plan": "plan"}[kind]
        paths[kind] = folder / name
        shutil.copy(COKE / source, paths[kind])
    return paths


def test_a_path_holding_a_parenthesis_is_a_file(tmp_path: Path) -> None:
    paths = _copy_coke(tmp_path / "p (2)", {"domain": "domain.pddl", "problem": "problem (1).pddl",
                                            "plan": "plan (1).txt"})
    result = run_cli("validate", str(paths["domain"]), str(paths["problem"]), str(paths["plan"]))
    assert (result.returncode, result.stdout, result.stderr) == (0, "valid\n", "")
    relative = run_cli("validate", "domain.pddl", "problem (1).pddl", "plan (1).txt",
                       cwd=tmp_path / "p (2)")
    assert (relative.returncode, relative.stdout) == (0, "valid\n")


def test_each_input_may_come_from_standard_input() -> None:
    files = [str(COKE / name) for name in ("domain.pddl", "problem.pddl", "plan")]
    for index in range(3):
        args = [*files]
        args[index] = "-"
        result = subprocess.run([sys.executable, "-m", "aspexplain", "validate", *args],
                                input=Path(files[index]).read_text(), capture_output=True,
                                text=True, check=False)
        assert (result.returncode, result.stdout, result.stderr) == (0, "valid\n", ""), index
    bad = subprocess.run([sys.executable, "-m", "aspexplain", "validate", files[0], "-",
                          files[2]], input="(define (problem p) (:domain coke)", capture_output=True,
                         text=True, check=False)
    assert bad.returncode == 2
    assert bad.stderr.startswith("aspexplain: <stdin>:1:1: ")
    closed = subprocess.run(["bash", "-c", f'"{sys.executable}" -m aspexplain validate '
                             f'"{files[0]}" "{files[1]}" - <&-'], capture_output=True, text=True,
                            check=False)
    assert (closed.returncode, closed.stderr) == (
        2, "aspexplain: <stdin>: is closed, so '-' has nothing to read\n")


def test_folder_picks_up_fast_downwards_sas_plan(tmp_path: Path) -> None:
    for plan in ("sas_plan", "sas_plan.1", "sas_plan.3"):
        folder = tmp_path / plan
        _copy_coke(folder, {"domain": "domain.pddl", "problem": "problem.pddl", "plan": plan})
        shutil.copy(COKE / "lexicon.toml", folder)
        result = run_cli("explain", str(folder))
        assert result.returncode == 0, result.stderr
        assert result.stdout == (COKE / "expected.txt").read_text()


def test_a_full_disk_is_one_line_exit_74() -> None:
    for args in (["explain", str(COKE)], ["facts", str(COKE)], ["validate", str(COKE)],
                 ["explain", "--help"], ["--version"]):
        with open("/dev/full", "w") as full:
            result = subprocess.run([sys.executable, "-m", "aspexplain", *args], stdout=full,
                                    stderr=subprocess.PIPE, text=True, check=False)
        assert result.returncode == 74, (args, result.stderr)
        assert result.stderr == "aspexplain: cannot write the output: No space left on device\n"


def test_closed_standard_streams_are_no_internal_error() -> None:
    def run(redirect: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(["bash", "-c", f'"{sys.executable}" -m aspexplain {redirect}'],
                              capture_output=True, text=True, check=False)

    closed_out = run(f'validate "{COKE}" >&-')
    assert (closed_out.returncode, closed_out.stderr) == (
        74, "aspexplain: cannot write the output: standard output is closed\n")
    assert run(f'validate "{COKE}" 2>&-').returncode == 0
    assert run(f'validate "{COKE / "nowhere"}" 2>&-').returncode == 2


def test_explain_report_and_why_work_with_standard_error_closed() -> None:
    """`2>&-` leaves sys.stderr None: the progress bar and the warnings must not end the run
    (it was exit 70 with nothing printed, issue 26); stdout and the exit code are as usual."""
    def closed(args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run(["bash", "-c", f'"{sys.executable}" -m aspexplain {args} 2>&-'],
                              capture_output=True, text=True, check=False)

    for args, expected in ((f'explain "{COKE}"', (COKE / "expected.txt").read_text()),
                           (f'why "{COKE}" 1', run_cli("why", str(COKE), "1").stdout)):
        result = closed(args)
        assert (result.returncode, result.stdout) == (0, expected), args
    report = closed(f'report "{COKE}"')
    assert report.returncode == 0
    assert report.stdout.startswith("<!DOCTYPE html>")
    out_of_range = closed(f'explain "{COKE}" --step 9')
    assert (out_of_range.returncode, out_of_range.stdout) == (2, "")
    assert closed(f'explain "{COKE}" --timeout 1e-9').returncode == 3  # passed at once


def test_a_closed_pipe_stops_quietly() -> None:
    child = subprocess.Popen([sys.executable, "-m", "aspexplain", "facts", str(EXAMPLES / "door")],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert child.stdout is not None and child.stderr is not None
    child.stdout.close()  # the reader is gone before anything is written, as `| head -0`
    stderr = child.stderr.read()
    assert (child.wait(), stderr) == (141, "")


def test_output_the_encoding_cannot_hold_is_one_line_exit_74(tmp_path: Path) -> None:
    lexicon = tmp_path / "lexicon.toml"
    lexicon.write_text('[objects]\ncoke = "cöke"\n')
    result = subprocess.run([sys.executable, "-m", "aspexplain", "explain", str(COKE),
                             "--lexicon", str(lexicon)], capture_output=True, text=True,
                            check=False, env={**os.environ, "PYTHONIOENCODING": "ascii"})
    assert result.returncode == 74
    assert result.stderr.count("\n") == 1
    assert "PYTHONIOENCODING=utf-8" in result.stderr


def test_each_command_help_has_a_description_examples_and_exit_codes() -> None:
    documented = documented_exit_codes()
    for command in ("explain", "validate", "facts"):
        helped = run_cli(command, "--help")
        assert helped.returncode == 0
        text = helped.stdout
        description = text.split("\n\n")[1]
        assert not description.startswith(("positional", "options")), text
        examples = text.split("examples:\n", 1)[1].split("\n\n", 1)[0].splitlines()
        assert examples and all(e.startswith(f"  aspexplain {command} ") for e in examples)
        codes = {int(line.split()[0]) for line in
                 text.split("exit codes:\n", 1)[1].strip().splitlines()}
        assert {0, 2, 70, 74, 130} <= codes <= documented, command
        assert "'-'" in text and "standard input" in text


def test_step_filters_only_the_explanations_in_json() -> None:
    whole = json.loads(run_cli("explain", str(COKE), "--format", "json").stdout)
    one = json.loads(run_cli("explain", str(COKE), "--format", "json", "--step", "1").stdout)
    assert [e["step"] for e in one["explanations"]] == [1]
    assert {k: v for k, v in one.items() if k != "explanations"} == \
        {k: v for k, v in whole.items() if k != "explanations"}
    assert "only the explanations are filtered" in " ".join(run_cli("explain", "--help")
                                                             .stdout.split())


def test_the_version_is_the_installed_packages() -> None:
    from importlib.metadata import version

    from aspexplain.version import installed_version

    assert installed_version() == version("aspexplain")
    assert run_cli("--version").stdout == f"aspexplain {version('aspexplain')}\n"


def _imported(runs: list[list[str]], watched: set[str]) -> list[str]:
    """Which of the watched modules a fresh interpreter has imported after running main on
    each of `runs` (each must exit 0)."""
    check = ("import json, sys\nfrom aspexplain.cli.run import main\n"
             f"for argv in {runs!r}:\n"
             "    assert main(argv) == 0\n"
             f"print(json.dumps(sorted(set({sorted(watched)!r}) & set(sys.modules))), "
             "file=sys.stderr)\n")
    result = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True,
                            check=True)
    return json.loads(result.stderr.splitlines()[-1])


def test_explaining_a_small_strips_plan_imports_none_of_the_other_semantics() -> None:
    # issue 24's start-up figure: decimal (numbers: costs and times), the timeline and the
    # runs of temporal and ADL plans, threading (time limits, progress), the planner and
    # why-not's words are imported by the calls that use them, not by explaining the coke
    assert _imported([["explain", str(EXAMPLES / "coke")]], {
        "decimal", "threading", "aspexplain.task.timeline", "aspexplain.task.runs.temporal",
        "aspexplain.task.runs.adl", "aspexplain.pddl.temporal", "aspexplain.planning.planner",
        "aspexplain.words.whynot", "aspexplain.words.brief"}) == []


def test_version_and_help_import_neither_the_reader_nor_clingo() -> None:
    # start-up time: the reader's model and clingo cost most of it, importlib.metadata 50 ms
    assert _imported([["--version"], ["--help"], ["explain", "--help"]], {
        "aspexplain.task.sources", "aspexplain.pddl.domain", "aspexplain.task.model", "clingo",
        "importlib.metadata"}) == []


@pytest.mark.parametrize("argv", [
    ["explain", "d", "p", "plan", "--why", "--jobs", "2", "--summary", "--no-lexicon"],
    ["report", "d", "p", "plan", "-o", "r.html", "--timeout", "5"],
    ["why", "d", "p", "plan", "3", "--format", "json", "--scheduler", "tcp://h:1"],
    ["minimize", "d", "p", "plan", "--timeout", "2"],
    ["plan", "d", "p", "--planner", "asp", "--max-steps", "9"],
    ["whynot", "d", "p", "plan", "--skip", "1", "--lexicon", "l.toml"],
    ["batch", "corpus", "--out", "o", "--resume", "--report"],
    ["validate", "d", "p", "plan", "--epsilon", "0.01"],
    ["facts", "d", "p", "plan"],
    ["lexicon", "d", "--max-input-mb", "3"],
])
def test_the_parser_of_one_command_is_that_command_of_the_whole_parser(argv: list[str]) -> None:
    # build_parser builds only the command it is given (start-up time): it must parse and
    # write help exactly as the parser of every command does
    from aspexplain.cli.parser import build_parser

    def parsed(parser: Any) -> dict[str, object]:
        return {k: v for k, v in vars(parser.parse_args(argv)).items()
                if k != "command_parser"}

    def helped(parser: Any) -> str:
        out = io.StringIO()
        with contextlib.redirect_stdout(out), pytest.raises(SystemExit):
            parser.parse_args([argv[0], "--help"])
        return out.getvalue()

    assert parsed(build_parser(argv)) == parsed(build_parser())
    assert helped(build_parser(argv)) == helped(build_parser())
