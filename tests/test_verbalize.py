"""The words: templates, order, merging, "earlier", lexicons and the default English."""

from __future__ import annotations

from pathlib import Path

import pytest

import aspexplain
from aspexplain.words.lexicon import words_of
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


# --detail brief, one sentence per step (issue 23): the door, coke, a gripper plan, and the
# temporal door (brief names facts, not snaps, so it reads the same for durative actions)
BRIEF = DATA / "brief"
BRIEF_RUNS = {"door": [str(DOOR)], "coke": [str(EXAMPLES / "coke")],
              "door-temporal": [str(EXAMPLES / "door-temporal")],
              "gripper-p01": [str(CORPUS / "gripper" / name)
                              for name in ("domain.pddl", "p01.pddl", "p01.plan")]}


def brief_args(name: str) -> list[str]:
    return ["explain", *BRIEF_RUNS[name], "--detail", "brief"]


@pytest.mark.parametrize("name", sorted(BRIEF_RUNS))
def test_brief_matches_golden(name: str) -> None:
    if not Path(BRIEF_RUNS[name][0]).exists():
        pytest.skip(f"no corpus at {CORPUS}")
    result = run_cli(*brief_args(name))
    assert result.returncode == 0, result.stderr
    assert result.stdout == (BRIEF / f"{name}.txt").read_text()
    paragraphs = result.stdout.strip().split("\n\n")
    for entry in paragraphs:  # one sentence per step
        text = entry.split("\n", 1)[1]
        assert text.count(". ") == 0 and text.endswith("."), text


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
    assert entries[1].text == "There being a p holds initially and fulfills the goal."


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
                                                      "the fridge")  # inFridge by default


def _door_past_its_deadline(monkeypatch: pytest.MonkeyPatch) -> aspexplain.Explanation:
    """The door explained with a deadline that has passed before the search starts: no step is
    examined, whatever the machine's speed."""
    from aspexplain import api
    from aspexplain.deadline import Deadline

    monkeypatch.setattr(api, "Deadline", lambda seconds: Deadline(-1.0))
    return aspexplain.explain(DOOR / "domain.pddl", DOOR / "problem.pddl", DOOR / "plan",
                              timeout=5.0)


def test_a_step_whose_questions_are_undecided_says_so(monkeypatch: pytest.MonkeyPatch) -> None:
    explanation = _door_past_its_deadline(monkeypatch)
    assert not explanation.complete
    assert explanation.unexamined_steps == (0, 1, 2)
    texts = [entry.text for entry in explanation.explanations]
    # step 0 has no link left that is known; it said "Nothing in the plan's links explains" it
    assert texts[0] == "Not decided within the time limit: which facts require this step."
    for text in texts[1:]:
        assert text.endswith(". Not decided within the time limit: which facts require this step.")
        assert "Nothing" not in text
    note = explanation.explanations[0].sentences[-1]
    assert note.links == () and note.referents == ()


def test_undecided_facts_are_named_in_their_step_and_counted_past_three() -> None:
    from aspexplain.api import explain_task
    from aspexplain.explanation import Demander
    from aspexplain.task.sources import load
    from aspexplain.words.lexicon import Lexicon
    from aspexplain.words.verbalize import Words, explanations

    task = load(DOOR / "domain.pddl", DOOR / "problem.pddl", DOOR / "plan").task
    complete = explain_task(task)
    full = [entry.text for entry in explanations(complete, task, Lexicon())]
    # As if the search had left four facts of step 0 and one of step 1 open: their links are
    # not known (api._link_groups leaves them out), so step 0 has no sentence of its own.
    open_0 = ["(not (inLab))", "(not (labOpen))", "(inOffice)", "(not (soundProtected))"]
    cut = complete._replace(
        link_groups=tuple(g for g in complete.link_groups
                          if g.consumer != 0 and (g.fact, g.consumer) != ("(labOpen)", 1)),
        demanders=tuple(d for d in complete.demanders if d.step != 0),
        undecided=(*(Demander(fact, 0) for fact in open_0), Demander("(labOpen)", 1)))
    words = Words(task, Lexicon())
    texts = [entry.text for entry in explanations(cut, task, Lexicon())]
    assert texts[0] == ("Not decided within the time limit: whether each of "
                        f"{words.fact(open_0[0])}, {words.fact(open_0[1])}, "
                        f"{words.fact(open_0[2])} and 1 other fact requires this step.")
    assert texts[1] == (f"{full[1]} Not decided within the time limit: whether "
                        f"{words.fact('(labOpen)')} requires this step.")
    assert texts[2] == full[2]
    # a step left without sentences in a cut run, with no open question of its own, does not
    # claim that nothing in the plan's links explains it: an undecided link might
    only_1 = cut._replace(undecided=(Demander("(labOpen)", 1),))
    assert explanations(only_1, task, Lexicon())[0].text == (
        "Nothing decided within the time limit explains this step.")
    # an open superfluous step leaves no link out
    steps_only = cut._replace(undecided=(), undecided_steps=(0,))
    assert explanations(steps_only, task, Lexicon())[0].text == (
        "Nothing in the plan's links explains this step.")
