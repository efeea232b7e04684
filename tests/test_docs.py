"""The documentation's commands and snippets work as written: the README's, every page's in
docs/, and asp/README.md's."""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import aspexplain
from conftest import EXAMPLES, REPO, run_cli, run_commands_in

# the README and every page of docs/, by their paths from the repository's top folder
PAGES = {path.relative_to(REPO).as_posix(): path.read_text()
         for path in [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]}
README = PAGES["README.md"]
ASP_README = (REPO / "asp" / "README.md").read_text()


def _atoms(output: str) -> list[str]:
    """The atoms of clingo's `--out-atomf='%s.'` output (strings hold spaces and parentheses)."""
    return re.findall(r"\S.*?\)\.(?=\s|$)", output)


def _blocks(text: str, language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", text, flags=re.DOTALL)


def _page_blocks(language: str) -> list[tuple[str, str]]:
    """Each code block of `language` on every page, with the page's name."""
    return [(name, block) for name, text in PAGES.items() for block in _blocks(text, language)]


def test_readme_is_a_front_page_that_links_every_page() -> None:
    assert len(README.splitlines()) <= 150
    assert "(docs/README.md)" in README
    index = PAGES["docs/README.md"]
    for name in PAGES:
        if name.startswith("docs/") and name != "docs/README.md":
            assert f"]({name.removeprefix('docs/')})" in index, name
            assert f"]({name})" in README, name


def _slug(heading: str) -> str:
    """The anchor GitHub gives a heading."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


@pytest.mark.parametrize("name", list(PAGES))
def test_every_link_of_a_page_leads_to_a_file_and_heading(name: str) -> None:
    folder = (REPO / name).parent
    for target in re.findall(r"\]\(([^)\s]+)\)", PAGES[name]):
        if re.match(r"\w+:", target):
            continue
        path, _, anchor = target.partition("#")
        file = (folder / path).resolve() if path else REPO / name
        assert file.exists(), (name, target)
        if anchor:
            headings = re.findall(r"^#+ (.*)$", file.read_text(), flags=re.MULTILINE)
            assert anchor in {_slug(h) for h in headings}, (name, target)


def test_readme_starts_with_install_and_test_commands() -> None:
    first, second = _blocks(README, "sh")[:2]
    assert "pip install . && aspexplain explain examples/coke" in first
    assert "pip install -e '.[test]' && python -m pytest -n auto" in second
    ci = (REPO / ".ci" / "run").read_text()
    assert second.strip().split("&& ")[-2:] == ["pip install -e '.[test]' ",
                                                "python -m pytest -n auto"]
    assert second.strip() in ci.splitlines()  # CI runs the README's command as written


def test_the_pages_have_python_snippets() -> None:
    assert "docs/api.md" in {name for name, _ in _page_blocks("python")}


@pytest.mark.parametrize(("name", "code"), _page_blocks("python"), ids=lambda c: c[:40])
def test_python_snippet_prints_what_it_says(name: str, code: str,
                                            monkeypatch: pytest.MonkeyPatch) -> None:
    """Each Python snippet runs; where "prints" and a block follow it, it prints that block."""
    after = PAGES[name].split(f"```python\n{code}```", 1)[1]
    shown = re.match(r"\s*prints\n\n```\n(.*?)```", after, re.DOTALL)
    monkeypatch.chdir(REPO)
    output = io.StringIO()
    with contextlib.redirect_stdout(output):
        exec(compile(code, name, "exec"), {})
    if shown:
        assert output.getvalue() == shown[1]


def test_readme_main_job_runs() -> None:
    result = run_cli("explain", "examples/coke")
    assert result.returncode == 0, result.stderr
    assert "(RefillFridge coke)" in result.stdout


def _clingo_commands(folder: str) -> list[str]:
    commands = _blocks(ASP_README, "sh")[0].strip().splitlines()
    return [command.replace("examples/coke", f"examples/{folder}") for command in commands]


@pytest.mark.parametrize("folder", ["coke", "proxemics", "door", "lamp", "tidy"])
def test_asp_readme_clingo_commands_give_the_python_links(folder: str, tmp_path: Path) -> None:
    shutil.copytree(REPO / "asp", tmp_path / "asp")
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    outputs = run_commands_in(tmp_path, _clingo_commands(folder))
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
    shown = re.search(r"Step 2 of the door example \(`aspexplain explain examples/door --step 2`\):"
                      r"\n\n```\n(.*?)```", README, re.DOTALL)[1]
    result = run_cli("explain", "examples/door", "--step", "2")
    assert result.stdout == shown


def test_wording_page_says_the_order_the_paragraphs_use() -> None:
    said = " ".join(PAGES["docs/wording.md"].split())
    assert ("first the D-links the step consumes (why it is required: from Init, then from "
            "earlier steps), then the E-links it produces (what it makes possible), then the "
            "E-links from Init it consumes") in said
    # coke's step 0 has one of each: D from Init, E it produces, E from Init
    text = run_cli("explain", "examples/coke", "--step", "0").stdout
    d_from_init = text.index("holds initially and requires serving coke")
    e_produced = text.index("Serving coke results in coke being served")
    e_from_init = text.index("holds initially and enables serving coke")
    assert d_from_init < e_produced < e_from_init


# the pages' placeholders, as the bundled coke example fills them
PLACEHOLDERS = {"DOMAIN": "examples/coke/domain.pddl", "PROBLEM": "examples/coke/problem.pddl",
                "PLAN": "examples/coke/plan", "FOLDER": "examples/coke"}


def _install_blocks() -> list[str]:
    """The README's first two blocks: they install aspexplain (.ci/run runs the second)."""
    return _blocks(README, "sh")[:2]


def _commands() -> list[tuple[str, str, int]]:
    """Each command line of the `sh` blocks of every page but the install commands, filled in,
    with its page and the exit code its comment gives as `(exit N)` (0 when it gives none)."""
    commands = []
    for name, block in _page_blocks("sh"):
        if block in _install_blocks():
            continue
        for line in block.strip().splitlines():
            command, _, comment = line.partition(" #")
            code = re.search(r"\(exit (\d+)\)", comment)
            filled = re.sub(r"\b(DOMAIN|PROBLEM|PLAN|FOLDER)\b",
                            lambda m: PLACEHOLDERS[m[1]], command.strip())
            commands.append((name, filled, int(code[1]) if code else 0))
    return commands


def test_the_pages_command_blocks_are_only_aspexplain_commands() -> None:
    commands = _commands()
    assert len([name for name, _, _ in commands if name == "docs/cli.md"]) >= 8
    assert all(command.startswith("aspexplain ") for _, command, _ in commands)
    assert {code for _, _, code in commands} >= {0, 1}
    assert {name for name, _, _ in commands} >= {"README.md", "docs/cli.md", "docs/pictures.md"}


@pytest.fixture(scope="module")
def examples_copy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder holding a copy of examples/, to run the pages' commands in (some write files)."""
    folder = tmp_path_factory.mktemp("pages")
    shutil.copytree(EXAMPLES, folder / "examples")
    return folder


@pytest.mark.parametrize(("name", "command", "code"), _commands(), ids=lambda c: str(c))
def test_page_commands_run_with_the_documented_exit_code(name: str, command: str, code: int,
                                                         examples_copy: Path) -> None:
    if "| dot " in command and shutil.which("dot") is None:
        command = command.split(" | ")[0] + " > /dev/null"
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    result = subprocess.run(["bash", "-c", f"set -o pipefail; {command}"], cwd=examples_copy,
                            env=env, capture_output=True, text=True, check=False, timeout=300)
    assert result.returncode == code, (name, command, result.stderr)
    assert "Traceback" not in result.stderr
    if code:
        assert result.stderr.count("\n") == 1, result.stderr


def _sessions() -> list[tuple[str, str, str]]:
    """The pages' shell sessions: a block whose first line is `$ aspexplain ...`, then what
    it prints."""
    return [(name, command, shown) for name, text in PAGES.items()
            for command, shown in re.findall(r"```\n\$ (aspexplain [^\n]+)\n(.*?)```", text,
                                             re.DOTALL)]


def test_the_pages_have_sessions() -> None:
    assert ("docs/cli.md", "aspexplain why examples/door 0") in {
        (name, command) for name, command, _ in _sessions()}


@pytest.mark.parametrize(("name", "command", "shown"), _sessions(), ids=lambda c: c[:40])
def test_sessions_print_what_they_show(name: str, command: str, shown: str) -> None:
    result = run_cli(*command.split()[1:])
    assert result.returncode == 0, result.stderr
    assert result.stdout == shown


def test_exit_code_table_lists_every_exit_code_and_no_other() -> None:
    from aspexplain import exitcodes
    from aspexplain.cli import parser as cli_parser
    from test_bad_input import documented_exit_codes

    constants = {value for name, value in vars(exitcodes).items() if name.startswith("EXIT_")}
    assert documented_exit_codes() == constants
    assert set(cli_parser.EXIT_MEANINGS) == constants  # what each command's --help lists
    source = "\n".join((REPO / "src" / "aspexplain" / name).read_text()
                       for name in ("cli/run.py", "cli/parser.py", "__main__.py"))
    assert not re.search(r"(return|exit\(|exit_code =)\s*\d", source), \
        "exit codes are written as EXIT_* constants only"
    errors = (REPO / "src" / "aspexplain" / "errors.py").read_text()
    assert not re.search(r"exit_code = \d", errors)


def test_json_page_sample_has_the_keys_and_first_entries_printed() -> None:
    sample = _blocks(PAGES["docs/json.md"], "json")[0]
    printed = json.loads(run_cli("explain", "examples/coke", "--format", "json").stdout)
    keys = re.findall(r'^  "(\w+)": ', sample, flags=re.MULTILINE)
    assert keys == list(printed)
    for key, value in re.findall(r'^  "(\w+)": (.*?),?$', sample, flags=re.MULTILINE):
        if value.endswith(", ...]"):
            first = json.loads(value.removesuffix(", ...]") + "]")[0]
            actual = printed[key][0]
            for field, shown in first.items():
                if isinstance(shown, str) and shown.endswith(" ..."):
                    assert actual[field].startswith(shown.removesuffix(" ...")), key
                else:
                    assert actual[field] == shown, key
        else:
            assert json.loads(value) == printed[key], key


def test_environment_variables_of_the_tests_are_documented() -> None:
    conftest = (REPO / "tests" / "conftest.py").read_text()
    names = re.findall(r'os\.environ\.get\("(\w+)"', conftest)
    assert "ASPEXPLAIN_CORPUS" in names
    development = PAGES["docs/development.md"]
    for name in names:
        assert f"`{name}`" in development, name


def test_facts_first_line_says_what_follows() -> None:
    output = run_cli("facts", "examples/door").stdout
    header, *facts = output.splitlines()
    assert header.startswith("% aspexplain facts: ")
    used = {(m[1], m[2].count(",") + 1 if m[2] else 0)
            for line in facts if not line.startswith("%")
            for m in [re.match(r'(\w+)\((.*)\)\.$', re.sub(r'"[^"]*"', "s", line))]}
    for name, arity in used:
        assert f"{name}/{arity}" in header, (name, arity)
    assert "asp/README.md" in header


def test_benchmark_help_says_a_whole_sentence() -> None:
    result = subprocess.run([sys.executable, str(REPO / "benchmarks" / "run.py"), "--help"],
                            capture_output=True, text=True, check=True, cwd=REPO)
    description = " ".join(result.stdout.split("\n\n")[1].split())
    assert description.endswith(".") and description[0].isupper(), description


def _witness_commands(folder: Path) -> list[str]:
    """asp/README.md's witness and minimization commands, on the door example in `folder`."""
    block = ASP_README.split("## Witnesses and minimization with clingo", 1)[1]
    return _blocks(block, "sh")[0].strip().splitlines()


@pytest.mark.parametrize("example", ["door", "door-as-published"])
def test_asp_readme_witness_commands_give_the_python_answers(example: str,
                                                            tmp_path: Path) -> None:
    from aspexplain.api import explain_task
    from aspexplain.decide.minimize import minimize_task
    from aspexplain.task.sources import load
    from aspexplain.words.why import demander_witnesses, fact_index
    from conftest import DATA
    from reference import Reference

    shutil.copytree(REPO / "asp", tmp_path / "asp")
    source = EXAMPLES / "door" if example == "door" else DATA / example
    shutil.copytree(source, tmp_path / "examples" / "door")
    outputs = run_commands_in(tmp_path, _witness_commands(tmp_path))
    task = load(*(source / name for name in ("domain.pddl", "problem.pddl", "plan"))).task
    reference = Reference(task)
    facts = fact_index(task)
    labopen = facts["(not (labOpen))"]
    shortest = reference.shortest_witness_length(labopen, 0)
    for output in outputs[1:3]:
        kept = tuple(int(k) for k in re.findall(r"kept\((\d+)\)", output))
        assert re.findall(r"negate\(.*?\)\.", output) == ['negate(neg("(labOpen)"),0).']
        assert reference.is_witness(labopen, 0, kept)
    assert len(re.findall(r"kept\(", outputs[2])) == shortest
    explanation = explain_task(task)
    lines = outputs[3].splitlines()
    demanders = {re.search(r"negate\((.*?),(\d+)\)\.", line).groups() for line in lines}
    assert {(f, t) for f, t in demanders if f != "none"} == {
        (_fact(d.fact), str(d.step)) for d in explanation.demanders}
    for line in lines:
        fact, step = re.search(r"negate\((.*?),(\d+)\)\.", line).groups()
        if fact != "none":
            negation = next(f for f in facts.values() if _fact(str(f)) == fact)
            kept = tuple(int(k) for k in re.findall(r"kept\((\d+)\)", line))
            assert reference.is_witness(negation, int(step), kept)
    assert set(demander_witnesses(task, explanation)) == {
        (facts[d.fact], d.step) for d in explanation.demanders}
    kept = [int(j) for j in re.findall(r"in\((\d+)\)", outputs[4])]
    assert kept == list(minimize_task(task).kept)
    if example == "door":
        # as asp/README.md says (an answer set's atoms come in clingo's order, which differs)
        assert sorted(outputs[1].split()) == sorted(outputs[2].split()) == [
            "kept(1).", 'negate(neg("(labOpen)"),0).']
    else:
        assert outputs[4].split() == ["in(1).", "superfluous(0).", "superfluous(2)."]
def _shown_runs() -> list[tuple[str, str, str]]:
    """The pages' outputs shown after "(`aspexplain ...`):", with their pages and commands."""
    return [(name, command, shown) for name, text in PAGES.items()
            for command, shown in re.findall(r"\(`(aspexplain [^`]+)`\):\n\n```\n(.*?)```", text,
                                             re.DOTALL)]


def test_the_pages_show_outputs() -> None:
    assert {name for name, _, _ in _shown_runs()} >= {"README.md", "docs/wording.md"}


@pytest.mark.parametrize(("name", "command", "shown"), _shown_runs(), ids=lambda c: c[:60])
def test_pages_show_what_those_commands_print(name: str, command: str, shown: str) -> None:
    from conftest import CORPUS, corpus_triples

    if "../shared/corpus/" in command and not corpus_triples():
        pytest.skip(f"no IPC corpus at {CORPUS}")
    args = command.replace("../shared/corpus/", f"{CORPUS}/").split()[1:]
    result = run_cli(*args)
    assert result.returncode == 0, result.stderr
    assert result.stdout == shown


def test_wording_page_door_without_lexicon_is_the_golden() -> None:
    shown = re.search(r"and step 2 of the door without its lexicon:\n\n```\n(.*?)```",
                      PAGES["docs/wording.md"], re.DOTALL)[1]
    golden = (REPO / "tests" / "data" / "default-wording" / "door.txt").read_text()
    assert shown == golden.split("\n\n")[2]


def test_no_file_holds_merge_conflict_markers() -> None:
    import subprocess

    listed = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True)
    if listed.returncode != 0:
        pytest.skip("not a git checkout")
    for name in listed.stdout.splitlines():
        path = REPO / name
        if path.suffix not in {".py", ".md", ".lp", ".toml", ".txt", ".json", ".pddl", ".html",
                               ".css", ".js"} or not path.is_file():
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        assert not re.search(r"^(<<<<<<< |>>>>>>> )", text, re.MULTILINE), name
