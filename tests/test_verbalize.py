"""The words: templates, order, merging, "earlier", lexicons and the default English."""

from __future__ import annotations

from pathlib import Path

import pytest

import aspexplain
from aspexplain.lexicon import words_of
from conftest import CORPUS, DATA, EXAMPLES, corpus_triples, run_cli

BLOCKS_GOLDEN = DATA / "blocks-p01.expected.txt"
DOOR = EXAMPLES / "door"


def blocks_args() -> list[str]:
    if not corpus_triples():
        return []
    blocks = CORPUS / "blocks"
    return ["explain", str(blocks / "domain.pddl"), str(blocks / "p01.pddl"),
            str(blocks / "p01.plan")]


@pytest.mark.skipif(not corpus_triples(), reason=f"no IPC corpus at {CORPUS}")
def test_blocks_without_lexicon_matches_golden() -> None:
    result = run_cli(*blocks_args())
    assert result.returncode == 0, result.stderr
    assert result.stdout == BLOCKS_GOLDEN.read_text()


def _door() -> aspexplain.Explanation:
    return aspexplain.explain(DOOR / "domain.pddl", DOOR / "problem.pddl", DOOR / "plan")


def test_d_links_come_first_and_earlier_marks_the_distant_producer() -> None:
    texts = [entry.text for entry in _door().explanations]
    assert texts[0].startswith("Not being in the lab and the lab door being closed hold "
                               "initially and require asking a human to open the lab door.")
    assert texts[2].startswith("Asking a human to open the lab door earlier results in the "
                               "office not being sound-protected, which requires asking a human "
                               "to close the lab door.")
    assert sum("earlier" in text for text in texts) == 1
    for text in texts:
        for sentence in text.split(". "):
            assert sentence[0].isupper()
        assert text.endswith(".")


def test_step_option_and_causal_contrast() -> None:
    one = run_cli("explain", str(DOOR), "--step", "1")
    assert one.returncode == 0
    assert one.stdout.startswith("1 (MoveOfficeLab)\n")
    assert one.stdout.count("\n\n") == 0
    causal = run_cli("explain", str(EXAMPLES / "coke"), "--links", "causal")
    assert ("The robot executes serving coke in order to achieve there not being coke in the "
            "fridge, which enables refilling the fridge.") in causal.stdout
    bad = run_cli("explain", str(DOOR), "--step", "3")
    assert bad.returncode == 2
    assert "--step 3: the plan's steps are 0 to 2" in bad.stderr


def test_init_alone_fulfilling_the_goal_gets_a_closing_paragraph() -> None:
    domain = "(define (domain d) (:requirements :strips) (:predicates (p) (q)) " \
             "(:action a :parameters () :effect (q)))"
    problem = "(define (problem x) (:domain d) (:init (p)) (:goal (and (p) (q))))"
    entries = aspexplain.explain(domain, problem, "(a)").explanations
    assert [(e.step, e.action) for e in entries] == [(0, "(a)"), (1, "goal")]
    assert entries[1].text == "P holds initially and fulfills the goal."


def test_default_words_from_names() -> None:
    assert words_of("inFridge") == "in fridge"
    assert words_of("pick-up") == "pick up"
    assert words_of("at_robot") == "at robot"
    assert words_of("ASK-HUMAN") == "ask human"  # all upper case: lower-cased
    assert words_of("openURL") == "open URL"  # an upper-case part of a mixed name stays


def test_plan_explainer_format() -> None:
    import json
    result = run_cli("explain", str(EXAMPLES / "coke"), "--format", "plan-explainer")
    data = json.loads(result.stdout)
    assert list(data) == ["D-LINKS", "E-LINKS", "VERBALIZATION"]
    assert data["D-LINKS"] == [[-1, "Init", "(not (served coke))", 0, "(serve coke)"],
                               [0, "(serve coke)", "(not (infridge coke))", 1,
                                "(refillfridge coke)"]]
    assert data["E-LINKS"][-1][3:] == [2, "Goal"]
    assert list(data["VERBALIZATION"]) == ["ACTION0", "ACTION1"]


def _with_lexicon(tmp_path: Path, text: str) -> tuple[int, str]:
    lexicon = tmp_path / "words.toml"
    lexicon.write_text(text)
    result = run_cli("explain", str(EXAMPLES / "coke"), "--lexicon", str(lexicon))
    return result.returncode, result.stderr


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('[predicates]\ninFridge = { true = "in {1}" }\n',
         r"words.toml:2:1: predicate 'inFridge' (true) uses slot {1}, but it has 1 argument(s)"),
        ('[actions]\nServe = "serving {drink}"\n',
         "words.toml:2:1: action 'Serve' has slot {drink}; slots are plain argument numbers"),
        ('[predicate]\n', "words.toml:1:1: unknown section 'predicate'"),
        ('[predicates]\nfull = { true = "full" }\n', "words.toml:2:1: unknown predicate 'full'"),
        ('[predicates]\nserved = { yes = "served" }\n',
         "words.toml:2:1: predicate 'served' has unknown key 'yes'"),
        ('[objects]\npepsi = ""\n', "words.toml:2:1: object 'pepsi' is empty"),
        ('[actions]\nServe = "serving {0"\n', "words.toml:2:1: action 'Serve'"),
        ('[actions\n', "words.toml:1:9: not valid TOML"),
    ],
)
def test_bad_lexicons_are_one_line_exit_2(tmp_path: Path, text: str, message: str) -> None:
    code, stderr = _with_lexicon(tmp_path, text)
    assert code == 2
    assert stderr.count("\n") == 1
    assert message in stderr


def test_lexicon_beside_the_domain_is_found_and_can_be_overridden(tmp_path: Path) -> None:
    found = aspexplain.explain(EXAMPLES / "coke" / "domain.pddl",
                               EXAMPLES / "coke" / "problem.pddl", EXAMPLES / "coke" / "plan")
    assert found.explanations[1].text.startswith("Serving coke results in")
    lexicon = tmp_path / "short.toml"
    lexicon.write_text('[actions]\nServe = "handing over {0}"\n')
    given = aspexplain.explain(EXAMPLES / "coke" / "domain.pddl",
                               EXAMPLES / "coke" / "problem.pddl", EXAMPLES / "coke" / "plan",
                               lexicon=lexicon)
    assert given.explanations[1].text.startswith("Handing over coke results in coke not being in "
                                                      "fridge")
