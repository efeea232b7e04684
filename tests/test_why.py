"""`explain --why`, `why` and `minimize` on the paper's examples and the published door:
goldens for what people read, and the properties behind them."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from aspexplain.api import explain_task
from aspexplain.decide.minimize import minimize_task
from aspexplain.task.sources import load
from aspexplain.words.chains import goal_facts_served
from conftest import DATA, EXAMPLES, REPO, Triple, corpus_triples, needs_corpus, run_cli
from reference import Reference
from test_differential import RandomPlan, random_plans
from test_examples import RUNS

PUBLISHED_DOOR = DATA / "door-as-published"
# (folder, problem file, golden prefix) for every golden run of this file
WHY_RUNS = {run: (EXAMPLES / folder, problem, expected)
            for run, (folder, problem, expected) in RUNS.items()}
WHY_RUNS["door-as-published"] = (PUBLISHED_DOOR, "problem.pddl", "expected")
MINIMIZE_MAX_STEPS = 30  # the corpus plans minimized by the tests (longer: the benchmark's)


def inputs(run: str) -> list[str]:
    """The run's DOMAIN PROBLEM PLAN, relative to the repository, as a user types them."""
    folder, problem, _ = WHY_RUNS[run]
    return [str((folder / name).relative_to(REPO)) for name in ("domain.pddl", problem, "plan")]


def golden(run: str, kind: str) -> Path:
    folder, _, expected = WHY_RUNS[run]
    return folder / f"{expected}-{kind}"


def steps_transcript(run: str) -> str | None:
    """`aspexplain why` on every step of the run, each output after its command line."""
    parts = []
    steps = len(load(*(REPO / name for name in inputs(run))).task.steps)
    for step in range(steps):
        result = run_cli("why", *inputs(run), str(step))
        if result.returncode != 0:
            return None
        parts.append(f"$ aspexplain why {' '.join(inputs(run))} {step}\n{result.stdout}")
    return "\n".join(parts)


def golden_outputs(run: str) -> dict[str, str | None]:
    """Each golden file of the run and what it must hold (None: the command failed)."""
    def stdout(*args: str) -> str | None:
        result = run_cli(*args)
        return result.stdout if result.returncode == 0 else None

    return {
        "why.txt": stdout("explain", *inputs(run), "--why"),
        "why.json": stdout("explain", *inputs(run), "--why", "--format", "json"),
        "steps.txt": steps_transcript(run),
        "minimize.txt": stdout("minimize", *inputs(run)),
    }


@pytest.mark.parametrize("run", sorted(WHY_RUNS))
def test_why_and_minimize_match_goldens(run: str) -> None:
    for kind, output in golden_outputs(run).items():
        assert output is not None, kind
        assert output == golden(run, kind).read_text(), kind


def test_step_text_names_the_step() -> None:
    by_number = run_cli("why", "examples/coke", "1")
    by_text = run_cli("why", "examples/coke", "( refillfridge  COKE )")
    assert by_number.returncode == by_text.returncode == 0
    assert by_text.stdout == by_number.stdout


@pytest.mark.parametrize(("args", "message"), [
    (["examples/coke", "2"], "step 2: the plan's steps are 0 to 1"),
    (["examples/coke", "(Serve pepsi)"],
     "step '(Serve pepsi)' is neither a step number nor a step of the plan"),
    (["examples/coke/domain.pddl", "examples/coke/problem.pddl",
      "(Serve coke);(RefillFridge coke);(Serve coke);(RefillFridge coke)", "(Serve coke)"],
     "step '(Serve coke)' is steps 0, 2 of the plan: give its number"),
])
def test_a_step_that_names_no_single_step_is_one_line(args: list[str], message: str) -> None:
    result = run_cli("why", *args)
    assert result.returncode == 2
    assert result.stderr == f"aspexplain: {message}\n"
    assert result.stdout == ""


def test_why_without_a_step_is_a_usage_error() -> None:
    result = run_cli("why", "examples/coke")
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1
    assert ("expected DOMAIN PROBLEM PLAN STEP, DOMAIN PROBLEM STEP or FOLDER STEP"
            in result.stderr)


def test_why_json_of_refill() -> None:
    result = run_cli("why", "examples/coke", "1", "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["d_links"] == [{
        "producer": 0, "fact": "(not (inFridge coke))", "witness": [],
        "counterfactual": "Had there still been coke in the fridge, no further step would "
                          "have been needed."}]
    assert data["e_links_in"] == []
    assert data["e_links_out"] == [{"fact": "(inFridge coke)", "consumer": "goal"}]
    assert data["superfluous"] is False
    assert data["plan_without"] is None
    assert data["goal_facts_served"] == ["(inFridge coke)"]


def test_what_breaks_is_what_validate_says() -> None:
    """Removing step 0 of the door alone: validate's message for that plan, with the step
    numbered as in the whole plan (step 1), not as in the shorter one (step 0)."""
    why = json.loads(run_cli("why", "examples/door", "0", "--format", "json").stdout)
    assert why["without_alone"] == "step 1 (MoveOfficeLab) is not applicable: unsatisfied (labOpen)"
    validate = run_cli("validate", "examples/door/domain.pddl", "examples/door/problem.pddl",
                       "(MoveOfficeLab);(AskHumanToCloseLabDoor)")
    assert validate.returncode == 1
    assert validate.stderr == ("aspexplain: <plan>:1: step 0 (MoveOfficeLab) is not applicable: "
                               "unsatisfied (labOpen)\n")
    goal = json.loads(run_cli("why", "examples/door", "2", "--format", "json").stdout)
    validate = run_cli("validate", "examples/door/domain.pddl", "examples/door/problem.pddl",
                       "(AskHumanToOpenLabDoor);(MoveOfficeLab)")
    assert validate.stderr == f"aspexplain: <plan>: {goal['without_alone']}\n"


@pytest.mark.parametrize("run", sorted(WHY_RUNS))
def test_why_lists_the_goal_facts_the_chains_serve(run: str) -> None:
    task = load(*(REPO / name for name in inputs(run))).task
    served = goal_facts_served(explain_task(task))
    for step in range(len(task.steps)):
        data = json.loads(run_cli("why", *inputs(run), str(step), "--format", "json").stdout)
        assert data["goal_facts_served"] == sorted(served[step])


def test_a_superfluous_step_comes_with_a_plan_without_it() -> None:
    data = json.loads(run_cli("why", str(PUBLISHED_DOOR), "0", "--format", "json").stdout)
    assert data["superfluous"] is True
    assert data["plan_without"] == ["(MoveOfficeLab)"]
    assert data["without_alone"] is None


def test_minimize_removes_open_and_close_from_the_published_door() -> None:
    result = run_cli("minimize", str(PUBLISHED_DOOR), "--format", "json")
    assert result.returncode == 0
    data = json.loads(result.stdout)
    assert data["minimized"] == ["(MoveOfficeLab)"]
    assert data["removed"] == [{"step": 0, "action": "(AskHumanToOpenLabDoor)"},
                               {"step": 2, "action": "(AskHumanToCloseLabDoor)"}]
    assert data["optimal"] is True
    assert result.stderr == ("aspexplain: removed 2 of 3 steps: 0 (AskHumanToOpenLabDoor), "
                             "2 (AskHumanToCloseLabDoor)\n")


def _minimized_has_no_superfluous_step(domain: Path, problem: Path, plan: Path,
                                       tmp_path: Path) -> None:
    result = run_cli("minimize", str(domain), str(problem), str(plan))
    assert result.returncode == 0, result.stderr
    minimized = tmp_path / "minimized.plan"
    minimized.write_text(result.stdout)
    explained = run_cli("explain", str(domain), str(problem), str(minimized))
    assert explained.returncode == 0, explained.stderr
    assert "superfluous" not in explained.stderr
    assert explain_task(load(domain, problem, minimized).task).superfluous_steps == ()


@pytest.mark.parametrize("run", sorted(WHY_RUNS))
def test_a_minimized_example_has_no_superfluous_step(run: str, tmp_path: Path) -> None:
    domain, problem, plan = (REPO / name for name in inputs(run))
    _minimized_has_no_superfluous_step(domain, problem, plan, tmp_path)


@needs_corpus()
@pytest.mark.parametrize("triple", [t for t in corpus_triples()
                                    if t.length <= MINIMIZE_MAX_STEPS], ids=lambda t: t.name)
def test_a_minimized_corpus_plan_has_no_superfluous_step(triple: Triple, tmp_path: Path) -> None:
    _minimized_has_no_superfluous_step(triple.domain, triple.problem, triple.plan, tmp_path)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_minimize_finds_the_shortest_valid_subsequence(example: RandomPlan) -> None:
    task = load(example.domain, example.problem, example.plan).task
    minimized = minimize_task(task)
    reference = Reference(task)
    assert minimized.optimal
    assert reference.runs_to_goal(task.init, minimized.kept)
    assert len(minimized.kept) == reference.fewest_steps(task.init, 0)
    assert set(minimized.removed) <= reference.superfluous_steps()


def test_cli_page_why_session_is_what_why_prints() -> None:
    page = (REPO / "docs" / "cli.md").read_text()
    shown = page.split("```\n$ aspexplain why examples/door 0\n", 1)[1].split("```", 1)[0]
    result = run_cli("why", "examples/door", "0")
    assert result.returncode == 0
    assert result.stdout == shown


def test_a_gerund_phrase_reads_as_a_counterfactual() -> None:
    from aspexplain.words.counterfactual import condition

    assert condition("the robot holding the cup", True) == "the robot already been holding the cup"
    assert condition("the robot not holding the cup", False) == "the robot not been holding the cup"
    assert condition("the robot holding the ring", False) == \
        "the robot still been holding the ring"
    assert condition("a ring", True) == "a ring already held"  # no verb: the plain fallback


def test_a_default_phrase_reads_as_a_counterfactual_with_a_subject_and_a_verb() -> None:
    """Issue 23: the default wording's phrases without a subject are the robot's, and
    "having" before a noun needs its verb."""
    from aspexplain.words.counterfactual import condition

    assert condition("carrying ball2 right", True) == "the robot already been carrying ball2 right"
    assert condition("not lifting hoist0 crate1", False) == \
        "the robot not been lifting hoist0 crate1"
    assert condition("Phenomenon4 having image thermograph0", True) == \
        "Phenomenon4 already had image thermograph0"
    assert condition("has block", False) == "the robot still had block"
    assert condition("having served coffee", True) == "the robot already served coffee"


def test_a_long_witness_is_said_by_its_first_three_actions() -> None:
    from aspexplain.task.sources import load
    from aspexplain.words.counterfactual import witness_phrase
    from aspexplain.words.lexicon import Lexicon

    matrix = DATA / "option-matrix"
    task = load(matrix / "domain.pddl", matrix / "problem.pddl", matrix / "plan").task
    assert witness_phrase(task, Lexicon(), 0, [1, 2, 3, 4, 5, 6]) == (
        "moving a b, dropping ball1 b, moving b a and three more steps")
