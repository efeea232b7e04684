"""--timeout bounds every phase: the fixpoints stop at the deadline, what is decided without
work stays decided, and nothing uninterruptible starts when it cannot fit.

No test here is timed: each uses a deadline that has already passed, and checks what the run
did and did not do.
"""

from __future__ import annotations

import sys
from collections.abc import Callable

import pytest

from aspexplain import deadline as deadline_module
from aspexplain.api import explain_task
from aspexplain.deadline import Deadline
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.task.model import Task
from aspexplain.task.runs.necessity import necessary_steps
from aspexplain.task.runs.strips import StripsRuns, StripsStep
from aspexplain.task.sources import load
from conftest import EXAMPLES, REPO

sys.path.insert(0, str(REPO / "benchmarks"))
from families import random_3cnf, sat_reduction


def _passed() -> Deadline:
    return Deadline(-1.0)


def _sat_task(variables: int) -> Task:
    problem = sat_reduction(random_3cnf(variables, 4.26, seed=variables), variables)
    return load(problem.domain, problem.problem, problem.plan).task


def test_necessity_fixpoint_stops_at_the_deadline_with_a_sound_part() -> None:
    lits = StripsRuns(_sat_task(40))
    full = necessary_steps(lits, Deadline(None).passed)
    cut = necessary_steps(lits, _passed().passed)
    assert cut < full  # stopped early, and what it found is necessary


def test_necessary_steps_stay_decided_after_the_deadline() -> None:
    door = EXAMPLES / "door"
    task = load(door / "domain.pddl", door / "problem.pddl", door / "plan").task
    explanation = explain_task(task, timeout=1e-9)
    assert not explanation.complete
    # every step of the door plan is necessary: the fixpoint settles them without search
    assert explanation.undecided_steps == ()
    assert explanation.superfluous_steps == ()


def test_no_grounding_starts_when_it_cannot_fit(monkeypatch: pytest.MonkeyPatch) -> None:
    task = _sat_task(10)
    instance = instance_facts(task)
    monkeypatch.setattr(deadline_module, "SECONDS_PER_INSTANCE_LINE", 1.0)
    grounded: list[str] = []
    monkeypatch.setattr(solver, "_control", lambda *args: grounded.append(args[1]))
    assert solver.decide(instance, [(None, 0)], Deadline(1.0)) == {}
    assert solver.omittable(instance, [0], Deadline(1.0)) == {}
    assert grounded == []


def test_a_deadline_leaves_room_for_the_links() -> None:
    assert Deadline(10.0).earlier(4.0).left() < 6.0
    assert Deadline(None).earlier(4.0).left() is None
    assert Deadline(None).affords(1e9)




class _PassesWhen(Deadline):
    """A deadline that passes once `done()` says so."""

    def __init__(self, done: Callable[[], bool]) -> None:
        super().__init__(None)
        self.done = done

    def passed(self) -> bool:
        return self.done()

    def left(self) -> float | None:
        return -1.0 if self.done() else None


def _wide_task(width: int) -> Task:
    """Step 0 does nothing the goal needs, so no bound refutes its questions in bulk: each of
    the `width` facts that step 1 clears and step 2 reads is a question of step 0."""
    facts = " ".join(f"(p{i})" for i in range(width))
    domain = f"""(define (domain wide) (:requirements :strips :negative-preconditions)
      (:predicates {facts} (idle) (done))
      (:action idle :effect (idle))
      (:action clear :effect (and {" ".join(f"(not (p{i}))" for i in range(width))}))
      (:action finish :precondition (and {" ".join(f"(not (p{i}))" for i in range(width))})
        :effect (done)))"""
    problem = f"(define (problem w) (:domain wide) (:init {facts}) (:goal (done)))"
    return load(domain, problem, "(idle)\n(clear)\n(finish)\n").task


def test_questions_of_one_step_stop_at_the_deadline(monkeypatch: pytest.MonkeyPatch) -> None:
    from aspexplain.decide import demanders as decisions

    task = _wide_task(200)
    asked: list[int] = []
    original = StripsStep.demands
    monkeypatch.setattr(StripsStep, "demands",
                        lambda self, negation: asked.append(self.t) or original(self, negation))
    decisions.decide_all(task, instance_facts(task), deadline=Deadline(None))
    big = max(set(asked), key=asked.count)
    assert asked.count(big) > 100  # a step with many questions
    asked.clear()
    # the deadline passes after 10 questions of that step: at most one poll interval (32) of
    # its questions more are asked
    passes = _PassesWhen(lambda: asked.count(big) >= 10)
    decisions.decide_all(task, instance_facts(task), deadline=passes)
    assert 10 <= asked.count(big) <= 10 + 32
