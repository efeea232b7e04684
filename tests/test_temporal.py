"""Temporal plans (design-temporal.md): the worked example's links exactly as section 5 lists
them, for both planners' plans; the JSON's schedule and snaps; DOT's start and end nodes;
and each refused feature named in one line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import aspexplain
from aspexplain import GOAL, INIT
from conftest import EXAMPLES, run_cli

DOOR = EXAMPLES / "door-temporal"
ARIES = "0.000: (open-door) [2.000]\n2.000: (move office lab) [5.000]\n5.000: (close-door) [2.000]\n"

# section 5: (kind, producer, producer snap, fact, consumer, consumer snap)
LINKS = {
    ("D", INIT, None, "(not (open))", 0, "start"),
    ("D", INIT, None, "(not (at lab))", 0, "start"),
    ("D", INIT, None, "(not (at lab))", 1, "start"),
    ("E", INIT, None, "(at office)", 1, "start"),
    ("E", INIT, None, "(connected office lab)", 1, "start"),
    ("E", 0, "end", "(open)", 1, "over all"),
    ("D", 0, "start", "(not (protected))", 2, "start"),
    ("E", 0, "end", "(open)", 2, "start"),
    ("E", 1, "end", "(at lab)", GOAL, None),
    ("E", 2, "end", "(protected)", GOAL, None),
}
CAUSAL = {
    (INIT, None, "(not (open))", 0, "start"),
    (INIT, None, "(at office)", 1, "start"),
    (INIT, None, "(connected office lab)", 1, "start"),
    (0, "end", "(open)", 1, "over all"),
    (0, "end", "(open)", 2, "start"),
    (1, "end", "(at lab)", GOAL, None),
    (2, "end", "(protected)", GOAL, None),
}


@pytest.mark.parametrize("plan", ["tamer", "aries"])
def test_the_temporal_door_has_exactly_the_links_of_section_5(plan: str) -> None:
    explanation = aspexplain.explain(DOOR / "domain.pddl", DOOR / "problem.pddl",
                                     DOOR / "plan" if plan == "tamer" else ARIES)
    got = {(link.kind, link.producer, link.producer_snap, link.fact, link.consumer,
            link.consumer_snap) for link in explanation.links}
    assert got == LINKS
    causal = {(link.producer, link.producer_snap, link.fact, link.consumer, link.consumer_snap)
              for link in explanation.causal_links}
    assert causal == CAUSAL
    assert {(d.fact, d.step) for d in explanation.demanders} == {
        ("(not (open))", 0), ("(not (at lab))", 0), ("(not (at lab))", 1),
        ("(not (protected))", 2)}
    assert explanation.superfluous_steps == ()


def test_json_has_the_schedule_and_each_links_snaps() -> None:
    result = run_cli("explain", str(DOOR), "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["plan"] == ["(open-door)", "(move office lab)", "(close-door)"]
    assert data["schedule"] == [{"step": 0, "start": "0", "end": "2"},
                                {"step": 1, "start": "2.01", "end": "7.01"},
                                {"step": 2, "start": "5.01", "end": "7.01"}]
    invariant = next(link for link in data["links"] if link["consumer_snap"] == "over all")
    assert invariant == {"type": "E", "producer": 0, "fact": "(open)", "consumer": 1,
                         "producer_snap": "end", "consumer_snap": "over all"}
    init = next(link for link in data["links"] if link["producer"] == "init")
    assert "producer_snap" not in init


def test_the_text_names_the_snaps_and_the_times() -> None:
    text = run_cli("explain", str(DOOR)).stdout
    assert "2 (close-door) 5.01\N{EN DASH}7.01\n" in text
    assert ("The end of opening the door results in the door being open, which must hold "
            "throughout moving from the office to the lab") in text
    assert ("The start of opening the door earlier results in the office not being protected, "
            "which requires closing the door.") in text


def test_dot_gives_each_step_a_start_and_an_end_node() -> None:
    dot = run_cli("explain", str(DOOR), "--format", "dot").stdout
    for step in range(3):
        assert f"  s{step}_start [" in dot and f"  s{step}_end [" in dot
    assert "s0_end -> s1_end" in dot and "(throughout)" in dot  # the invariant, at the end
    assert "s0_start -> s2_start [style=dashed" in dot  # the D-link from the start of step 0


def test_plan_explainer_format_refuses_a_temporal_plan() -> None:
    result = run_cli("explain", str(DOOR), "--format", "plan-explainer")
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr == ("aspexplain: --format plan-explainer: that format has no time, so "
                             "it cannot hold a temporal plan's links between snaps; use "
                             "--format json\n")


def test_times_in_a_plan_for_a_sequential_domain_are_ignored() -> None:
    coke = EXAMPLES / "coke"
    timed = "0.000: (Serve coke) [1.000]\n1.000: (RefillFridge coke) [1.000]\n"
    explanation = aspexplain.explain(coke / "domain.pddl", coke / "problem.pddl", timed)
    assert explanation.schedule == ()
    assert explanation == aspexplain.explain(coke / "domain.pddl", coke / "problem.pddl",
                                             coke / "plan")


TEMPORAL_DOMAIN = (DOOR / "domain.pddl").read_text()


def _domain_with(action: str) -> str:
    return TEMPORAL_DOMAIN.rstrip().removesuffix(")") + action + ")"


@pytest.mark.parametrize(("domain", "plan", "message"), [
    (_domain_with("(:durative-action knock :parameters () :duration (= ?duration 1) "
                  ":condition (and) :effect (at end (when (open) (protected))))"),
     "0: (knock) [1]", "conditional effects ('when') inside durative actions are not supported"),
    (_domain_with("(:durative-action knock :parameters () :duration (= ?duration 1) "
                  ":condition (and) :effect (at end (increase (noise) 1)))"),
     "0: (knock) [1]", "numeric fluents changed by effects ('increase') are not supported"),
    (_domain_with("(:durative-action knock :parameters () :duration (= ?duration 1) "
                  ":condition (and) :effect (increase (noise) (* #t 1)))"),
     "0: (knock) [1]", "continuous effects ('#t') are not supported"),
    (TEMPORAL_DOMAIN, "0: (open-door) [0]", "the duration 0 is not above 0"),
    (TEMPORAL_DOMAIN, "0: (open-door) [-2]", "the duration -2 is not above 0"),
    (TEMPORAL_DOMAIN, "0: (open-door)", "needs a duration"),
    (TEMPORAL_DOMAIN, "(open-door) [2]", "a temporal plan needs a time on every line"),
    (TEMPORAL_DOMAIN, "2.01: (move office lab) [5]\n0: (open-door) [2]",
     "steps are numbered in the order they start, so sort the plan by start time"),
])
def test_refused_temporal_input_is_named_in_one_line(tmp_path: Path, domain: str, plan: str,
                                                     message: str) -> None:
    (tmp_path / "domain.pddl").write_text(domain)
    (tmp_path / "plan").write_text(plan + "\n")
    result = run_cli("explain", str(tmp_path / "domain.pddl"), str(DOOR / "problem.pddl"),
                     str(tmp_path / "plan"))
    assert result.returncode == 2, result.stderr
    assert message in result.stderr
    assert result.stderr.count("\n") == 1, result.stderr
    assert "Traceback" not in result.stderr


def test_timed_initial_literals_are_refused(tmp_path: Path) -> None:
    problem = (DOOR / "problem.pddl").read_text().replace("(protected)", "(protected) "
                                                          "(at 10 (open))", 1)
    (tmp_path / "problem.pddl").write_text(problem)
    result = run_cli("validate", str(DOOR / "domain.pddl"), str(tmp_path / "problem.pddl"),
                     str(DOOR / "plan"))
    assert result.returncode == 2
    assert "timed initial literals ('(at TIME FACT)' in :init) are not supported" in result.stderr


def test_asp_readme_temporal_commands_give_the_python_links(tmp_path: Path) -> None:
    """asp/README.md's clingo commands for the temporal door: the demanders, the links
    between happenings (mapped to snaps here, as the front-end does), the witness and the
    smallest subset, as the Python front-end has them."""
    import os
    import shutil
    import subprocess
    import sys

    readme = (EXAMPLES.parent / "asp" / "README.md").read_text()
    block = next(part.split("```", 1)[0] for part in readme.split("```sh\n")[1:]
                 if "door-temporal" in part.split("```", 1)[0])
    shutil.copytree(EXAMPLES.parent / "asp", tmp_path / "asp")
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    outputs = []
    for command in block.strip().splitlines():
        result = subprocess.run(["bash", "-c", f"set -o pipefail; {command}"], cwd=tmp_path,
                                env=env, capture_output=True, text=True, check=False)
        assert result.returncode == 0, (command, result.stderr)
        outputs.append(result.stdout)
    demanders = _atoms((tmp_path / "door-temporal-demanders.lp").read_text())
    assert sorted(demanders) == sorted([
        'demander(neg("(at lab)"),0).', 'demander(neg("(open)"),0).',
        'demander(neg("(at lab)"),1).', 'demander(neg("(protected)"),2).'])
    snaps = {0: (0, "start"), 1: (0, "end"), 2: (1, "start"), 3: (2, "start"), 4: (1, "end"),
             5: (2, "end")}  # the happenings of section 5
    consumers = {"start": "start", "end": "end", "all": "over all"}
    got = set()
    for atom in _atoms(outputs[2]):
        name, rest = atom.rstrip(".").split("(", 1)
        producer, rest = rest.split(",", 1)
        fact, consumer = rest.rsplit(",c(", 1) if ",c(" in rest else rest.rsplit(",", 1)
        step, snap = (INIT, None) if producer == "init" else snaps[int(producer)]
        text = fact[5:-2] if fact.startswith("pos(") else f"(not {fact[5:-2]})"
        if consumer.startswith("goal"):
            target, target_snap = GOAL, None
        elif name == "d_link":
            target, target_snap = int(consumer.rstrip(")")), "start"
        else:
            number, kind = consumer.rstrip(")").split(",")
            target, target_snap = int(number), consumers[kind]
        got.add((name, step, snap, text, target, target_snap))
    assert {g[1:] for g in got if g[0] != "causal_link"} == {
        (producer, snap, fact, consumer, consumer_snap)
        for _, producer, snap, fact, consumer, consumer_snap in LINKS}
    assert {g[1:] for g in got if g[0] == "causal_link"} == CAUSAL
    assert _atoms(outputs[3]) == ['negate(neg("(protected)"),2).']
    assert _atoms(outputs[4]) == ["in(0).", "in(1).", "in(2)."]


def _atoms(text: str) -> list[str]:
    """The atoms clingo printed as facts on one line (strings may hold spaces)."""
    import re

    return re.findall(r'\w+\((?:"[^"]*"|[^()"]|\((?:"[^"]*"|[^()"])*\))*\)\.', text)


def test_conditional_effects_beside_durative_actions_are_refused(tmp_path: Path) -> None:
    domain = _domain_with("(:action knock :parameters () :precondition (and) "
                          ":effect (when (open) (protected)))")
    (tmp_path / "domain.pddl").write_text(domain)
    result = run_cli("validate", str(tmp_path / "domain.pddl"), str(DOOR / "problem.pddl"),
                     str(DOOR / "plan"))
    assert result.returncode == 2
    assert ("action 'knock': conditional effects ('when') in a domain with durative actions "
            "are not supported") in result.stderr


def test_e_first_order_keeps_the_snaps() -> None:
    text = run_cli("explain", str(DOOR), "--step", "2", "--order", "e-first").stdout
    assert text == ("2 (close-door) 5.01\N{EN DASH}7.01\nThe end of closing the door results in "
                    "the office being protected, which fulfills the goal. The start of opening "
                    "the door earlier results in the office not being protected, which requires "
                    "closing the door.\n")
