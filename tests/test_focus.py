"""Focus and modes: --object, --steps (text and JSON alike), --order, per-sentence links and
referents in JSON, Explanation.step(n), and the summary in JSON."""

from __future__ import annotations

import json

import pytest

import aspexplain
from aspexplain.words.summary import MOST_WORDS, NAMED
from conftest import CORPUS, DATA, EXAMPLES, corpus_triples, needs_corpus, run_cli

FOCUS = DATA / "focus"
DOOR = str(EXAMPLES / "door")
BLOCKS = CORPUS / "blocks"

# golden name -> arguments; those on the corpus skip without it
FOCUS_RUNS = {
    "door-steps-1..2": ["explain", DOOR, "--steps", "1..2"],
    "door-e-first": ["explain", DOOR, "--order", "e-first"],
    "blocks-object-c": ["explain", str(BLOCKS / "domain.pddl"), str(BLOCKS / "p01.pddl"),
                        str(BLOCKS / "p01.plan"), "--object", "c"],
}


def _needs(args: list[str]) -> None:
    if str(CORPUS) in " ".join(args) and not corpus_triples():
        pytest.skip(f"no IPC corpus at {CORPUS}")


@pytest.mark.parametrize("name", sorted(FOCUS_RUNS))
def test_focus_matches_golden(name: str) -> None:
    _needs(FOCUS_RUNS[name])
    result = run_cli(*FOCUS_RUNS[name])
    assert result.returncode == 0, result.stderr
    assert result.stdout == (FOCUS / f"{name}.txt").read_text()


def _json(*args: str) -> dict:
    result = run_cli(*args, "--format", "json")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


@pytest.mark.parametrize("name", sorted(FOCUS_RUNS))
def test_json_explanations_are_filtered_as_the_text(name: str) -> None:
    _needs(FOCUS_RUNS[name])
    text = (FOCUS / f"{name}.txt").read_text()
    data = _json(*FOCUS_RUNS[name])
    assert "\n\n".join(f"{e['step']} {e['action']}\n{e['text']}" for e in data["explanations"]) \
        + "\n" == text
    whole = _json(*FOCUS_RUNS[name][:-2]) if "--order" not in FOCUS_RUNS[name] else data
    assert data["links"] == whole["links"]  # the links are always the whole plan's


def test_object_keeps_exactly_the_sentences_that_mention_it() -> None:
    if not corpus_triples():
        pytest.skip(f"no IPC corpus at {CORPUS}")
    args = FOCUS_RUNS["blocks-object-c"][:-2]
    whole = _json(*args)
    focused = _json(*args, "--object", "C")
    kept = [s for e in focused["explanations"] for s in e["sentences"]]
    expected = [s for e in whole["explanations"] for s in e["sentences"]
                if "C" in s["referents"]]
    assert kept == expected
    assert 0 < len(kept) < sum(len(e["sentences"]) for e in whole["explanations"])


def test_sentences_carry_their_links_and_referents() -> None:
    data = _json("explain", str(EXAMPLES / "coke"))
    first = data["explanations"][0]["sentences"][0]
    assert first == {"text": "That coke is not served holds initially and requires serving "
                             "coke.",
                     "links": [{"type": "D", "fact": "(not (served coke))", "consumer": 0,
                                "producers": ["init"]}],
                     "referents": ["coke"]}
    for entry in data["explanations"]:
        assert " ".join(s["text"] for s in entry["sentences"]) == entry["text"]
    # every link is worded by some sentence, and no sentence words a link that is not one
    worded = {(group["type"], producer, group["fact"], group["consumer"])
              for entry in data["explanations"] for s in entry["sentences"]
              for group in s["links"] for producer in group["producers"]}
    assert worded == {(link["type"], link["producer"], link["fact"], link["consumer"])
                      for link in data["links"]}


def test_e_first_says_what_a_step_makes_possible_before_why_it_is_required() -> None:
    d_first = aspexplain.explain(EXAMPLES / "door" / "domain.pddl",
                                 EXAMPLES / "door" / "problem.pddl",
                                 EXAMPLES / "door" / "plan").step(0)
    e_first = run_cli("explain", DOOR, "--order", "e-first", "--step", "0").stdout
    kinds = [s.links[0].kind for s in d_first.sentences]
    assert kinds == sorted(kinds, key="DE".index)
    reordered = [s.text for s in d_first.sentences if s.links[0].kind == "E"] + \
                [s.text for s in d_first.sentences if s.links[0].kind == "D"]
    assert e_first == f"0 (AskHumanToOpenLabDoor)\n{' '.join(reordered)}\n"


def test_step_n_is_that_steps_explanation() -> None:
    explanation = aspexplain.explain(EXAMPLES / "coke" / "domain.pddl",
                                     EXAMPLES / "coke" / "problem.pddl", EXAMPLES / "coke" / "plan")
    assert explanation.step(1) == explanation.explanations[1]
    assert explanation.step(1).action == "(RefillFridge coke)"
    with pytest.raises(IndexError, match="the plan has steps 0 to 1"):
        explanation.step(2)


def test_summary_in_json() -> None:
    data = _json("explain", str(EXAMPLES / "coke"), "--summary")
    summary = data["summary"]
    assert summary["action"] == "summary"
    assert summary["text"] == (EXAMPLES / "coke" / "expected-summary.txt").read_text() \
        .removeprefix("Summary\n").removesuffix("\n")
    repair = summary["sentences"][-1]
    assert repair["links"] == [{"type": "D", "fact": "(not (inFridge coke))", "consumer": 1,
                                "producers": [0]}]


@pytest.mark.parametrize(("args", "message"), [
    (["--object", "pepsi"], "--object pepsi: the problem has no such object (its objects: coke)"),
    (["--steps", "1..5"], "--steps 1..5: the plan's steps are 0 to 1"),
    (["--steps", "1-5"], "argument --steps: '1-5' is not a range of steps A..B, such as 0..3"),
    (["--steps", "2..1"], "argument --steps: '2..1': the first step is after the last"),
    (["--step", "1", "--steps", "0..1"], "--step N and --steps A..B choose steps both"),
    (["--summary", "--links", "causal"], "--summary is made from E- and D-links"),
    (["--summary", "--format", "plan-explainer"], "--format plan-explainer has no place for a "
                                                  "summary"),
])
def test_bad_focus_is_one_line_exit_2(args: list[str], message: str) -> None:
    result = run_cli("explain", str(EXAMPLES / "coke"), *args)
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1
    assert message in result.stderr


def test_object_focuses_the_summary_too() -> None:
    if not corpus_triples():
        pytest.skip(f"no IPC corpus at {CORPUS}")
    gripper = CORPUS / "gripper"
    args = ["explain", str(gripper / "domain.pddl"), str(gripper / "p01.pddl"),
            str(gripper / "p01.plan"), "--summary"]
    whole = _json(*args)["summary"]["sentences"]
    focused = _json(*args, "--object", "ball1")["summary"]["sentences"]
    assert focused == [s for s in whole if "ball1" in s["referents"]]
    assert 0 < len(focused) < len(whole)


@needs_corpus()
def test_a_long_chain_makes_no_long_summary() -> None:
    # visitall: every move serves every later cell through the chain of moves; the summary
    # names the move that visits a cell and counts the earlier ones
    # (--detail full); by default the summary is bounded, the goal facts grouped by predicate
    folder = CORPUS / "visitall"
    inputs = [str(folder / name) for name in ("domain.pddl", "p01.pddl", "p01.plan")]
    result = run_cli("explain", *inputs, "--summary", "--detail", "full")
    assert result.returncode == 0, result.stderr
    sentences = [s for s in result.stdout.splitlines()[-1].split(". ") if s]
    assert all(s.count("oving") <= NAMED for s in sentences)
    assert any("earlier steps (steps 0" in s for s in sentences)
    bounded = run_cli("explain", *inputs, "--summary").stdout.splitlines()[-1]
    assert len(bounded.split()) <= MOST_WORDS
    assert "144 goal facts such as" in bounded  # every goal fact, counted


def test_why_keeps_its_sentences_in_e_first_order() -> None:
    d_first = run_cli("explain", str(EXAMPLES / "door"), "--why", "--step", "0").stdout
    e_first = run_cli("explain", str(EXAMPLES / "door"), "--why", "--step", "0",
                      "--order", "e-first").stdout
    sentence = "Had the lab door already been open"
    assert sentence in d_first
    assert sentence in e_first
    assert e_first != d_first
