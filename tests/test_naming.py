"""The default wording without a lexicon (aspexplain.words.naming), and `aspexplain lexicon`.

Goldens: one paragraph of each corpus domain and every example with its lexicon removed, in
tests/data/default-wording/; starter lexicons in tests/data/lexicon/. A starter lexicon loaded
unchanged must give the default wording byte for byte.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from aspexplain.words.lexicon import check_phrase
from aspexplain.words.naming import action_template, gerund, predicate_template, words
from conftest import CORPUS, DATA, EXAMPLES, REPO, run_cli
from names_table import SOURCES, domain_rows, read_table
from test_examples import RUNS

DEFAULT_WORDING = DATA / "default-wording"
LEXICONS = DATA / "lexicon"
CORPUS_ADL = Path(os.environ.get("ASPEXPLAIN_CORPUS_ADL", REPO.parent / "shared" / "corpus-adl"))

# one paragraph (the step given) of a small plan of each domain; blocks has a whole golden in
# test_verbalize.py
CORPUS_PARAGRAPHS = {
    "logistics": (CORPUS / "logistics", "p01", 2),
    "gripper": (CORPUS / "gripper", "p01", 2),
    "rovers": (CORPUS / "rovers", "p01", 0),
    "miconic": (CORPUS_ADL / "miconic-fulladl", "p01", 1),
}
# starter lexicons: (domain, problem or None)
STARTERS = {
    "coke": (EXAMPLES / "coke" / "domain.pddl", EXAMPLES / "coke" / "problem.pddl"),
    "door": (EXAMPLES / "door" / "domain.pddl", None),
    "blocks": (CORPUS / "blocks" / "domain.pddl", CORPUS / "blocks" / "p01.pddl"),
    "rovers": (CORPUS / "rovers" / "domain.pddl", None),
}


@pytest.mark.parametrize(("name", "expected"), [
    ("serve", "serving"), ("move", "moving"), ("stack", "stacking"), ("get", "getting"),
    ("drop", "dropping"), ("tie", "tying"), ("see", "seeing"), ("visit", "visiting"),
    ("open", "opening"), ("refill", "refilling"), ("board", "boarding"), ("toggling", "toggling"),
])
def test_gerunds(name: str, expected: str) -> None:
    assert gerund(name) == expected


def test_the_issues_examples() -> None:
    assert action_template("serve", 1) == "serving {0}"
    assert action_template("RefillFridge", 0) == "refilling fridge"
    assert action_template("drive-truck", 3) == "driving truck {0} {1} {2}"
    assert action_template("pick-up", 1) == "picking up {0}"
    assert action_template("up", 2) == "going up {0} {1}"  # miconic
    assert action_template("takeoff", 3) == "taking off {0} {1} {2}"  # airport, once "takeoffing"
    assert action_template("ClosePassby", 0) == "passing by closely"  # proxemics
    assert action_template("base-left", 1) == "moving base left {0}"  # tidybot
    assert predicate_template("served", 1) == "{0} being served"
    assert predicate_template("served", 1, positive=False) == "{0} not being served"
    assert predicate_template("clear", 1) == "{0} being clear"
    assert predicate_template("at", 2) == "{0} being at {1}"
    assert predicate_template("on", 2) == "{0} being on {1}"
    assert words("COKE") == ["coke"]
    assert words("INFRIDGE") == ["in", "fridge"]
    assert words("ontable") == ["on", "table"]
    assert words("instrument") == ["instrument"]  # once "in strument"
    assert words("includes") == ["includes"]
    assert words("attached") == ["attached"]


@pytest.mark.parametrize(("name", "arity", "true", "false"), [
    ("holding", 1, "{0} being held", "{0} not being held"),  # blocks: a subject, as a state
    ("handempty", 0, "the hand being empty", "the hand not being empty"),
    ("package", 1, "{0} being a package", "{0} not being a package"),
    ("airport", 1, "{0} being an airport", "{0} not being an airport"),
    ("in-city", 2, "{0} being in city {1}", "{0} not being in city {1}"),
    ("at-robby", 1, "robby being at {0}", "robby not being at {0}"),
    ("carry", 2, "{0} being carried by {1}", "{0} not being carried by {1}"),  # gripper
    ("lifting", 2, "{0} lifting {1}", "{0} not lifting {1}"),  # depot: hoist0 lifting crate1
    ("have_image", 3, "{0} having an image of {1} with {2}",
     "{0} not having an image of {1} with {2}"),
    ("can_traverse", 3, "{0} being able to traverse from {1} to {2}",
     "{0} not being able to traverse from {1} to {2}"),
    ("supports", 2, "{0} supporting {1}", "{0} not supporting {1}"),  # as the other gerunds
    ("calibrated", 2, "{0} being calibrated for {1}", "{0} not being calibrated for {1}"),
    ("at_lander", 2, "{0} being at {1}", "{0} not being at {1}"),
    ("calibration_target", 2, "the calibration target of {0} being {1}",
     "the calibration target of {0} not being {1}"),
    ("at", 1, "the robot being at {0}", "the robot not being at {0}"),  # termes
    ("IS-DEPOT", 1, "{0} being a depot", "{0} not being a depot"),
    ("instrument", 1, "{0} being an instrument", "{0} not being an instrument"),  # satellite
    ("violation", 0, "there being a violation", "there being no violation"),  # proxemics
    ("objscheduled", 0, "the object being scheduled", "the object not being scheduled"),
    # miconic's names
    ("origin", 2, "the origin of {0} being {1}", "the origin of {0} not being {1}"),
    ("destin", 2, "the destination of {0} being {1}", "the destination of {0} not being {1}"),
    ("no-access", 2, "{0} having no access to {1}", "{0} having access to {1}"),
    ("lift-at", 1, "the lift being at {0}", "the lift not being at {0}"),
    ("going_up", 1, "{0} going up", "{0} not going up"),
    ("boarded", 1, "{0} being boarded", "{0} not being boarded"),
])
def test_facts_by_arity(name: str, arity: int, true: str, false: str) -> None:
    assert predicate_template(name, arity) == true
    assert predicate_template(name, arity, positive=False) == false


def corpus_paragraph_args(name: str) -> list[str]:
    folder, problem, step = CORPUS_PARAGRAPHS[name]
    return ["explain", str(folder / "domain.pddl"), str(folder / f"{problem}.pddl"),
            str(folder / f"{problem}.plan"), "--step", str(step)]


def corpus_paragraph_skip(name: str) -> str | None:
    """Why this paragraph cannot be made here: no corpus, or a domain the reader refuses."""
    folder = CORPUS_PARAGRAPHS[name][0]
    if not (folder / "domain.pddl").is_file():
        return f"no corpus at {folder}"
    result = run_cli("validate", *corpus_paragraph_args(name)[1:4])
    if result.returncode == 2 and "not supported" in result.stderr:
        return f"{name} needs ADL: {result.stderr.strip()}"
    return None


@pytest.mark.parametrize("name", sorted(CORPUS_PARAGRAPHS))
def test_corpus_paragraph_matches_golden(name: str) -> None:
    reason = corpus_paragraph_skip(name)
    if reason:
        pytest.skip(reason)
    result = run_cli(*corpus_paragraph_args(name))
    assert result.returncode == 0, result.stderr
    assert result.stdout == (DEFAULT_WORDING / f"{name}.txt").read_text()


def without_lexicon(run: str, folder: Path) -> list[str]:
    """Copy an example's domain, problem and plan to `folder` (no lexicon.toml beside them)."""
    source, problem, _ = RUNS[run]
    for name in ("domain.pddl", problem, "plan"):
        shutil.copy(EXAMPLES / source / name, folder / name)
    return ["explain", str(folder / "domain.pddl"), str(folder / problem), str(folder / "plan")]


@pytest.mark.parametrize("run", sorted(RUNS))
def test_example_without_lexicon_matches_golden(run: str, tmp_path: Path) -> None:
    result = run_cli(*without_lexicon(run, tmp_path))
    assert result.returncode == 0, result.stderr
    assert result.stdout == (DEFAULT_WORDING / f"{run}.txt").read_text()


def starter_args(name: str) -> list[str]:
    domain, problem = STARTERS[name]
    return ["lexicon", str(domain), *([str(problem)] if problem else [])]


@pytest.mark.parametrize("name", sorted(STARTERS))
def test_starter_lexicon_matches_golden(name: str) -> None:
    if not STARTERS[name][0].is_file():
        pytest.skip(f"no corpus at {CORPUS}")
    result = run_cli(*starter_args(name))
    assert result.returncode == 0, result.stderr
    assert result.stdout == (LEXICONS / f"{name}.toml").read_text()


def _round_trip(explain: list[str], tmp_path: Path) -> None:
    """The starter lexicon of this domain and problem, loaded unchanged, words as no lexicon."""
    lexicon = tmp_path / "starter.toml"
    made = run_cli("lexicon", explain[1], explain[2])
    assert made.returncode == 0, made.stderr
    lexicon.write_text(made.stdout)
    for extra in ([], ["--format", "json"], ["--summary"]):
        plain = run_cli(*explain, *extra)
        given = run_cli(*explain, *extra, "--lexicon", str(lexicon))
        assert plain.returncode == given.returncode == 0, given.stderr
        assert given.stdout == plain.stdout


@pytest.mark.parametrize("run", sorted(RUNS))
def test_starter_lexicon_unchanged_gives_the_default_wording(run: str, tmp_path: Path) -> None:
    _round_trip(without_lexicon(run, tmp_path), tmp_path)


@pytest.mark.parametrize("name", ["logistics", "gripper", "rovers"])
def test_starter_lexicon_round_trip_on_the_corpus(name: str, tmp_path: Path) -> None:
    if corpus_paragraph_skip(name):
        pytest.skip(f"no corpus at {CORPUS}")
    _round_trip(corpus_paragraph_args(name)[:4], tmp_path)


def test_lexicon_command_usage() -> None:
    three = run_cli("lexicon", "a", "b", "c")
    assert three.returncode == 2
    assert three.stderr == ("aspexplain: error: expected DOMAIN or DOMAIN PROBLEM, given 3 "
                            "inputs (see aspexplain lexicon --help)\n")
    missing = run_cli("lexicon", "no-such-domain.pddl")
    assert missing.returncode == 2
    assert missing.stderr == "aspexplain: no-such-domain.pddl: no such file\n"


NAMES = st.from_regex(r"[A-Za-z][A-Za-z0-9]{0,7}([-_][A-Za-z0-9]{1,7}){0,3}", fullmatch=True)


@settings(max_examples=300, deadline=None)
@given(name=NAMES, arity=st.integers(0, 4), positive=st.booleans())
@example(name="S", arity=2, positive=False)  # once "{0} does not  {1}"
@example(name="has", arity=2, positive=False)  # once "{0} does not ha {1}"
@example(name="_", arity=1, positive=True)  # separators only: once an IndexError
@example(name="__", arity=0, positive=False)
@example(name="-_", arity=2, positive=True)
def test_every_default_phrase_holds_each_argument_once(name: str, arity: int,
                                                       positive: bool) -> None:
    """Whatever the name, a default phrase names every argument exactly once and is a phrase
    a lexicon accepts, so the starter lexicon always loads."""
    for template in (predicate_template(name, arity, positive), action_template(name, arity)):
        slots = re.findall(r"\{(\d+)\}", template)
        assert sorted(slots) == [str(i) for i in range(arity)], template
        assert check_phrase(template, arity, "phrase") == template
        assert template.strip() == template and "  " not in template


def test_a_verb_in_the_third_person_reads_as_its_gerund() -> None:
    """`owns` was "{0} does not own {1}": a finite verb among the "-ing" phrases of a list."""
    from aspexplain.words.naming import predicate_template

    assert predicate_template("owns", 2, False) == "{0} not owning {1}"
    assert predicate_template("has", 2, False) == "{0} not having {1}"
    assert predicate_template("S", 2, False) == "the s of {0} not being {1}"


# names of separators only: the reader takes them (it takes any name but `-`, `?x` and `:k`),
# so every command words them, as written
SEPARATOR_DOMAIN = """(define (domain d) (:requirements :strips :negative-preconditions)
  (:predicates (__ ?d) (-_ ?d))
  (:action _ :parameters (?d) :precondition (__ ?d) :effect (and (not (__ ?d)) (-_ ?d))))
"""
SEPARATOR_PROBLEM = "(define (problem p) (:domain d) (:objects o) (:init (__ o)) (:goal (-_ o)))"


def test_a_name_of_separators_only_is_its_own_word() -> None:
    assert words("_") == ["_"] and words("-_") == ["-_"]
    assert action_template("_", 1) == "_ {0}"
    assert predicate_template("__", 1) == "{0} being __"
    assert predicate_template("__", 0, False) == "it not being __"


def test_an_action_and_a_predicate_named_by_separators_are_explained(tmp_path: Path) -> None:
    """`validate` takes `_` and `__`, so explain and lexicon word them (once an IndexError)."""
    (tmp_path / "domain.pddl").write_text(SEPARATOR_DOMAIN)
    (tmp_path / "problem.pddl").write_text(SEPARATOR_PROBLEM)
    (tmp_path / "plan").write_text("(_ o)\n")
    explained = run_cli("explain", str(tmp_path))
    assert explained.returncode == 0, explained.stderr
    assert explained.stdout.startswith("0 (_ o)\n")
    assert "_ o results in o being -_, which fulfills the goal." in explained.stdout
    made = run_cli("lexicon", str(tmp_path / "domain.pddl"))
    assert made.returncode == 0, made.stderr
    assert '_ = "_ {0}"' in made.stdout.splitlines()
    assert '__ = { true = "{0} being __", false = "{0} not being __" }' in made.stdout
    (tmp_path / "lexicon.toml").write_text(made.stdout)
    again = run_cli("explain", str(tmp_path))
    assert again.returncode == 0, again.stderr
    assert again.stdout == explained.stdout


def test_names_table_gives_each_name_its_phrase() -> None:
    """tests/data/default-wording/names.tsv: every predicate and action name of the corpus,
    corpus-adl and example domains with its phrase, recomputed from the table alone (so it
    runs without ../shared). Rewrite it with `python tests/names_table.py` and read the diff."""
    rows = read_table()
    assert len(rows) > 300
    changed = [(row.domain, row.name, held, row.phrases()) for row, held in rows
               if row.phrases() != held]
    assert not changed, changed[:10]


@pytest.mark.parametrize("source", sorted(SOURCES))
def test_names_table_holds_every_name_of_its_domains(source: str) -> None:
    folder = SOURCES[source]
    if not any(folder.glob("*/domain.pddl")):
        pytest.skip(f"no {source} at {folder}")
    held = [row for row, _ in read_table() if row.source == source]
    assert held == domain_rows(source, folder)


def test_names_table_phrases_have_a_subject() -> None:
    """The issue's faults stay gone: no fact phrase starts with "not" or a bare gerund (no
    subject), none says "not being no" or "not .. not", and none is its action's phrase."""
    for row, (true, false) in read_table():
        if row.kind != "predicate":
            continue
        for phrase in (true, false):
            first = phrase.split()[0]
            assert first not in ("not", "being", "having") and not first.endswith("ing"), row
            assert "not being no " not in phrase and phrase.count("not ") < 2, row
    actions = {(row.domain, row.phrases()[0].split()[0]) for row, _ in read_table()
               if row.kind == "action"}
    assert not [row for row, (true, _) in read_table()
                if row.kind == "predicate" and (row.domain, true.split()[0]) in actions]


def test_a_glued_name_loads_the_segmenter_only_when_needed() -> None:
    """Names the tables know never import wordninja (it takes 0.7 s); an unknown glued one
    does, in a fresh interpreter."""
    code = ("import sys\nfrom aspexplain.words.naming import predicate_template as p\n"
            "p('handempty', 0); p('instrument', 1); p('communicated_soil_data', 1)\n"
            "before = 'wordninja' in sys.modules\n"
            "print(before, p('objscheduled', 0), p('truckloaded', 1), 'wordninja' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout == "False the object being scheduled {0} being truck loaded True\n"
