"""Property: on random small plans, the ASP gives exactly what the brute-force reference gives.

Random problems have negative preconditions and goals, atoms both added and deleted by one
step, re-produced facts and repeated steps. They are written as PDDL text and explained as the
public API does it, so the reader and grounding are exercised too; the plain ASP search (no
shortcuts) is compared as well. Each test reports how many of its cases took each path
(decisions.PATHS: relevance, relaxed, greedy, necessity, witness reuse, search) and fails if
one was not taken.
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import strategies as st

from aspexplain.api import explain_task
from aspexplain.decide.decided import PATHS, Decisions
from aspexplain.solve import solver
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from conftest import DATA, PathsTaken
from reference import assert_agrees

OBJECTS = ("a", "b")
ATOMS = ("(p a)", "(p b)", "(q)", "(r a b)", "(r b a)", "(r a a)", "(r b b)")


@dataclass(frozen=True)
class RandomPlan:
    domain: str
    problem: str
    plan: str


def _pddl_literal(atom: str, positive: bool) -> str:
    return atom if positive else f"(not {atom})"


@dataclass(frozen=True)
class Action:
    pre: tuple[tuple[str, bool], ...]
    add: tuple[str, ...]
    delete: tuple[str, ...]

    def applies(self, state: set[str]) -> bool:
        return all((a in state) == v for a, v in self.pre)

    def pddl(self, name: str) -> str:
        precondition = " ".join(_pddl_literal(a, v) for a, v in self.pre)
        effect = " ".join([*self.add, *(f"(not {a})" for a in self.delete)])
        return (f"(:action {name} :parameters ()"
                f" :precondition (and {precondition}) :effect (and {effect}))")


@st.composite
def random_plans(draw: st.DrawFn) -> RandomPlan:
    """A valid plan of up to 9 steps. A step is a new action, whose preconditions are drawn
    from what holds, or again an earlier one that applies: repeated steps make the greedy
    shortcut fail where a subsequence works, so that questions reach the search and its
    witnesses are reused."""
    atoms = draw(st.lists(st.sampled_from(ATOMS), min_size=2, max_size=7, unique=True))
    state = {a for a in atoms if draw(st.booleans())}
    init = sorted(state)
    defined: list[Action] = []
    plan = []
    for _ in range(draw(st.integers(min_value=0, max_value=12))):
        again = [i for i, a in enumerate(defined) if a.applies(state)]
        if again and draw(st.booleans()):
            index = draw(st.sampled_from(again))
        else:
            defined.append(Action(
                tuple((a, a in state) for a in atoms if draw(st.integers(0, 2)) == 0),
                tuple(a for a in atoms if draw(st.integers(0, 2)) == 0),
                tuple(a for a in atoms if draw(st.integers(0, 2)) == 0)))
            index = len(defined) - 1
        action = defined[index]
        state = (state - set(action.delete)) | set(action.add)
        plan.append(f"(act{index})")
    goal = [(a, a in state) for a in atoms if draw(st.booleans())]
    domain = (
        "(define (domain random) (:requirements :strips :negative-preconditions)"
        f" (:constants {' '.join(OBJECTS)}) (:predicates (p ?x) (q) (r ?x ?y)) "
        + " ".join(a.pddl(f"act{i}") for i, a in enumerate(defined)) + ")"
    )
    problem = (
        f"(define (problem random-p) (:domain random) (:init {' '.join(init)})"
        f" (:goal (and {' '.join(_pddl_literal(a, v) for a, v in goal)})))"
    )
    return RandomPlan(domain, problem, ";".join(plan))


def _data_case(name: str) -> RandomPlan:
    folder = DATA / name
    return RandomPlan(*((folder / file).read_text()
                        for file in ("domain.pddl", "problem.pddl", "plan")))


# a case of the generator's that reaches every path, witness reuse and necessity included
STRIPS_REUSE = _data_case("strips-witness-reuse")


def test_asp_equals_brute_force(paths_taken: PathsTaken) -> None:
    def body(example: RandomPlan, decisions: Decisions) -> None:
        loaded = load(example.domain, example.problem, example.plan)
        validate(loaded.task, loaded.plan_name)
        assert_agrees(explain_task(loaded.task, decisions=decisions), loaded.task)

    paths_taken.check(random_plans(), body, 300, STRIPS_REUSE)
    paths_taken.require(*PATHS)


def test_plain_search_equals_shortcuts(paths_taken: PathsTaken) -> None:
    def body(example: RandomPlan, decisions: Decisions) -> None:
        task = load(example.domain, example.problem, example.plan).task
        assert explain_task(task, shortcuts=False) == explain_task(task, decisions=decisions)

    paths_taken.check(random_plans(), body, 100, STRIPS_REUSE)
    paths_taken.require(*PATHS)


def test_the_search_grounded_a_step_at_a_time_equals_brute_force(paths_taken: PathsTaken) -> None:
    # solver.decide grounds the steps in chunks of CHUNK candidates: with one candidate, each
    # step's questions are a program of their own, for the plain search and the fast path
    def body(example: RandomPlan, decisions: Decisions) -> None:
        task = load(example.domain, example.problem, example.plan).task
        assert_agrees(explain_task(task, shortcuts=False), task)
        assert_agrees(explain_task(task, decisions=decisions), task)

    chunk = solver.CHUNK
    solver.CHUNK = 1
    try:
        paths_taken.check(random_plans(), body, 100, STRIPS_REUSE)
    finally:
        solver.CHUNK = chunk
    paths_taken.require(*PATHS)
