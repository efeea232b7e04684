"""The READMEs' commands and snippets work as written."""

from __future__ import annotations

import contextlib
import io
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import aspexplain
from conftest import EXAMPLES, REPO, run_cli

README = (REPO / "README.md").read_text()
ASP_README = (REPO / "asp" / "README.md").read_text()


def _atoms(output: str) -> list[str]:
    """The atoms of clingo's `--out-atomf='%s.'` output (strings hold spaces and parentheses)."""
    return re.findall(r"\S.*?\)\.(?=\s|$)", output)


def _blocks(text: str, language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", text, flags=re.DOTALL)


def test_readme_starts_with_install_and_test_commands() -> None:
    first, second = _blocks(README, "sh")[:2]
    assert "pip install . && aspexplain explain examples/coke" in first
    assert "pip install -e '.[test]' && python -m pytest" in second
    ci = (REPO / ".ci" / "run").read_text()
    assert second.strip().split("&& ")[-2:] == ["pip install -e '.[test]' ", "python -m pytest"]
    assert "pip install -e '.[test]' && python -m pytest" in ci


def test_readme_python_snippet_prints_what_it_says(monkeypatch: pytest.MonkeyPatch) -> None:
    code = _blocks(README, "python")[0]
    shown = re.search(r"prints\n\n```\n(.*?)```", README.split(code, 1)[1], re.DOTALL)[1]
    monkeypatch.chdir(REPO)
    output = io.StringIO()
    with contextlib.redirect_stdout(output):
        exec(compile(code, "README.md", "exec"), {})
    assert output.getvalue() == shown


def test_readme_main_job_runs() -> None:
    result = run_cli("explain", "examples/coke")
    assert result.returncode == 0, result.stderr
    assert "(RefillFridge coke)" in result.stdout


def _clingo_commands(folder: str) -> list[str]:
    commands = _blocks(ASP_README, "sh")[0].strip().splitlines()
    return [command.replace("examples/coke", f"examples/{folder}") for command in commands]


@pytest.mark.parametrize("folder", ["coke", "proxemics", "door"])
def test_asp_readme_clingo_commands_give_the_python_links(folder: str, tmp_path: Path) -> None:
    shutil.copytree(REPO / "asp", tmp_path / "asp")
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    outputs = []
    for command in _clingo_commands(folder):
        result = subprocess.run(["bash", "-c", f"set -o pipefail; {command}"], cwd=tmp_path,
                                env=env, capture_output=True, text=True, check=False)
        assert result.returncode == 0, (command, result.stderr)
        outputs.append(result.stdout)
    expected = aspexplain.explain(*(EXAMPLES / folder / n for n in ("domain.pddl", "problem.pddl",
                                                                     "plan")))
    goal_time = len(expected.plan)
    want = {_atom(f"{link.kind.lower()}_link", link.producer, link.fact, link.consumer, goal_time)
            for link in expected.links}
    want |= {_atom("causal_link", link.producer, link.fact, link.consumer, goal_time)
             for link in expected.causal_links}
    assert set(_atoms(outputs[2])) == want
    assert outputs[3].split() == [f"superfluous({t})." for t in expected.superfluous_steps]
    demanders = _atoms((tmp_path / "coke-demanders.lp").read_text())
    assert sorted(demanders) == sorted(
        f"demander({_fact(d.fact)},{d.step})." for d in expected.demanders
    )


def _fact(fact: str) -> str:
    if fact.startswith("(not "):
        return f'neg("{fact[5:-1]}")'
    return f'pos("{fact}")'


def _atom(name: str, producer: object, fact: str, consumer: object, goal_time: int) -> str:
    time = goal_time if consumer == aspexplain.GOAL else consumer
    return f"{name}({producer},{_fact(fact)},{time})."


def test_asp_readme_shows_what_the_links_command_prints() -> None:
    shown = ASP_README.split("The links\ncommand prints (here one atom per line):\n\n```\n", 1)[1]
    shown_atoms = _atoms(shown.split("```", 1)[0])
    result = subprocess.run(["bash", "-c", "; ".join(_clingo_commands("coke")[:3])],
                            cwd=REPO, capture_output=True, text=True, check=False,
                            env={**os.environ,
                                 "PATH": f"{Path(sys.executable).parent}{os.pathsep}"
                                         f"{os.environ['PATH']}"})
    for leftover in ("coke.lp", "coke-demanders.lp"):
        with contextlib.suppress(FileNotFoundError):
            (REPO / leftover).unlink()
    assert _atoms(result.stdout) == shown_atoms


def test_readme_door_paragraph_is_what_explain_prints() -> None:
    shown = re.search(r"then what it makes possible:\n\n```\n(.*?)```", README, re.DOTALL)[1]
    result = run_cli("explain", "examples/door", "--step", "2")
    assert result.stdout == shown


def test_exit_code_table_lists_every_exit_code_and_no_other() -> None:
    from aspexplain import cli, exitcodes
    from test_bad_input import documented_exit_codes

    constants = {value for name, value in vars(exitcodes).items() if name.startswith("EXIT_")}
    assert documented_exit_codes() == constants
    assert set(cli._EXIT_MEANINGS) == constants  # what each command's --help lists
    source = "\n".join((REPO / "src" / "aspexplain" / name).read_text()
                       for name in ("cli.py", "__main__.py"))
    assert not re.search(r"(return|exit\(|exit_code =)\s*\d", source), \
        "exit codes are written as EXIT_* constants only"
    errors = (REPO / "src" / "aspexplain" / "errors.py").read_text()
    assert not re.search(r"exit_code = \d", errors)
