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
from pathlib import Path

import pytest

from aspexplain.cli.parser import build_parser
from aspexplain.cli.run import main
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
}
WHY = {
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--lexicon": (["--lexicon", PLAIN], CHANGES),
    "--no-lexicon": (["--no-lexicon"], CHANGES),
    "--shortest-witness": (["--shortest-witness"], CHANGES),
}
MINIMIZE = {
    "--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER),
    "--timeout": (["--timeout", "1e-9"], TIMED_OUT),
}
ONLY_LIMIT = {"--max-input-mb": (["--max-input-mb", OVER_LIMIT], OVER)}
# per command: its formats (None: it has no --format), its options, its inputs
COMMANDS = {
    "explain": (("text", "json", "plan-explainer", "dot"), EXPLAIN, [str(MATRIX)]),
    "report": (None, REPORT, [str(MATRIX)]),
    "why": (("text", "json"), WHY, [str(MATRIX), "1"]),
    "minimize": (("text", "json"), MINIMIZE, [str(MATRIX)]),
    "validate": (None, ONLY_LIMIT, [str(MATRIX)]),
    "facts": (None, ONLY_LIMIT, [str(MATRIX)]),
    "lexicon": (None, ONLY_LIMIT, [str(MATRIX / "domain.pddl"), str(MATRIX / "problem.pddl")]),
}


def test_the_matrix_holds_every_option_of_every_command() -> None:
    """A new option must join the matrix, so that it is checked in every format and mode."""
    commands = build_parser()._subparsers._group_actions[0].choices  # type: ignore[union-attr]
    assert set(commands) == set(COMMANDS)
    for name, parser in commands.items():
        formats, options, _ = COMMANDS[name]
        given = {action.option_strings[-1] for action in parser._actions
                 if action.option_strings} - {"--help"}
        assert given == set(options) | ({"--format"} if formats else set()), name


def _cells() -> list[tuple[str, str | None, str, str]]:
    cells = []
    for command, (formats, options, _) in COMMANDS.items():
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
    if shows == CHANGES:
        assert (result.code, result.stderr) == (0, before.stderr), result
        assert result.stdout != before.stdout, f"{option} is silently ignored"
        if option == "--shortest-witness" and command == "explain":  # shorter than --why's
            assert result.stdout != run(*base, "--why").stdout, f"{option} is --why here"
    elif shows == TIMED_OUT:
        assert result.code == 3 and "time limit" in result.stderr, result
    elif shows == OVER:
        assert result.code == 2 and "over the input limit" in result.stderr, result
    else:
        assert (result.code, result.stdout) == (0, ""), result
        assert (tmp_path / "report.html").read_text(encoding="utf-8") == before.stdout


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
