"""Property: on random small ADL plans, the ASP gives exactly what the brute-force reference
gives (design-adl.md).

Random problems have preconditions and goals that are formulas (and, or, not, imply, exists,
forall, equality), disjunctions with both sides true, quantifiers over a type with no objects,
conditional effects (some under a forall) whose conditions read atoms that other steps or a
negated fact change, so that an effect can fire in the plan but not in a counterfactual run.
They are written as PDDL text and explained through the public API; the plain ASP search (no
shortcuts) is compared as well.
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import aspexplain
from aspexplain.api import explain_task
from aspexplain.sources import load
from reference import assert_agrees

THINGS = ("a", "b")  # type thing; type ghost has no objects
ATOMS = ("(p a)", "(p b)", "(q)", "(r a b)", "(r b a)")
BODIES = ("(p ?x)", "(r ?x a)", "(r b ?x)")  # a quantifier's body, over ?x

# a formula: ("lit", atom, positive) | ("eq", x, y) | ("not", f) | (op, [f...]) for and/or |
# ("imply", f, g) | ("forall"/"exists", type, body, positive)
Tree = tuple


def _holds(tree: Tree, state: set[str]) -> bool:
    kind = tree[0]
    if kind == "lit":
        return (tree[1] in state) == tree[2]
    if kind == "eq":
        return tree[1] == tree[2]
    if kind == "not":
        return not _holds(tree[1], state)
    if kind == "and":
        return all(_holds(t, state) for t in tree[1])
    if kind == "or":
        return any(_holds(t, state) for t in tree[1])
    if kind == "imply":
        return not _holds(tree[1], state) or _holds(tree[2], state)
    objects = THINGS if tree[1] == "thing" else ()
    values = [(tree[2].replace("?x", o) in state) == tree[3] for o in objects]
    return all(values) if kind == "forall" else any(values)


def _pddl(tree: Tree) -> str:
    kind = tree[0]
    if kind == "lit":
        return tree[1] if tree[2] else f"(not {tree[1]})"
    if kind == "eq":
        return f"(= {tree[1]} {tree[2]})"
    if kind == "not":
        return f"(not {_pddl(tree[1])})"
    if kind in ("and", "or"):
        return f"({kind} {' '.join(_pddl(t) for t in tree[1])})"
    if kind == "imply":
        return f"(imply {_pddl(tree[1])} {_pddl(tree[2])})"
    body = tree[2] if tree[3] else f"(not {tree[2]})"
    return f"({kind} (?x - {tree[1]}) {body})"


@st.composite
def formulas(draw: st.DrawFn, depth: int = 2) -> Tree:
    choice = draw(st.integers(0, 7 if depth else 2))
    if choice <= 1:
        return ("lit", draw(st.sampled_from(ATOMS)), draw(st.booleans()))
    if choice == 2:
        return ("eq", draw(st.sampled_from(THINGS)), draw(st.sampled_from(THINGS)))
    if choice == 3:
        return ("not", draw(formulas(depth - 1)))
    if choice in (4, 5):
        parts = draw(st.lists(formulas(depth - 1), min_size=1, max_size=3))
        return ("and" if choice == 4 else "or", parts)
    if choice == 6:
        return ("imply", draw(formulas(depth - 1)), draw(formulas(depth - 1)))
    return (draw(st.sampled_from(("forall", "exists"))), draw(st.sampled_from(("thing", "ghost"))),
            draw(st.sampled_from(BODIES)), draw(st.booleans()))


@st.composite
def true_formula(draw: st.DrawFn, state: set[str]) -> Tree:
    """A formula that holds in `state`: drawn, or else one of its disjunctions with a true
    literal (and sometimes two true disjuncts)."""
    tree = draw(formulas())
    if _holds(tree, state):
        return tree
    true_literals = [("lit", a, a in state) for a in ATOMS]
    extra = draw(st.lists(st.sampled_from(true_literals), min_size=1, max_size=2))
    return ("or", [tree, *extra])


@dataclass(frozen=True)
class RandomPlan:
    domain: str
    problem: str
    plan: str


@st.composite
def random_plans(draw: st.DrawFn) -> RandomPlan:
    state = {a for a in ATOMS if draw(st.booleans())}
    init = sorted(state)
    actions, plan = [], []
    for index in range(draw(st.integers(min_value=0, max_value=5))):
        precondition = draw(true_formula(state)) if draw(st.booleans()) else ("and", [])
        adds: set[str] = set()
        deletes: set[str] = set()
        effects: list[str] = []
        for atom in ATOMS:
            kind = draw(st.integers(0, 5))
            if kind == 0:
                adds.add(atom)
                effects.append(atom)
            elif kind == 1:
                deletes.add(atom)
                effects.append(f"(not {atom})")
        for _ in range(draw(st.integers(0, 2))):
            condition = draw(formulas(1))
            atom, positive = draw(st.sampled_from(ATOMS)), draw(st.booleans())
            if _holds(condition, state):
                (adds if positive else deletes).add(atom)
            effects.append(f"(when {_pddl(condition)} {atom if positive else f'(not {atom})'})")
        if draw(st.booleans()):
            # for every thing ?x: when (p ?x) holds, (p ?x) goes and (r ?x a) comes
            positive = draw(st.booleans())
            for thing in THINGS:
                if (f"(p {thing})" in state) == positive:
                    deletes.add(f"(p {thing})")
                    adds.add(f"(r {thing} a)")
            test = "(p ?x)" if positive else "(not (p ?x))"
            effects.append(f"(forall (?x - thing) (when {test} (and (not (p ?x)) (r ?x a))))")
        state = (state - deletes) | adds
        actions.append(f"(:action act{index} :parameters () :precondition {_pddl(precondition)}"
                       f" :effect (and {' '.join(effects)}))")
        plan.append(f"(act{index})")
    goal = draw(true_formula(state)) if draw(st.booleans()) else ("and", [])
    domain = (
        "(define (domain random) (:requirements :adl) (:types thing ghost)"
        f" (:constants {' '.join(THINGS)} - thing)"
        " (:predicates (p ?x - thing) (q) (r ?x ?y - thing)) " + " ".join(actions) + ")"
    )
    problem = (f"(define (problem random-p) (:domain random) (:init {' '.join(init)})"
               f" (:goal {_pddl(goal)}))")
    return RandomPlan(domain, problem, ";".join(plan))


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
def test_asp_equals_brute_force_on_adl(example: RandomPlan) -> None:
    explanation = aspexplain.explain(example.domain, example.problem, example.plan)
    assert_agrees(explanation, load(example.domain, example.problem, example.plan).task)


# A step before the negated fact reads it in an effect's condition: that step must see the fact
# as the plan has it (asp/lib/run.lp, own_point/1). (p) demands step 1: without it, the kept
# step 2 still finds (q), which step 0 made because (p) held then.
READ_BEFORE = RandomPlan(
    "(define (domain d) (:requirements :adl) (:predicates (p) (q) (g) (h))"
    " (:action set :parameters () :precondition (and) :effect (when (p) (q)))"
    " (:action other :parameters () :precondition (and) :effect (h))"
    " (:action finish :parameters () :precondition (q) :effect (g)))",
    "(define (problem d-p) (:domain d) (:init (p)) (:goal (g)))",
    "(set);(other);(finish)",
)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_plans())
@example(READ_BEFORE)
def test_plain_search_equals_shortcuts_on_adl(example: RandomPlan) -> None:
    task = load(example.domain, example.problem, example.plan).task
    assert explain_task(task, shortcuts=False) == explain_task(task)
