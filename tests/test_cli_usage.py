"""Usage refused before anything is read or written (issue 26): an output that names an
input, and turning off the lexicon found beside the domain (`--no-lexicon`)."""

from __future__ import annotations

import contextlib
import io
import os
import shutil
from pathlib import Path

import pytest

from aspexplain.cli.run import main
from aspexplain.errors import brief
from conftest import EXAMPLES, run_cli

COKE = EXAMPLES / "coke"


def _main(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([*argv])
    return code, out.getvalue(), err.getvalue()


@pytest.fixture
def coke(tmp_path: Path) -> Path:
    """A copy of examples/coke (its lexicon.toml included), and links to two of its files."""
    folder = tmp_path / "coke"
    shutil.copytree(COKE, folder)
    (tmp_path / "domain-link.pddl").symlink_to(folder / "domain.pddl")
    os.link(folder / "problem.pddl", tmp_path / "problem-hard-link.pddl")
    return folder


@pytest.mark.parametrize(("inputs", "output", "role"), [
    (["{d}/domain.pddl", "{d}/problem.pddl", "{d}/plan"], "{d}/domain.pddl", "domain"),
    (["{d}"], "{d}/problem.pddl", "problem"),
    (["{d}"], "{d}/../coke/plan", "plan"),  # another spelling of the same path
    (["{d}"], "{d}/../domain-link.pddl", "domain"),  # a symbolic link to it
    (["{d}"], "{d}/../problem-hard-link.pddl", "problem"),  # a hard link to it
    (["{d}"], "{d}/lexicon.toml", "lexicon"),  # found beside the domain
    (["{d}", "--lexicon", "{d}/expected.txt"], "{d}/expected.txt", "lexicon"),  # given
    (["(define (domain x))", "{d}/problem.pddl", "{d}/plan"], "{d}/plan", "plan"),
])
def test_report_refuses_an_output_that_is_an_input(coke: Path, inputs: list[str], output: str,
                                                  role: str) -> None:
    """`report -o domain.pddl` replaced the domain with HTML; now it is refused, in one usage
    line, before anything is read or written."""
    inputs = [name.replace("{d}", str(coke)) for name in inputs]
    output = output.replace("{d}", str(coke))
    before = {path: path.read_bytes() for path in coke.iterdir()}
    code, stdout, stderr = _main("report", *inputs, "-o", output)
    assert (code, stdout) == (2, "")
    # a long name is cut as every message cuts it (errors.brief): the tmp_path of a
    # pytest-xdist worker is long enough for that
    assert stderr == brief(f"aspexplain: error: -o {output} is the {role}, an input: writing "
                           "the report there would replace it; give another file (see "
                           "aspexplain report --help)") + "\n"
    assert {path: path.read_bytes() for path in coke.iterdir()} == before


def test_report_writes_an_output_that_is_no_input(coke: Path) -> None:
    """A file that is not read is written, as before: a new one, one that exists, and
    lexicon.toml beside the domain, which is no input with --no-lexicon."""
    for name in ("new.html", "expected.txt"):
        assert _main("report", str(coke), "-o", str(coke / name))[:2] == (0, "")
        assert (coke / name).read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    code, stdout, _ = _main("report", str(coke), "--no-lexicon", "-o", str(coke / "lexicon.toml"))
    assert (code, stdout) == (0, "")
    assert (coke / "lexicon.toml").read_text(encoding="utf-8").startswith("<!DOCTYPE html>")


def test_no_lexicon_words_as_if_there_were_none(tmp_path: Path) -> None:
    """--no-lexicon turns off the lexicon.toml found beside the domain: the wording is that of
    the same folder without it."""
    bare = tmp_path / "coke"
    shutil.copytree(COKE, bare)
    (bare / "lexicon.toml").unlink()
    for command in (["explain"], ["explain", "--format", "dot"], ["why", "{d}", "1"]):
        with_lexicon = [part.replace("{d}", str(COKE)) for part in command]
        without = [part.replace("{d}", str(bare)) for part in command]
        if "{d}" not in command:
            with_lexicon, without = [*with_lexicon, str(COKE)], [*without, str(bare)]
        turned_off = _main(*with_lexicon, "--no-lexicon")
        assert turned_off == _main(*without), command
        assert turned_off != _main(*with_lexicon), command
    html = _main("report", str(COKE), "--no-lexicon")[1]
    assert html == _main("report", str(bare))[1].replace(str(bare), str(COKE))


def test_an_empty_lexicon_name_points_to_no_lexicon() -> None:
    """`--lexicon ''` read the current directory (". is a directory")."""
    code, stdout, stderr = _main("explain", str(COKE), "--lexicon", "")
    assert (code, stdout) == (2, "")
    assert stderr == ("aspexplain: error: --lexicon '' is empty, so it names no file "
                      "(--no-lexicon words without one) (see aspexplain explain --help)\n")
    helped = " ".join(run_cli("explain", "--help").stdout.split())
    assert "--no-lexicon use the default wording" in helped


def test_minimize_help_says_what_exit_3_means_for_it() -> None:
    """minimize has nothing undecided: exit 3 means its plan is not proven shortest (it said,
    as explain's help does, that "the output lists what is undecided")."""
    def exit_codes(command: str) -> dict[int, str]:
        text = run_cli(command, "--help").stdout.split("exit codes:\n", 1)[1]
        return {int(code): meaning for code, meaning in
                (line.split(maxsplit=1) for line in text.strip().splitlines())}

    minimize, explain = exit_codes("minimize"), exit_codes("explain")
    assert minimize[3] == "--timeout was reached: the plan printed is the shortest found in time"
    assert minimize[0] == "minimized (the plan printed is proven shortest)"
    assert "undecided" in explain[3]
    assert {code: text for code, text in minimize.items() if code not in (0, 3)} == \
        {code: text for code, text in explain.items() if code not in (0, 3)}
    timed_out = _main("minimize", str(COKE), "--timeout", "1e-9")
    assert timed_out[0] == 3 and timed_out[1].endswith("the shortest valid subsequence found "
                                                       "in time\n")
