"""The ASP planner and the contrastive questions (issue 25): `aspexplain plan`, explaining
without a plan, `aspexplain whynot`, and `aspexplain.plan`/`aspexplain.whynot`.

The planner's plans are checked by the validator and against breadth-first search over the
small state spaces of random problems (the same verdict and contrast length for whynot), and
with action costs against uniform-cost search (tests/reference.py has both); the door's three
answers to "why not B instead?", a gripper plan and a domain with costs have goldens."""

from __future__ import annotations

import json
import re
import shutil
from collections import Counter
from decimal import Decimal
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import aspexplain
from aspexplain.planning.contrast import NO_PLAN, NOT_APPLICABLE, PLAN
from aspexplain.task.model import Step, Task
from aspexplain.task.sources import load
from conftest import CORPUS, EXAMPLES, REPO, run_cli, run_commands_in
from reference import cheapest_plan_cost, shortest_plan_length, step_cost
from test_differential import RandomPlan, random_plans

DOOR = EXAMPLES / "door"
GRIPPER = CORPUS / "gripper"
# the door's contrastive goldens: (golden name, arguments after `whynot examples/door`)
WHYNOT_RUNS = {
    "not-applicable": ["0", "--instead", "(MoveOfficeLab)"],
    "no-plan": ["0", "--instead", "(AskHumanToCloseLabDoor)", "--max-steps", "3"],
    "plan": ["0", "--instead", "(AskHumanToCloseLabDoor)"],
}


def whynot_golden(name: str, suffix: str = ".txt") -> Path:
    return DOOR / f"expected-whynot-{name}{suffix}"


def whynot_args(name: str) -> list[str]:
    return ["whynot", "examples/door", *WHYNOT_RUNS[name]]


GRIPPER_GOLDEN = REPO / "tests" / "data" / "plan-gripper-p01.txt"
# whynot on gripper p01's corpus plan: (golden name, arguments after the three files)
GRIPPER_WHYNOT = {
    "plan": ["0", "--instead", "(move rooma roomb)"],
    "not-applicable": ["0", "--instead", "(drop ball1 roomb left)"],
}


def gripper_whynot_golden(name: str) -> Path:
    return REPO / "tests" / "data" / f"whynot-gripper-p01-{name}.txt"


def gripper_whynot_args(name: str) -> list[str]:
    return ["whynot", str(GRIPPER / "domain.pddl"), str(GRIPPER / "p01.pddl"),
            str(GRIPPER / "p01.plan"), *GRIPPER_WHYNOT[name]]


def gripper_args() -> list[str]:
    return ["plan", str(GRIPPER / "domain.pddl"), str(GRIPPER / "p01.pddl")]


# a domain with action costs whose cheapest plan (4 steps, cost 7) is longer than its
# shortest (2 steps, cost 11): its plan file, and whynot's answers, have goldens
COSTS = REPO / "tests" / "data" / "plan-costs"
COSTS_RUNS = {
    "plan": ["plan", "tests/data/plan-costs"],
    "whynot-instead": ["whynot", "tests/data/plan-costs", "0", "--instead",
                       "(drive home harbour)"],
    "whynot-without": ["whynot", "tests/data/plan-costs", "--without", "(drive home depot)"],
}


def costs_golden(name: str, suffix: str = ".txt") -> Path:
    return COSTS / f"expected-{name}{suffix}"


def costs_args(name: str) -> list[str]:
    return COSTS_RUNS[name]


# -- plan ------------------------------------------------------------------------------------

@pytest.mark.parametrize(("example", "steps"), [("coke", 2), ("door", 3), ("lamp", 2),
                                                 ("tidy", 8), ("drinks", 2)])
def test_plan_prints_a_valid_plan_of_the_fewest_steps(example: str, steps: int,
                                                      tmp_path: Path) -> None:
    folder = EXAMPLES / example
    result = run_cli("plan", str(folder / "domain.pddl"), str(folder / "problem.pddl"))
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[-2:] == ["; the fewest steps, found by aspexplain's ASP planner (asp/plan.lp)",
                          f"; cost = {steps} (unit cost)"]
    assert len(lines) == steps + 2
    plan = tmp_path / "plan"
    plan.write_text(result.stdout)
    checked = run_cli("validate", str(folder / "domain.pddl"), str(folder / "problem.pddl"),
                      str(plan))
    assert checked.stdout == "valid\n", checked.stderr
    assert "the fewest" in result.stderr


@pytest.mark.parametrize("metric", ["maximize (total-cost)", "minimize (total-time)"])
def test_a_metric_the_planner_does_not_optimize_is_said_in_one_warning(metric: str,
                                                                       tmp_path: Path) -> None:
    """Never planned for silently: the shortest plan (2 steps, dearer than the cheapest),
    with one warning line naming the metric and its place, by plan and by whynot; explain,
    given the plan, does not plan and says nothing of it."""
    (tmp_path / "domain.pddl").write_text((COSTS / "domain.pddl").read_text())
    problem = (COSTS / "problem.pddl").read_text()
    assert "(:metric minimize (total-cost))" in problem
    (tmp_path / "problem.pddl").write_text(problem.replace("minimize (total-cost)", metric))
    line = problem[:problem.index("(:metric")].count("\n") + 1
    column = problem.index("(:metric") - problem.rfind("\n", 0, problem.index("(:metric"))
    warning = (f"aspexplain: warning: {tmp_path / 'problem.pddl'}:{line}:{column}: (:metric "
               f"{metric}): only (:metric minimize (total-cost)) is planned for; this plans "
               "for the fewest steps\n")
    result = run_cli("plan", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert result.stdout.endswith("; cost = 2 (unit cost)\n")
    assert result.stderr.startswith(warning)
    (tmp_path / "plan").write_text(result.stdout)
    whynot = run_cli("whynot", str(tmp_path), "--skip", "0")
    assert whynot.returncode == 0, whynot.stderr
    assert whynot.stderr == warning
    explained = run_cli("explain", str(tmp_path))
    assert explained.returncode == 0, explained.stderr
    assert "metric" not in explained.stderr


def test_plan_of_a_folder_ignores_its_plan_and_is_the_same() -> None:
    by_folder = run_cli("plan", "examples/door")
    by_files = run_cli("plan", "examples/door/domain.pddl", "examples/door/problem.pddl")
    assert by_folder.stdout == by_files.stdout
    assert by_folder.returncode == 0


def test_plan_within_too_few_steps_says_the_bound_and_exits_1() -> None:
    result = run_cli("plan", "examples/door", "--max-steps", "2")
    assert (result.returncode, result.stdout) == (1, "")
    assert result.stderr == ("aspexplain: no plan of at most 2 steps exists (--max-steps "
                             "raises the bound)\n")


def test_plan_of_an_unreachable_goal_says_so(tmp_path: Path) -> None:
    (tmp_path / "domain.pddl").write_text(
        "(define (domain d) (:requirements :strips) (:predicates (p) (q)) (:action a :parameters () :precondition (p)"
        " :effect (q)))")
    (tmp_path / "problem.pddl").write_text(
        "(define (problem x) (:domain d) (:init) (:goal (q)))")
    result = run_cli("plan", str(tmp_path))
    assert result.returncode == 1
    assert "no plan exists: the goal needs (q)" in result.stderr
    assert result.stderr.count("\n") == 1


def test_plan_json_says_what_was_proved() -> None:
    result = run_cli("plan", "examples/coke", "--format", "json")
    data = json.loads(result.stdout)
    assert data["plan"] == ["(Serve coke)", "(RefillFridge coke)"]
    assert (data["status"], data["optimal"], data["cost"]) == ("found", True, 2)


def test_plan_is_byte_identical_run_to_run() -> None:
    runs = {run_cli("plan", "examples/tidy").stdout for _ in range(2)}
    assert len(runs) == 1


def test_plan_with_a_time_limit_too_short_exits_3() -> None:
    result = run_cli("plan", "examples/tidy", "--timeout", "1e-9")
    assert result.returncode == 3
    assert "time limit" in result.stderr


@pytest.mark.skipif(not (GRIPPER / "p01.pddl").is_file(), reason=f"no corpus at {CORPUS}")
def test_gripper_plan_matches_golden() -> None:
    result = run_cli(*gripper_args())
    assert result.returncode == 0, result.stderr
    assert result.stdout == GRIPPER_GOLDEN.read_text()


@pytest.mark.skipif(not (GRIPPER / "p01.pddl").is_file(), reason=f"no corpus at {CORPUS}")
@pytest.mark.parametrize("name", sorted(GRIPPER_WHYNOT))
def test_gripper_whynot_matches_golden(name: str) -> None:
    result = run_cli(*gripper_whynot_args(name))
    assert result.returncode == 0, result.stderr
    assert result.stdout == gripper_whynot_golden(name).read_text()


# -- explaining without a plan ----------------------------------------------------------------

def test_explain_coke_without_a_plan_plans_and_gives_the_examples_links() -> None:
    """issue 25's "done when": the planned plan has the links of examples/coke's."""
    planned = run_cli("explain", "examples/coke/domain.pddl", "examples/coke/problem.pddl",
                      "--format", "json")
    given_plan = run_cli("explain", "examples/coke", "--format", "json")
    assert planned.returncode == 0, planned.stderr
    assert json.loads(planned.stdout)["links"] == json.loads(given_plan.stdout)["links"]
    assert planned.stderr == ("aspexplain: no plan given: planned one of 2 step(s), the "
                              "fewest (asp/plan.lp), and explaining it\n")


def test_a_folder_without_a_plan_file_is_planned_for(tmp_path: Path) -> None:
    for name in ("domain.pddl", "problem.pddl", "lexicon.toml"):
        (tmp_path / name).write_text((DOOR / name).read_text())
    result = run_cli("explain", str(tmp_path))
    assert result.returncode == 0, result.stderr
    assert result.stdout == (DOOR / "expected.txt").read_text()
    why = run_cli("why", str(tmp_path / "domain.pddl"), str(tmp_path / "problem.pddl"), "0")
    assert why.stdout == run_cli("why", "examples/door", "0").stdout
    report = run_cli("report", str(tmp_path))
    assert report.returncode == 0 and report.stdout.startswith("<!DOCTYPE html>")


def test_the_api_explains_without_a_plan() -> None:
    explanation = aspexplain.explain(DOOR / "domain.pddl", DOOR / "problem.pddl")
    assert explanation.plan == ("(AskHumanToOpenLabDoor)", "(MoveOfficeLab)",
                                "(AskHumanToCloseLabDoor)")


# -- whynot -----------------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(WHYNOT_RUNS))
def test_whynot_door_matches_golden(name: str) -> None:
    text = run_cli(*whynot_args(name))
    assert text.returncode == 0, text.stderr
    assert text.stdout == whynot_golden(name).read_text()
    data = run_cli(*whynot_args(name), "--format", "json")
    assert json.loads(data.stdout) == json.loads(whynot_golden(name, ".json").read_text())


def test_whynot_door_moving_first_is_not_applicable_as_it_was_initially() -> None:
    answer = aspexplain.whynot(DOOR / "domain.pddl", DOOR / "problem.pddl", DOOR / "plan", 0,
                               instead="(MoveOfficeLab)")
    assert answer.verdict == NOT_APPLICABLE
    assert [(u.fact, u.made_by) for u in answer.contrast.unmet] == [("(labOpen)", "init")]
    assert "the lab door being closed holds initially" in answer.text


def test_whynot_names_the_step_that_made_a_precondition_false() -> None:
    # after step 1 (moving), asking to open the door: fine; moving again at step 2: the
    # robot left the office at step 1
    answer = aspexplain.whynot(DOOR / "domain.pddl", DOOR / "problem.pddl", DOOR / "plan", 2,
                               instead="(MoveOfficeLab)")
    assert [(u.fact, u.made_by) for u in answer.contrast.unmet] == [("(inOffice)", 1)]
    assert "moving from the office to the lab (step 1) results in not being in the office" \
        in answer.text


def test_whynot_without_and_skip() -> None:
    without = run_cli("whynot", "examples/door", "--without", "(AskHumanToOpenLabDoor)")
    assert without.returncode == 0, without.stderr
    assert "no plan of any length reaches the goal" in without.stdout
    assert "being in the lab" in without.stdout
    skip = aspexplain.whynot(DOOR / "domain.pddl", DOOR / "problem.pddl", DOOR / "plan", 2,
                             skip=True)
    assert skip.verdict == "invalid"
    assert skip.contrast.message == "the goal is not reached after 2 step(s): unmet " \
                                    "(soundProtected)"


def test_whynot_refuses_bad_questions_in_one_line() -> None:
    for args, words in [(["0", "--instead", "(Fly)"], "unknown action 'Fly'"),
                        (["0", "--instead", "(AskHumanToOpenLabDoor)"], "already is"),
                        (["9", "--instead", "(MoveOfficeLab)"], "steps are 0 to 2"),
                        (["--instead", "(MoveOfficeLab)"], "expected DOMAIN PROBLEM PLAN STEP")]:
        result = run_cli("whynot", "examples/door", *args)
        assert result.returncode == 2, (args, result)
        assert words in result.stderr and result.stderr.count("\n") == 1, result.stderr
        assert "Traceback" not in result.stderr


TEMPORAL_DOOR = EXAMPLES / "door-temporal"


@pytest.mark.parametrize(("call", "then"), [
    (lambda d, p, plan: aspexplain.plan(d, p), "aspexplain plans sequential domains only"),
    (lambda d, p, plan: aspexplain.explain(d, p), "give a plan"),
    (lambda d, p, plan: aspexplain.whynot(d, p, plan, 0, instead="(close-door)"),
     "whynot plans its contrast"),
    (lambda d, p, plan: aspexplain.whynot(d, p, plan, 0, skip=True), "whynot plans its contrast"),
])
def test_planning_a_temporal_domain_is_refused_at_its_first_durative_action(call, then) -> None:
    """The planner is sequential: durative actions are refused in one line naming the first,
    in the API as on the command line (tests/bad/*-temporal-*), while the temporal plan given
    to explain is still explained (tests/test_temporal.py)."""
    files = [TEMPORAL_DOOR / name for name in ("domain.pddl", "problem.pddl", "plan")]
    with pytest.raises(aspexplain.AspexplainError) as refused:
        call(*files)
    assert refused.value.exit_code == 2
    message = str(refused.value)
    assert message.startswith(f"{files[0]}:8:21: durative action 'open-door': planning "
                              "temporal domains is not supported; "), message
    assert then in message and "\n" not in message
    assert aspexplain.explain(*files).schedule  # given its plan, the domain is explained


# -- against breadth-first search ---------------------------------------------------------------

def _all_actions(domain: str, problem: str) -> Task:
    """Every action of a random domain (all have no parameters) as the steps of a task."""
    names = sorted({part.split()[0] for part in domain.split("(:action ")[1:]})
    return load(domain, problem, ";".join(f"({n})" for n in names)).task


def test_planner_and_whynot_agree_with_breadth_first_search() -> None:
    """200 random problems of at least two actions (so that there is another action to ask
    about): the planner's length is BFS's; whynot --instead at a random step with a random
    other action gives BFS's verdict and contrast length; every verdict is reached."""
    verdicts: Counter[str] = Counter()

    @settings(max_examples=200, deadline=None, derandomize=True, database=None)
    @given(random_plans().filter(lambda case: case.plan != ""
                                 and case.domain.count("(:action ") >= 2), st.integers(0, 20),
           st.integers(0, 30), st.one_of(st.just(0), st.integers(0, 6)))
    def agree(case: RandomPlan, step_seed: int, action_seed: int, bound: int) -> None:
        verdicts[_agrees(case, step_seed, action_seed, bound)] += 1

    agree()
    print("whynot verdicts against BFS:", dict(sorted(verdicts.items())))
    assert sum(verdicts.values()) == 200
    assert set(verdicts) == {NOT_APPLICABLE, NO_PLAN, PLAN}, verdicts


def _readme_planning_block(index: int, folder: Path) -> tuple[str, list[str]]:
    """Run the commands of asp/README.md's `index`-th sh block under "Planning with clingo"
    in `folder` (given a copy of asp/ here), as a user types them: that part of the README,
    and the commands' outputs."""
    text = (REPO / "asp" / "README.md").read_text().split("## Planning with clingo", 1)[1]
    commands = re.findall(r"```sh\n(.*?)```", text, re.DOTALL)[index].strip().splitlines()
    shutil.copytree(REPO / "asp", folder / "asp")
    return text, run_commands_in(folder, commands)


def _agrees(case: RandomPlan, step_seed: int, action_seed: int, bound: int) -> str:
    """Check one case against BFS; the whynot verdict it reached."""
    actions = _all_actions(case.domain, case.problem)
    shortest = shortest_plan_length(actions, actions.init, 12)
    planned = aspexplain.plan(case.domain, case.problem, max_steps=12)
    assert (len(planned.steps) if planned.found else None) == shortest
    plan = load(case.domain, case.problem, case.plan).task
    step = step_seed % len(plan.steps)
    others = [a for a in actions.steps if str(a) != str(plan.steps[step])]
    choice = others[action_seed % len(others)]
    max_steps = step + 1 + bound
    answer = aspexplain.whynot(case.domain, case.problem, case.plan, step,
                               instead=str(choice), max_steps=max_steps)
    state = plan.states()[step]
    if not choice.applicable(state):
        assert answer.verdict == NOT_APPLICABLE
        return answer.verdict
    rest = shortest_plan_length(actions, choice.apply(state), bound)
    if rest is None:
        assert answer.verdict == NO_PLAN
    else:
        assert answer.verdict == PLAN
        assert answer.contrast.contrast is not None
        assert len(answer.contrast.contrast) == step + 1 + rest
    return answer.verdict


def test_asp_readme_planning_commands_give_the_front_ends_plan(tmp_path: Path) -> None:
    """asp/README.md's planning commands, run by hand, find the plan `aspexplain plan` finds
    (as action numbers of the instance), and refute 2 steps."""
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    text, outputs = _readme_planning_block(0, tmp_path)
    labels = re.findall(r'^step\((\d+),"(.*)"\)\.$', (tmp_path / "door-plan.lp").read_text(),
                        re.MULTILINE)
    action = {int(number): label for number, label in labels}
    steps = sorted((int(t), int(a)) for a, t in re.findall(r"does\((\d+),(\d+)\)", outputs[1]))
    planned = aspexplain.plan(DOOR / "domain.pddl", DOOR / "problem.pddl")
    assert tuple(action[a] for _, a in steps) == planned.steps
    assert [t for t, _ in steps] == [1, 2, 3]
    assert outputs[2].strip() == "UNSATISFIABLE"
    assert "does(0,1). does(2,2). does(1,3)." in text


# -- Fast Downward (the aspexplain[planners] extra) ---------------------------------------------

def test_without_the_extra_fast_downward_is_refused_naming_it(
        monkeypatch: pytest.MonkeyPatch) -> None:
    import contextlib
    import io

    from aspexplain.cli.run import main
    from aspexplain.planning import fast_downward

    monkeypatch.setattr(fast_downward, "driver", lambda: None)
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main(["plan", "examples/coke", "--planner", "fast-downward"])
    assert code == 2
    assert err.getvalue() == (
        "aspexplain: error: --planner fast-downward needs the aspexplain[planners] extra "
        "(up-fast-downward, which ships Fast Downward): pip install 'aspexplain[planners]' "
        "(see aspexplain plan --help)\n")


def _fast_downward_missing() -> bool:
    from aspexplain.planning import fast_downward

    return fast_downward.driver() is None


needs_fast_downward = pytest.mark.skipif(_fast_downward_missing(),
                                         reason="up-fast-downward is not installed")


@needs_fast_downward
@pytest.mark.parametrize("example", ["coke", "door", "drinks"])
def test_fast_downward_plans_as_short_as_the_asp_planner(example: str) -> None:
    folder = EXAMPLES / example
    asp = run_cli("plan", str(folder))
    fd = run_cli("plan", str(folder), "--planner", "fast-downward", "--format", "json")
    assert fd.returncode == 0, fd.stderr
    assert json.loads(fd.stdout)["steps"] == len(asp.stdout.splitlines()) - 2
    assert json.loads(fd.stdout)["planner"] == "fast-downward"


@needs_fast_downward
def test_fast_downward_finds_the_cheapest_plan_with_costs_as_the_asp_planner_does() -> None:
    """With action costs both planners' plans cost the same (Fast Downward's own comment
    says so too), and Fast Downward's cheapest plan past --max-steps is not said to prove
    that no plan is within the bound."""
    asp = json.loads(run_cli("plan", "tests/data/plan-costs", "--format", "json").stdout)
    fd = run_cli("plan", "tests/data/plan-costs", "--planner", "fast-downward")
    assert fd.returncode == 0, fd.stderr
    assert fd.stdout.endswith(f"; cost = {asp['cost']} (general cost)\n")
    data = json.loads(run_cli("plan", "tests/data/plan-costs", "--planner", "fast-downward",
                              "--format", "json").stdout)
    assert (data["cost"], data["steps"], data["metric"]) == (asp["cost"], asp["steps"],
                                                             "total-cost")
    short = run_cli("plan", "tests/data/plan-costs", "--planner", "fast-downward",
                    "--max-steps", "3")
    assert short.returncode == 1
    assert short.stderr == ("aspexplain: Fast Downward's cheapest plan has 4 steps, more than "
                            "3; a dearer plan of at most 3 steps may exist (--planner asp "
                            "finds the cheapest within the bound)\n")


@needs_fast_downward
def test_fast_downward_refuses_what_its_search_cannot_do_in_one_line() -> None:
    result = run_cli("plan", "examples/tidy", "--planner", "fast-downward")
    assert result.returncode == 2
    assert "Fast Downward (seq-opt-lmcut) refuses this task" in result.stderr
    assert result.stderr.count("\n") == 1


FD_SHORT = 20  # the corpus problems compared: those whose optimal plan has at most this many
FD_CORPUS_PLAN = 25  # steps, and whose corpus plan has at most this many (INDEX.tsv says)


@needs_fast_downward
@pytest.mark.skipif(not (CORPUS / "INDEX.tsv").is_file(), reason=f"no corpus at {CORPUS}")
def test_the_planner_finds_fast_downwards_optimal_length_on_the_corpus() -> None:
    """On every corpus problem whose corpus plan has at most FD_CORPUS_PLAN steps, whose
    optimal plan (Fast Downward's seq-opt-lmcut, given 10 s) has at most FD_SHORT and that
    the ASP planner solves within 60 s, the same length (or cost). The limits only choose what is
    compared; a problem not solved in time is left out, not failed."""
    from aspexplain.deadline import Deadline
    from aspexplain.planning.fast_downward import plan_fast_downward

    compared = []
    for line in (CORPUS / "INDEX.tsv").read_text().splitlines()[1:]:
        domain, problem, _, length = line.split("\t")[:4]
        if int(length) > FD_CORPUS_PLAN:
            continue
        paths = (str(CORPUS / domain / "domain.pddl"), str(CORPUS / problem))
        optimal = plan_fast_downward(*paths, max_steps=FD_SHORT, deadline=Deadline(10))
        if not optimal.found:
            continue
        planned = aspexplain.plan(*paths, timeout=60)
        if planned.found:
            # the same length, or with action costs the same cost (no corpus domain has
            # costs today: tests/data/plan-costs is compared by the test above)
            assert planned.cost == optimal.cost, problem
            compared.append(problem)
    assert len(compared) >= 5, compared


# -- unified-planning (the aspexplain[up] extra) ------------------------------------------------

def _up_missing() -> bool:
    import importlib.util

    return importlib.util.find_spec("unified_planning") is None


needs_up = pytest.mark.skipif(_up_missing(), reason="unified-planning is not installed")


def _up_door() -> tuple[object, object]:
    from unified_planning.io import PDDLReader

    reader = PDDLReader()
    problem = reader.parse_problem(str(DOOR / "domain.pddl"), str(DOOR / "problem.pddl"))
    return problem, reader.parse_plan(problem, str(DOOR / "plan"))


def _lowered(links: object) -> set[tuple[str, str, str, str]]:
    return {(link.kind, str(link.producer), link.fact.lower(), str(link.consumer))
            for link in links}  # type: ignore[attr-defined]


@needs_up
def test_from_up_explains_a_up_plan_as_its_pddl_is_explained() -> None:
    problem, plan = _up_door()
    explained = aspexplain.from_up(problem, plan)
    direct = aspexplain.explain(DOOR / "domain.pddl", DOOR / "problem.pddl", DOOR / "plan")
    # UP's PDDL writer lower-cases the names
    assert _lowered(explained.links) == _lowered(direct.links)
    assert len(explained.plan) == 3


@needs_up
def test_the_up_plan_validator_engine_validates_and_explains() -> None:
    from unified_planning.engines.results import ValidationResultStatus
    from unified_planning.plans import SequentialPlan
    from unified_planning.shortcuts import PlanValidator, get_environment

    environment = get_environment()
    environment.credits_stream = None
    if "aspexplain" not in environment.factory.engines:
        environment.factory.add_engine("aspexplain", "aspexplain.interop.up",
                                       "AspexplainValidator")
    problem, plan = _up_door()
    with PlanValidator(name="aspexplain") as validator:
        valid = validator.validate(problem, plan)
        invalid = validator.validate(problem, SequentialPlan(plan.actions[1:]))
    assert valid.status == ValidationResultStatus.VALID
    assert [m.message.split(":")[0] for m in valid.log_messages] == [
        "step 0 (askhumantoopenlabdoor)", "step 1 (moveofficelab)",
        "step 2 (askhumantocloselabdoor)"]
    assert invalid.status == ValidationResultStatus.INVALID
    assert "is not applicable: unsatisfied (labopen)" in invalid.log_messages[0].message


# -- action costs -------------------------------------------------------------------------------

def _costs_text(name: str) -> str:
    return (COSTS / name).read_text()


@pytest.mark.parametrize("name", sorted(COSTS_RUNS))
def test_costs_match_goldens(name: str) -> None:
    """With (:metric minimize (total-cost)) the plan is the cheapest, 4 steps of cost 7, not
    the shortest (2 steps, cost 11); whynot's contrast plans are the cheapest, and the
    answers name both costs."""
    text = run_cli(*costs_args(name))
    assert text.returncode == 0, text.stderr
    assert text.stdout == costs_golden(name).read_text()
    if name != "plan":
        data = run_cli(*costs_args(name), "--format", "json")
        assert json.loads(data.stdout) == json.loads(costs_golden(name, ".json").read_text())


def test_the_cheapest_plan_is_longer_than_the_shortest_and_says_general_cost() -> None:
    result = run_cli("plan", "tests/data/plan-costs")
    assert result.stdout.endswith("; cost = 7 (general cost)\n")
    assert "cost 7, the cheapest: no plan costs less" in result.stderr
    data = json.loads(run_cli("plan", "tests/data/plan-costs", "--format", "json").stdout)
    assert (data["steps"], data["cost"], data["optimal"], data["metric"]) == (
        4, 7, True, "total-cost")
    # without the metric every action costs 1, as in Fast Downward: the shortest plan
    problem = _costs_text("problem.pddl").replace("(:metric minimize (total-cost))", "")
    planned = aspexplain.plan(_costs_text("domain.pddl"), problem)
    assert planned.found and planned.steps == ("(drive home depot)", "(unload depot)")
    assert planned.plan_file().endswith("; cost = 2 (unit cost)\n")


def test_a_cost_bound_past_max_steps_is_not_proven_optimal_and_exits_3() -> None:
    """Within 3 steps the cheapest plan costs 8; a longer one (cost 7) might be, so the
    plan is printed, not proven optimal, exit 3."""
    result = run_cli("plan", "tests/data/plan-costs", "--max-steps", "3")
    assert result.returncode == 3
    assert result.stdout.startswith("(drive home harbour)\n(drive harbour depot)\n")
    assert result.stdout.endswith("; cost = 8 (general cost)\n")
    assert "not proven optimal" in result.stderr
    data = json.loads(run_cli("plan", "tests/data/plan-costs", "--max-steps", "3",
                              "--format", "json").stdout)
    assert (data["status"], data["cost"], data["optimal"]) == ("not proven optimal", 8, False)


def test_actions_that_cost_nothing_leave_the_cheapest_plan_unproven() -> None:
    """Unloading at no cost: no bound on the length of a cheaper plan follows, so the search
    stops at --max-steps and says so; a plan that costs 0 is proven at once."""
    domain = _costs_text("domain.pddl").replace("(increase (total-cost) 1)",
                                                "(increase (total-cost) 0)")
    planned = aspexplain.plan(domain, _costs_text("problem.pddl"), max_steps=5)
    assert (planned.status, planned.cost, len(planned.steps)) == ("not proven optimal", 6, 4)
    free = domain.replace("(increase (total-cost) (road-length ?from ?to))", "")
    planned = aspexplain.plan(free, _costs_text("problem.pddl"), max_steps=5)
    assert (planned.status, planned.cost) == ("found", 0)


def test_decimal_costs_are_summed_exactly() -> None:
    problem = _costs_text("problem.pddl").replace("(road-length home depot) 10",
                                                  "(road-length home depot) 2.5")
    planned = aspexplain.plan(_costs_text("domain.pddl"), problem)
    assert planned.found and planned.cost == Decimal("3.5")
    assert planned.plan_file().endswith("; cost = 3.5 (general cost)\n")
    assert planned.to_json()["cost"] == 3.5


def test_the_reader_gives_each_ground_step_its_cost() -> None:
    loaded = load(COSTS / "domain.pddl", COSTS / "problem.pddl", COSTS / "plan")
    assert [s.cost for s in loaded.task.steps] == [Decimal(10), Decimal(1)]
    assert loaded.problem.metric
    action = loaded.domain.actions["drive"]
    assert [(t.name, t.terms) for t in action.cost] == [("road-length", ("?from", "?to"))]
    assert loaded.domain.actions["unload"].cost == (Decimal(1),)
    unmetered = _costs_text("problem.pddl").replace("(:metric minimize (total-cost))", "")
    task = load(_costs_text("domain.pddl"), unmetered, _costs_text("plan")).task
    assert [s.cost for s in task.steps] == [None, None]


def test_asp_readme_costs_commands_find_the_cheapest_plan(tmp_path: Path) -> None:
    """asp/README.md's planning commands with costs, run by hand: the last model is the
    front-end's cheapest plan."""
    shutil.copytree(COSTS, tmp_path / "tests" / "data" / "plan-costs")
    text, outputs = _readme_planning_block(1, tmp_path)
    labels = re.findall(r'^step\((\d+),"(.*)"\)\.$', (tmp_path / "roads-plan.lp").read_text(),
                        re.MULTILINE)
    action = {int(number): label for number, label in labels}
    last = outputs[1].strip().splitlines()
    steps = sorted((int(t), int(a)) for a, t in re.findall(r"does\((\d+),(\d+)\)", last[-2]))
    planned = aspexplain.plan(COSTS / "domain.pddl", COSTS / "problem.pddl")
    assert tuple(action[a] for _, a in steps) == planned.steps
    assert last[-1] == f"Optimization: {planned.cost}"
    assert last[-2] in text and last[-1] in text


def _costed(case: RandomPlan, costs: list[int]) -> RandomPlan:
    """A random problem with action costs: action i costs costs[i % len(costs)]."""
    count = iter(range(1000))
    domain = re.sub(r":effect \(and ",
                    lambda _: f":effect (and (increase (total-cost) "
                              f"{costs[next(count) % len(costs)]}) ", case.domain)
    domain = domain.replace(":negative-preconditions)",
                            ":negative-preconditions :action-costs) "
                            "(:functions (total-cost) - number)", 1)
    problem = case.problem.replace("(:init ", "(:init (= (total-cost) 0) ", 1)
    problem = problem[:-1] + " (:metric minimize (total-cost)))"
    return RandomPlan(domain, problem, case.plan)


def test_planner_and_whynot_agree_with_uniform_cost_search() -> None:
    """200 random problems with action costs of 0 to 3: the planner's cost is the least cost
    of a plan of at most 12 steps by uniform-cost search, and the least of any length when
    it says the plan is proven the cheapest; whynot --instead at a random step gives the
    reference's verdict, and its contrast plan costs what the given steps before, B, and
    the cheapest rest within the bound cost."""
    statuses: Counter[str] = Counter()

    @settings(max_examples=200, deadline=None, derandomize=True, database=None)
    @given(random_plans().filter(lambda case: case.plan != ""
                                 and case.domain.count("(:action ") >= 2),
           st.lists(st.integers(0, 3), min_size=1, max_size=4), st.integers(0, 20),
           st.integers(0, 30), st.integers(0, 6))
    def agree(case: RandomPlan, costs: list[int], step_seed: int, action_seed: int,
              bound: int) -> None:
        statuses.update(_agrees_on_cost(_costed(case, costs), step_seed, action_seed, bound))

    agree()
    print("planner and whynot against uniform-cost search:", dict(sorted(statuses.items())))
    assert sum(statuses.values()) == 2 * 200  # the planner's status and whynot's verdict
    assert {"found", "not proven optimal"} <= set(statuses), statuses  # the plan given is one
    assert {"whynot " + v for v in (NOT_APPLICABLE, NO_PLAN, PLAN)} <= set(statuses), statuses


def _agrees_on_cost(case: RandomPlan, step_seed: int, action_seed: int, bound: int
                    ) -> tuple[str, str]:
    """Check one case against uniform-cost search; the planner's status and whynot's
    verdict."""
    actions = _all_actions(case.domain, case.problem)
    assert all(a.cost is not None for a in actions.steps)
    planned = aspexplain.plan(case.domain, case.problem, max_steps=12)
    within = cheapest_plan_cost(actions, actions.init, 12)
    if planned.status == "no plan":  # never here: the case's plan has at most 12 steps
        assert within is None
    else:
        assert planned.cost == within
        assert sum((step_cost(a) for a in _steps_of(case, planned.steps)), Decimal(0)) == within
        if planned.found:
            assert cheapest_plan_cost(actions, actions.init) == within
    plan = load(case.domain, case.problem, case.plan).task
    step = step_seed % len(plan.steps)
    others = [a for a in actions.steps if str(a) != str(plan.steps[step])]
    choice = others[action_seed % len(others)]
    answer = aspexplain.whynot(case.domain, case.problem, case.plan, step,
                               instead=str(choice), max_steps=step + 1 + bound)
    state = plan.states()[step]
    if not choice.applicable(state):
        assert answer.verdict == NOT_APPLICABLE
    else:
        rest = cheapest_plan_cost(actions, choice.apply(state), bound)
        if rest is None:
            assert answer.verdict == NO_PLAN
        else:
            assert answer.verdict == PLAN
            before = sum((step_cost(s) for s in plan.steps[:step]), Decimal(0))
            assert answer.contrast.contrast_cost == before + step_cost(choice) + rest
            assert answer.to_json()["given"]["cost"] == sum(step_cost(s) for s in plan.steps)
    return planned.status, f"whynot {answer.verdict}"


def _steps_of(case: RandomPlan, steps: tuple[str, ...]) -> tuple[Step, ...]:
    return load(case.domain, case.problem, ";".join(steps)).task.steps
