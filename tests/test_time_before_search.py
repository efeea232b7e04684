"""--timeout before the search (issue 26 class 4): reading a large problem, grounding nested
quantifiers, writing the instance and compiling the ADL formulas poll the deadline, which
counts from the start of the command; and an expansion too large to hold is refused up front.

No test here is timed: each deadline has passed already (or passes at a given look), and the
tests check what the run did, not how long it took.
"""

from __future__ import annotations

from collections.abc import Callable

import pytest

import aspexplain
from aspexplain import deadline as deadline_module
from aspexplain.api import explain_task
from aspexplain.deadline import POLL_EVERY, Deadline
from aspexplain.errors import EXIT_TIMEOUT, TimeLimitError, UnsupportedError
from aspexplain.solve.instance import instance_facts
from aspexplain.task.grounding_adl import MAX_GROUND_LITERALS
from aspexplain.task.runs import adl as adl_runs
from aspexplain.task.runs.adl import AdlRuns
from aspexplain.task.sources import load
from conftest import EXAMPLES, run_cli

NESTED = """(define (domain nest) (:requirements :adl :typing)
  (:types t)
  (:predicates (p ?a ?b - t) (q ?c - t) (done))
  (:action go :parameters ()
    :precondition (forall (?a - t) (forall (?b - t) (forall (?c - t) (or (p ?a ?b) (q ?c)))))
    :effect (done)))
"""


def _objects(n: int) -> str:
    return " ".join(f"o{i}" for i in range(n))


def _nested_problem(n: int) -> str:
    """Every (q o) holds, so the plan (go) is valid: n**3 instances of the or."""
    facts = " ".join(f"(q o{i})" for i in range(n))
    return (f"(define (problem nest) (:domain nest) (:objects {_objects(n)} - t)\n"
            f"  (:init {facts}) (:goal (done)))\n")


class _Looks(Deadline):
    """A deadline that has passed from its `passes_at`-th look at the clock on."""

    def __init__(self, passes_at: int) -> None:
        super().__init__(1e9)
        self.looks = 0
        self.passes_at = passes_at

    def _over(self) -> bool:
        self.looks += 1
        return self.looks >= self.passes_at


def test_grounding_a_quantifier_polls_the_deadline() -> None:
    looks = _Looks(passes_at=3)
    with pytest.raises(TimeLimitError) as error:
        load(NESTED, _nested_problem(40), "(go)", deadline=looks)
    # 64,000 bindings: stopped at the third look, a poll interval each, not at the end
    assert looks.looks == 3
    assert str(error.value).startswith("the time limit of 1e+09 s was reached while grounding "
                                       "step 0 (go), before anything was decided")
    assert error.value.exit_code == EXIT_TIMEOUT


def test_small_work_never_looks_at_the_clock() -> None:
    """A small task is prepared in full past the deadline, and the search leaves it
    undecided: the partial explanation, not a stop."""
    looks = _Looks(passes_at=1)
    coke = EXAMPLES / "coke"
    task = load(coke / "domain.pddl", coke / "problem.pddl", coke / "plan",
                deadline=looks).task
    assert looks.looks == 0
    assert not explain_task(task, deadline=Deadline(-1.0)).complete


def test_the_instance_and_the_compiled_formulas_poll_the_deadline() -> None:
    task = load(NESTED, _nested_problem(16), "(go)").task  # 4,096 instances of the or
    with pytest.raises(TimeLimitError, match="while writing the plan's ASP instance"):
        instance_facts(task, Deadline(-1.0))
    with pytest.raises(TimeLimitError, match="while compiling the plan's formulas"):
        AdlRuns(task, Deadline(-1.0))
    assert instance_facts(task, Deadline(None)) == instance_facts(task)


class _NoPolls(Deadline):
    def poll(self, work: int, doing: Callable[[], str]) -> None:
        pass


def test_a_compilation_that_cannot_fit_does_not_start(monkeypatch: pytest.MonkeyPatch) -> None:
    task = load(NESTED, _nested_problem(16), "(go)").task
    monkeypatch.setattr(adl_runs, "SECONDS_PER_COMPILED_PART", 1.0)  # a second a part
    with pytest.raises(TimeLimitError, match="1000 s leaves too little time for compiling"):
        AdlRuns(task, _NoPolls(1000.0))
    monkeypatch.setattr(deadline_module, "POLL_EVERY", 10**9)  # so small it always starts
    assert AdlRuns(task, _NoPolls(1000.0)).actions


def test_the_api_counts_the_time_from_the_call() -> None:
    with pytest.raises(TimeLimitError, match="while grounding step 0 \\(go\\)"):
        aspexplain.explain(NESTED, _nested_problem(40), "(go)", timeout=1e-9)
    assert issubclass(aspexplain.TimeLimitError, aspexplain.AspexplainError)


def test_cli_stops_in_grounding_with_one_line_and_exit_3(tmp_path) -> None:
    (tmp_path / "domain.pddl").write_text(NESTED)
    (tmp_path / "problem.pddl").write_text(_nested_problem(40))
    (tmp_path / "plan").write_text("(go)\n")
    result = run_cli("explain", str(tmp_path), "--timeout", "0.001", "--format", "json")
    assert result.returncode == 3
    assert result.stdout == ""
    assert result.stderr == ("aspexplain: the time limit of 0.001 s was reached while grounding "
                             "step 0 (go), before anything was decided (a larger --timeout "
                             "gives the run more time)\n")


def test_cli_stops_after_reading_a_large_problem(tmp_path) -> None:
    """The limit counts from the start of the command: reading is part of the run."""
    (tmp_path / "domain.pddl").write_text(
        "(define (domain wide) (:requirements :strips) (:predicates (at ?x) (done))\n"
        "  (:action go :parameters (?x) :precondition (at ?x) :effect (done)))\n")
    n = 2 * POLL_EVERY
    facts = " ".join(f"(at o{i})" for i in range(n))
    (tmp_path / "problem.pddl").write_text(
        f"(define (problem wide) (:domain wide) (:objects {_objects(n)})\n"
        f"  (:init {facts}) (:goal (done)))\n")
    (tmp_path / "plan").write_text("(go o0)\n")
    for command in ("explain", "report"):
        result = run_cli(command, str(tmp_path), "--timeout", "0.001")
        assert result.returncode == 3
        assert result.stdout == ""
        assert result.stderr.startswith("aspexplain: the time limit of 0.001 s was reached "
                                        f"while reading {tmp_path / 'problem.pddl'}, before")
        assert result.stderr.count("\n") == 1


def test_blow_up_is_refused_in_effects_and_goals_naming_the_formula() -> None:
    n = 100  # 100**3 instances
    problem = _nested_problem(n)
    effect = NESTED.replace(
        ":effect (done)",
        ":effect (and (done) (forall (?a ?b ?c - t) (when (p ?a ?b) (q ?c))))").replace(
        ":precondition (forall (?a - t) (forall (?b - t) (forall (?c - t) "
        "(or (p ?a ?b) (q ?c)))))", ":precondition (and)")
    with pytest.raises(UnsupportedError) as error:
        load(effect, problem, "(go)")
    assert str(error.value) == (
        "<domain>:6:25: action 'go': this effect would expand to 2,000,000 ground literals "
        f"over the problem's objects, over the limit of {MAX_GROUND_LITERALS:,}")
    goal = problem.replace("(:goal (done))",
                           "(:goal (forall (?a ?b ?c - t) (or (p ?a ?b) (q ?c))))")
    with pytest.raises(UnsupportedError, match=r"^<problem>:2:.*: the goal: this formula would "
                       r"expand to 2,000,000 ground literals"):
        load(NESTED, goal, "")
