"""The paper's examples give exactly the links of design.md section 4 (and the drinks of its
Sect. IV-B.2), and their goldens: step by step, and summarized; so does the lamp of design-adl.md
section 5, and the tidy robot (ADL) has its goldens too."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import aspexplain
from aspexplain import GOAL, INIT
from conftest import DATA, EXAMPLES, run_cli

# (example folder, problem file, golden name without suffix) for every golden run
RUNS = {
    "coke": ("coke", "problem.pddl", "expected"),
    "proxemics": ("proxemics", "problem.pddl", "expected"),
    "chair-hallway": ("chair", "hallway.pddl", "expected-hallway"),
    "chair-out-of-office": ("chair", "out-of-office.pddl", "expected-out-of-office"),
    "door": ("door", "problem.pddl", "expected"),
    "drinks": ("drinks", "problem.pddl", "expected"),
    "lamp": ("lamp", "problem.pddl", "expected"),
    "tidy": ("tidy", "problem.pddl", "expected"),
    "door-temporal": ("door-temporal", "problem.pddl", "expected"),
}

# design.md section 4, written out with this project's argument names
LINKS = {
    "coke": {
        ("E", INIT, "(inFridge coke)", 0),
        ("D", INIT, "(not (served coke))", 0),
        ("E", 0, "(served coke)", GOAL),
        ("D", 0, "(not (inFridge coke))", 1),
        ("E", 1, "(inFridge coke)", GOAL),
    },
    "proxemics": {
        ("D", INIT, "(not (atGoalPose))", 0),
        ("E", 0, "(atGoalPose)", GOAL),
        ("D", 0, "(violation)", 1),
        ("E", 1, "(not (violation))", GOAL),
    },
    "chair-hallway": {
        ("E", INIT, "(chairInOffice)", 0),
        ("D", INIT, "(not (chairInHallway))", 0),
        ("E", 0, "(chairInHallway)", GOAL),
    },
    "chair-out-of-office": {
        ("D", INIT, "(chairInOffice)", 0),
        ("E", 0, "(not (chairInOffice))", GOAL),
    },
    "door": {
        ("D", INIT, "(not (inLab))", 0),
        ("D", INIT, "(not (labOpen))", 0),
        ("D", INIT, "(not (inLab))", 1),
        ("E", INIT, "(inOffice)", 1),
        ("E", 0, "(labOpen)", 1),
        ("E", 1, "(inLab)", GOAL),
        ("D", 0, "(not (soundProtected))", 2),
        ("E", 2, "(soundProtected)", GOAL),
    },
    # overdetermination (the paper's Sect. IV-B.2): both steps produce servedDrink
    "drinks": {
        ("D", INIT, "(not (servedCoffee))", 0),
        ("D", INIT, "(not (servedWater))", 1),
        ("E", 0, "(servedCoffee)", GOAL),
        ("E", 0, "(servedDrink)", GOAL),
        ("E", 1, "(servedDrink)", GOAL),
        ("E", 1, "(servedWater)", GOAL),
    },
    # design-adl.md section 5: a conditional effect's condition is used, and demands
    "lamp": {
        ("D", INIT, "(not (on))", 0),
        ("D", INIT, "(not (read-done))", 0),
        ("D", INIT, "(not (read-done))", 1),
        ("E", 0, "(on)", 1),
        ("E", 1, "(read-done)", GOAL),
    },
}


def _explain(run: str) -> aspexplain.Explanation:
    folder, problem, _ = RUNS[run]
    return aspexplain.explain(EXAMPLES / folder / "domain.pddl", EXAMPLES / folder / problem,
                              EXAMPLES / folder / "plan")


@pytest.mark.parametrize("run", sorted(LINKS))
def test_links_are_those_of_the_design(run: str) -> None:
    explanation = _explain(run)
    got = {(link.kind, link.producer, link.fact, link.consumer) for link in explanation.links}
    assert got == LINKS[run]
    assert explanation.superfluous_steps == ()


def golden_args(run: str) -> list[str]:
    folder, problem, _ = RUNS[run]
    path = EXAMPLES / folder
    return ["explain", str(path / "domain.pddl"), str(path / problem), str(path / "plan")]


@pytest.mark.parametrize("run", sorted(RUNS))
@pytest.mark.parametrize("suffix", [".json", ".txt"])
def test_output_matches_golden(run: str, suffix: str) -> None:
    folder, _, expected = RUNS[run]
    result = run_cli(*golden_args(run), *(["--format", "json"] if suffix == ".json" else []))
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    golden = (EXAMPLES / folder / f"{expected}{suffix}").read_text()
    if suffix == ".json":
        assert json.loads(result.stdout) == json.loads(golden)
    assert result.stdout == golden


def test_same_action_is_enabled_or_required_by_the_goal() -> None:
    """The paper's point with the chair: one action, two goals, two different roles."""
    hallway = {(link.kind, link.fact) for link in _explain("chair-hallway").links}
    out = {(link.kind, link.fact) for link in _explain("chair-out-of-office").links}
    assert ("E", "(chairInOffice)") in hallway
    assert ("D", "(chairInOffice)") in out


def test_door_as_published_reports_open_and_close_superfluous() -> None:
    folder = DATA / "door-as-published"
    explanation = aspexplain.explain(folder / "domain.pddl", folder / "problem.pddl",
                                     folder / "plan")
    assert explanation.superfluous_steps == (0, 2)
    result = run_cli("explain", str(folder))
    assert result.returncode == 0
    assert result.stderr == (
        "aspexplain: warning: 2 superfluous step(s), each left out by some valid subsequence of "
        "the plan, so their links may not read as intended: 0 (AskHumanToOpenLabDoor), "
        "2 (AskHumanToCloseLabDoor)\n")


def test_causal_links_of_coke_are_the_standard_approach() -> None:
    causal = {(c.producer, c.fact, c.consumer) for c in _explain("coke").causal_links}
    assert causal == {
        (INIT, "(inFridge coke)", 0),
        (0, "(not (inFridge coke))", 1),
        (0, "(served coke)", GOAL),
        (1, "(inFridge coke)", GOAL),
    }


def test_demanders_of_proxemics_need_not_be_preconditions() -> None:
    demanders = {(d.fact, d.step) for d in _explain("proxemics").demanders}
    assert ("(violation)", 1) in demanders


def summary_golden(run: str) -> tuple[list[str], Path]:
    """The arguments of a summary run and its golden file."""
    folder, _, expected = RUNS[run]
    return [*golden_args(run), "--summary"], EXAMPLES / folder / f"{expected}-summary.txt"


@pytest.mark.parametrize("run", sorted(RUNS))
def test_summary_matches_golden(run: str) -> None:
    args, golden = summary_golden(run)
    result = run_cli(*args)
    assert result.returncode == 0, result.stderr
    assert result.stdout == golden.read_text()


def test_drinks_say_overdetermination_as_a_fact_and_keep_one_link_per_producer() -> None:
    """The paper's (8), in both producers' paragraphs; JSON keeps both links apart."""
    explanation = _explain("drinks")
    both = ("Both serving coffee and serving water result in having served a drink, which "
            "fulfills the goal.")
    assert [both in entry.text for entry in explanation.explanations] == [True, True]
    drink = [link.producer for link in explanation.links if link.fact == "(servedDrink)"]
    assert drink == [0, 1]
    sentence = next(s for s in explanation.explanations[0].sentences if s.text == both)
    assert [group["producers"] for group in sentence.to_json()["links"]] == [[0, 1]]


def test_coke_summary_makes_no_transitive_claim() -> None:
    """The paper's false inference (10), "serving coke achieves there being coke in the
    fridge", is what chaining causal links gives; the summary follows E-links only."""
    result = run_cli(*summary_golden("coke")[0])
    assert result.returncode == 0, result.stderr
    claims = [s for s in result.stdout.split(". ") if "there being coke in the fridge" in s]
    assert claims == ["Refilling the fridge leads to there being coke in the fridge"]
    assert "Serving coke achieves" not in result.stdout
    assert "Refilling the fridge repairs what serving coke did" in result.stdout
