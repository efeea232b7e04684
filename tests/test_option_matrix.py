"""Every option of every command, in every format and mode: either the output changes as the
option says, or the command line refuses the combination in one line naming both. No option
is silently ignored (issue 26: `--format dot --steps 1..2` printed the whole graph).

The task is tests/data/option-matrix, a robot carrying two balls: small, and with a shortest
witness shorter than the default one, so that --shortest-witness shows too. Its lexicon.toml
lies beside the domain, so --no-lexicon changes the wording, and plain.toml is another one for
--lexicon. Runs are in-process (`main(argv)`) and cached, so the matrix stays fast.
"""

from __future__ import annotations

import contextlib
import functools
import io
from dataclasses import dataclass
from importlib.util import find_spec
from pathlib import Path

import pytest

from aspexplain.cli.parser import build_parser
from aspexplain.cli.run import main
from aspexplain.planning import fast_downward
from conftest import DATA

MATRIX = DATA / "option-matrix"
PLAIN = str(MATRIX / "plain.toml")
OVER_LIMIT = "0.0001"  # MB: 105 bytes, less than any of the task's files


@dataclass(frozen=True)
class Run:
    code: int
    stdout: str
    stderr: str


@functools.cache
def run(*argv: str) -> Run:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([*argv])
    return Run(code, out.getvalue(), err.getvalue())


# each option with a value that must show: (its arguments, how it shows)
CHANGES, TIMED_OUT, OVER, WRITES = "changes the output", "exit 3", "input over limit", "writes"
SAME = "the same output"  # --jobs: how the work is shared, never what is printed
# --epsilon separates a temporal plan's snaps; the matrix's task is sequential, so it is
# refused there in one line (tests/test_temporal_validation.py shows it on temporal plans)
SEQUENTIAL = "refused: the plan is sequential"
EPSILON = {"--epsilon": (["--epsilon", "0.01"], SEQUENTIAL)}
EXPLAIN = {
    "--links": (["--links", "causal"], CHANGES),
    "--step": (["--step", "1"], CHANGES),
    "--steps": (["--steps", "1..2"], CHANGES),
    "--timeout": (["--timeout", "1e-9"], TIMED_OUT),
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--lexicon": (["--lexicon", PLAIN], CHANGES),
    "--no-lexicon": (["--no-lexicon"], CHANGES),
    "--why": (["--why"], CHANGES),
    "--shortest-witness": (["--shortest-witness"], CHANGES),
    "--summary": (["--summary"], CHANGES),
    "--object": (["--object", "ball1"], CHANGES),
    "--order": (["--order", "e-first"], CHANGES),
    "--jobs": (["--jobs", "2"], SAME),
    "--scheduler": (["--scheduler", "tcp://127.0.0.1:9"], SAME),
    "--detail": (["--detail", "brief"], CHANGES),
    "--static": (["--static"], CHANGES),
    **EPSILON,
}
# the modes an option meets besides the formats: the option that sets each, and its arguments
MODES = {"links e and d": ("", []), "links causal": ("--links causal", ["--links", "causal"]),
         "summary": ("--summary", ["--summary"])}
REPORT = {
    "--output": (["-o", "{tmp}/report.html"], WRITES),
    "--timeout": (["--timeout", "1e-9"], TIMED_OUT),
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--lexicon": (["--lexicon", PLAIN], CHANGES),
    "--no-lexicon": (["--no-lexicon"], CHANGES),
    "--why": (["--why"], CHANGES),
    "--jobs": (["--jobs", "2"], SAME),
    "--scheduler": (["--scheduler", "tcp://127.0.0.1:9"], SAME),
    **EPSILON,
}
WHY = {
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--lexicon": (["--lexicon", PLAIN], CHANGES),
    "--no-lexicon": (["--no-lexicon"], CHANGES),
    "--shortest-witness": (["--shortest-witness"], CHANGES),
    "--jobs": (["--jobs", "2"], SAME),
    "--scheduler": (["--scheduler", "tcp://127.0.0.1:9"], SAME),
    **EPSILON,
}
MINIMIZE = {
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--timeout": (["--timeout", "1e-9"], TIMED_OUT),
    **EPSILON,
}
ONLY_LIMIT = {"--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER)}
# batch writes into --out (each run below gets a folder of its own) and says what it did in its
# summary: an option shows there, in the files beside it, or in its refusal
REQUIRED, RESUMES = "refused without it", "goes on with a batch already there"
BATCH = {
    "--out": ([], REQUIRED),
    "--jobs": (["--jobs", "2"], SAME),
    "--scheduler": (["--scheduler", "tcp://127.0.0.1:9"], SAME),
    "--resume": (["--resume"], RESUMES),
    "--timeout": (["--timeout", "1e-9"], TIMED_OUT),
    "--report": (["--report"], WRITES),
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    **EPSILON,
}
LIMIT_AND_EPSILON = {**ONLY_LIMIT, **EPSILON}
NO_PLAN = "exit 1, no plan"
PLAN = {
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--timeout": (["--timeout", "1e-9"], TIMED_OUT),
    "--max-steps": (["--max-steps", "2"], NO_PLAN),
    "--planner": (["--planner", "fast-downward"], CHANGES),
    **EPSILON,
}
WHYNOT = {
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--timeout": (["--timeout", "1e-9"], TIMED_OUT),
    "--max-steps": (["--max-steps", "3"], CHANGES),
    "--lexicon": (["--lexicon", PLAIN], CHANGES),
    "--no-lexicon": (["--no-lexicon"], CHANGES),
    **EPSILON,
}
# whynot's questions: one is always given (the matrix's is --instead), so each is checked
# against the others apart (test_each_whynot_question_answers_its_own)
QUESTIONS = {"whynot": {"--instead", "--without", "--skip"}}
# per command: its formats (None: it has no --format), its options, its inputs
COMMANDS = {
    "explain": (("text", "json", "plan-explainer", "dot"), EXPLAIN, [str(MATRIX)]),
    "report": (None, REPORT, [str(MATRIX)]),
    "why": (("text", "json"), WHY, [str(MATRIX), "1"]),
    "minimize": (("text", "json"), MINIMIZE, [str(MATRIX)]),
    "validate": (None, LIMIT_AND_EPSILON, [str(MATRIX)]),
    "facts": (None, LIMIT_AND_EPSILON, [str(MATRIX)]),
    "lexicon": (None, ONLY_LIMIT, [str(MATRIX / "domain.pddl"), str(MATRIX / "problem.pddl")]),
    "plan": (("text", "json", "facts"), PLAN,
             [str(MATRIX / "domain.pddl"), str(MATRIX / "problem.pddl")]),
    "whynot": (("text", "json"), WHYNOT, [str(MATRIX), "1", "--instead", "(drop ball1 a)"]),
    "batch": (None, BATCH, [str(MATRIX)]),
}


def test_the_matrix_holds_every_option_of_every_command() -> None:
    """A new option must join the matrix, so that it is checked in every format and mode."""
    commands = build_parser()._subparsers._group_actions[0].choices  # type: ignore[union-attr]
    assert set(commands) == set(COMMANDS)
    for name, parser in commands.items():
        formats, options, _ = COMMANDS[name]
        given = {action.option_strings[-1] for action in parser._actions
                 if action.option_strings} - {"--help"}
        given -= QUESTIONS.get(name, set())
        assert given == set(options) | ({"--format"} if formats else set()), name


def _cells() -> list[tuple[str, str | None, str, str]]:
    cells = []
    for command, (formats, options, _) in COMMANDS.items():
        if command == "batch":
            continue
        modes = MODES if command == "explain" else {"": ("", [])}
        for mode, (mode_option, _) in modes.items():
            for form in formats or (None,):
                cells += [(command, form, mode, option) for option in options
                          if not mode_option.startswith(option)]
    return cells


def _refused(result: Run, *options: str) -> bool:
    """A usage error naming `options`: one line, exit 2, nothing on stdout."""
    return (result.code == 2 and result.stdout == "" and result.stderr.count("\n") == 1
            and result.stderr.startswith("aspexplain: error: ")
            and all(option in result.stderr for option in options))


@pytest.mark.parametrize(("command", "form", "mode", "option"), _cells())
def test_an_option_shows_or_is_refused(command: str, form: str | None, mode: str, option: str,
                                       tmp_path: Path) -> None:
    _, options, inputs = COMMANDS[command]
    mode_option, mode_arguments = MODES[mode] if command == "explain" else ("", [])
    base = [command, *inputs, *(["--format", form] if form else []), *mode_arguments]
    arguments, shows = options[option]
    arguments = [a.replace("{tmp}", str(tmp_path)) for a in arguments]
    before, result = run(*base), run(*base, *arguments)
    if before.code == 2:  # the format and the mode do not go together: refused already
        assert _refused(result), result
        return
    assert before.code == 0, before
    others = [f"--format {form}" if form else "", mode_option]
    if _refused(result, option) and any(other and other in result.stderr for other in others):
        return  # refused, naming both
    if option == "--planner" and fast_downward.driver() is None:  # the extra is not installed
        assert _refused(result, option, "aspexplain[planners]"), result
        return
    if option == "--planner":  # the same plan, maybe in another order, said to be Fast Downward's
        assert result.code == 0, result
        assert "Fast Downward" in result.stdout or '"fast-downward"' in result.stdout, result
        return
    if shows == SEQUENTIAL:
        assert _refused(result, option), result
    elif shows == CHANGES:
        assert (result.code, result.stderr) == (0, before.stderr), result
        assert result.stdout != before.stdout, f"{option} is silently ignored"
        if option == "--shortest-witness" and command == "explain":  # shorter than --why's
            assert result.stdout != run(*base, "--why").stdout, f"{option} is --why here"
    elif shows == SAME and option == "--scheduler" and find_spec("distributed") is None:
        assert _refused(result, option), result  # without the dask extra
    elif shows == SAME:
        # the matrix's task is small: it is decided here, the cluster is not even asked
        assert result == before, f"{option} changed the output"
    elif shows == TIMED_OUT:
        assert result.code == 3 and "time limit" in result.stderr, result
    elif shows == NO_PLAN:
        assert result.code == 1 and "no plan" in result.stderr, result
    elif shows == OVER:
        assert result.code == 2 and "over the input limit" in result.stderr, result
    else:
        assert (result.code, result.stdout) == (0, ""), result
        assert (tmp_path / "report.html").read_text(encoding="utf-8") == before.stdout


@pytest.mark.parametrize("form", ["text", "json"])
def test_each_whynot_question_answers_its_own(form: str) -> None:
    answers = [run("whynot", str(MATRIX), *question, "--format", form) for question in
               (["1", "--instead", "(drop ball1 a)"], ["--without", "(move b a)"], ["--skip", "1"])]
    assert all(answer.code == 0 for answer in answers), answers
    assert len({answer.stdout for answer in answers}) == 3
    both = run("whynot", str(MATRIX), "--without", "(move b a)", "--skip", "1")
    assert _refused(both, "--skip", "--without"), both


@pytest.mark.parametrize(("arguments", "options"), [
    (["--format", "dot", "--steps", "1..2"], ["--format dot", "--steps"]),
    (["--format", "dot", "--object", "ball1"], ["--format dot", "--object"]),
    (["--format", "dot", "--order", "e-first"], ["--format dot", "--order"]),
    (["--format", "dot", "--order", "d-first"], ["--format dot", "--order"]),
    (["--format", "dot", "--summary"], ["--format dot", "--summary"]),
    (["--format", "dot", "--why"], ["--format dot", "--why"]),
    (["--format", "dot", "--shortest-witness"], ["--format dot", "--shortest-witness"]),
    (["--why", "--links", "causal"], ["--why", "--links causal"]),
    (["--shortest-witness", "--links", "causal"], ["--shortest-witness", "--links causal"]),
    (["--order", "e-first", "--links", "causal"], ["--order", "--links causal"]),
    (["--detail", "brief", "--links", "causal"], ["--detail", "--links causal"]),
    (["--static", "--links", "causal"], ["--static", "--links causal"]),
    (["--format", "dot", "--detail", "full"], ["--format dot", "--detail"]),
    (["--format", "dot", "--static"], ["--format dot", "--static"]),
    (["--summary", "--static"], ["--summary", "--static"]),
    (["--static", "--detail", "full"], ["--static", "--detail full"]),
    (["--timeout", "5", "--links", "causal"], ["--timeout", "--links causal"]),
    (["--summary", "--step", "1"], ["--summary", "--step"]),
    (["--summary", "--steps", "0..1"], ["--summary", "--steps"]),
    (["--summary", "--why"], ["--summary", "--why"]),
    (["--summary", "--order", "e-first"], ["--summary", "--order"]),
    (["--lexicon", PLAIN, "--no-lexicon"], ["--lexicon", "--no-lexicon"]),
])
def test_what_cannot_be_honoured_is_refused_before_reading(arguments: list[str],
                                                           options: list[str]) -> None:
    """The combinations issue 26 found ignored, refused as the options are checked: before any
    input is read, so a missing domain is not even looked at."""
    result = run("explain", str(MATRIX / "nowhere.pddl"), str(MATRIX / "problem.pddl"),
                 str(MATRIX / "plan"), *arguments)
    assert _refused(result, *options), result
    assert result.stderr.endswith("(see aspexplain explain --help)\n")


fresh = run.__wrapped__  # a batch's outcome is in its folder: never taken from the cache


def _batch(out: Path, *arguments: str) -> tuple[Run, list[dict[str, object]], dict[str, str]]:
    """A batch of the matrix's task into `out`: how it ended (its folder's name left out of
    stdout), its summary rows without the CPU and memory, and the files it wrote."""
    import json

    result = fresh("batch", str(MATRIX), "--out", str(out), *arguments)
    rows = []
    if (out / "summary.jsonl").is_file():
        for line in (out / "summary.jsonl").read_text(encoding="utf-8").splitlines():
            row = json.loads(line)
            rows.append({k: v for k, v in row.items() if k not in ("cpu_seconds", "peak_mb")})
    files = {path.relative_to(out).as_posix(): path.read_text(encoding="utf-8")
             for path in sorted(out.rglob("*")) if path.is_file() and "summary" not in path.name}
    said = Run(result.code, result.stdout.replace(str(out), "DIR"), result.stderr)
    return said, rows, files


@pytest.mark.parametrize("option", list(BATCH))
def test_a_batch_option_shows_or_is_refused(option: str, tmp_path: Path) -> None:
    arguments, shows = BATCH[option]
    before, rows, files = _batch(tmp_path / "before")
    assert before.code == 0 and rows[0]["complete"] is True and rows[0]["error"] is None
    assert list(files) == ["option-matrix.json"]
    assert files["option-matrix.json"] == run("explain", str(MATRIX), "--format", "json",
                                              "--jobs", "1").stdout
    if shows == REQUIRED:
        assert _refused(fresh("batch", str(MATRIX)), option)
        return
    if shows == RESUMES:
        assert _refused(fresh("batch", str(MATRIX), "--out", str(tmp_path / "before")), option)
        again = _batch(tmp_path / "before", *arguments)
        assert again[0].code == 0 and "0 explained now, 1 done before" in again[0].stdout
        assert again[1:] == (rows, files)
        return
    result, after_rows, after_files = _batch(tmp_path / "after", *arguments)
    if shows == SAME and option == "--scheduler" and find_spec("distributed") is None:
        assert _refused(result, option), result  # without the dask extra
    elif shows == SAME:
        # the task is small: each explain decides it itself, the cluster is not even asked
        assert (result, after_rows, after_files) == (before, rows, files)
    elif shows == TIMED_OUT:
        assert result.code == 3 and after_rows[0]["complete"] is False
    elif shows == WRITES:
        assert result == before and after_rows == rows
        assert set(after_files) == {"option-matrix.json", "option-matrix.html"}
        assert after_files["option-matrix.html"] == run("report", str(MATRIX)).stdout
    else:  # a triple the option stops: its row says why in the child's one line
        expected = "over the input limit" if shows == OVER else "the plan is sequential"
        assert result.code == 2 and "1 failed" in result.stdout, result
        assert option in str(after_rows[0]["error"]) or shows == OVER, after_rows
        assert expected in str(after_rows[0]["error"]) and not after_files
