"""Reading, grounding and validating ADL (design-adl.md): formulas in negation normal form,
constants propagated away, quantifiers over a type's objects, when/forall effects, and VAL's
messages naming the failing part of a formula."""

from __future__ import annotations

import re

import pytest

import aspexplain
from aspexplain import GOAL, INIT
from aspexplain.errors import InvalidPlanError, UnsupportedError
from aspexplain.task.model import Atom, Fact, Junction
from aspexplain.task.sources import load
from conftest import EXAMPLES, REPO, run_cli

DOMAIN = """(define (domain d) (:requirements :adl) (:types thing ghost)
  (:constants a b - thing)
  (:predicates (p ?x - thing) (q) (r ?x ?y - thing))
  (:action act :parameters (?x - thing)
    :precondition (and (not (and (q) (p ?x))) (or (= ?x a) (r ?x ?x))
                       (forall (?g - ghost) (p ?g)) (imply (q) (p b)))
    :effect (and (q)
                 (forall (?y - thing) (when (and (p ?y) (not (= ?y ?x))) (r ?x ?y)))
                 (when (exists (?g - ghost) (q)) (not (q))))))"""


def _problem(init: str, goal: str) -> str:
    return f"(define (problem p) (:domain d) (:init {init}) (:goal {goal}))"


def test_formulas_are_ground_in_nnf_with_constants_propagated() -> None:
    task = load(DOMAIN, _problem("(p b)", "(q)"), "(act a)").task
    step = task.steps[0]
    p_a, p_b, q = Atom("p", ("a",)), Atom("p", ("b",)), Atom("q")
    # (or (= a a) ...) is true and gone; forall over no ghost is true and gone
    assert step.precondition == ()
    assert step.formulas == (Junction("or", (Fact(q, False), Fact(p_a, False))),
                             Junction("or", (Fact(q, False), Fact(p_b))))
    # one conditional effect per thing but a, whose (= ?y ?x) made it false; the exists over
    # no ghost made the other condition false, so it is dropped
    assert step.add == (q,)
    assert [(c.condition, c.add) for c in step.conditional] == [
        ((Fact(p_b),), (Atom("r", ("a", "b")),))]


def test_a_disjunct_left_by_a_false_equality_is_what_fails() -> None:
    # (or (= b a) (r b b)) is (r b b)
    with pytest.raises(InvalidPlanError, match=r"step 0 \(act b\) is not applicable: "
                                               r"unsatisfied \(r b b\)$"):
        aspexplain.validate_plan(DOMAIN, _problem("", "(q)"), "(act b)")


def test_a_precondition_false_whatever_the_state_is_shown_as_written() -> None:
    never = DOMAIN.replace("(imply (q) (p b))", "(exists (?g - ghost) (q))")
    with pytest.raises(InvalidPlanError, match=r"unsatisfied \(exists \(\?g\) \(q\)\)$"):
        aspexplain.validate_plan(never, _problem("", "(q)"), "(act a)")


@pytest.mark.parametrize(
    ("goal", "unmet"),
    [
        ("(forall (?x - thing) (p ?x))", r"unmet \(p b\)"),  # the first false instance only
        ("(exists (?x - thing) (r ?x a))", r"unmet \(or \(r a a\) \(r b a\)\)"),
        ("(and (q) (or (p b) (r a b)))", r"unmet \(or \(p b\) \(r a b\)\)"),
    ],
)
def test_an_unmet_goal_formula_names_what_fails(goal: str, unmet: str) -> None:
    with pytest.raises(InvalidPlanError, match=unmet + "$"):
        aspexplain.validate_plan(DOMAIN, _problem("(p a)", goal), "(act a)")


def test_a_goal_false_whatever_the_state_is_refused() -> None:
    with pytest.raises(InvalidPlanError, match="the goal can never be reached"):
        load(DOMAIN, _problem("", "(exists (?g - ghost) (q))"), "")


def test_undeclared_adl_features_are_warned_of_and_refused_ones_named() -> None:
    strips = DOMAIN.replace("(:requirements :adl)", "(:requirements :strips :typing :equality "
                                                    ":negative-preconditions)")
    warnings = load(strips, _problem("", "(q)"), "(act a)").warnings
    assert [w.split(": ", 1)[1].split(" without")[0] for w in warnings] == [
        "disjunction ('or')", "universal quantifier ('forall')", "conditional effect ('forall')",
        "existential quantifier ('exists')"]
    numeric = DOMAIN.replace("(not (q))", "(increase (fuel) 1)")
    with pytest.raises(UnsupportedError, match=r"numeric effects \('increase'\)"):
        load(numeric, _problem("", "(q)"), "")


def test_lamp_causal_links_are_those_of_design_adl() -> None:
    folder = EXAMPLES / "lamp"
    explanation = aspexplain.explain(folder / "domain.pddl", folder / "problem.pddl",
                                     folder / "plan")
    assert {(c.producer, c.fact, c.consumer) for c in explanation.causal_links} == {
        (INIT, "(not (on))", 0), (0, "(on)", 1), (1, "(read-done)", GOAL)}


def test_tidy_carries_the_cup_and_closes_every_door() -> None:
    folder = EXAMPLES / "tidy"
    explanation = aspexplain.explain(folder / "domain.pddl", folder / "problem.pddl",
                                     folder / "plan")
    links = {(link.kind, link.producer, link.fact, link.consumer) for link in explanation.links}
    # the cup reaches the kitchen by the when of moving, because the robot holds it
    assert ("E", 5, "(in cup kitchen)", GOAL) in links
    assert ("E", 0, "(holding cup)", 5) in links
    # the forall of closing the hall's doors closes the office door, for the goal's forall
    assert ("E", 3, "(not (open office-door))", GOAL) in links


def test_asp_readme_shows_the_facts_of_the_adl_examples() -> None:
    readme = (REPO / "asp" / "README.md").read_text()
    section = readme.split("### Beyond STRIPS", 1)[1].split("| predicate |", 1)[0]
    lamp, tidy = re.findall(r"\n\n```\n(.*?)```", section, flags=re.DOTALL)
    for folder, shown in (("lamp", lamp), ("tidy", tidy)):
        facts = run_cli("facts", f"examples/{folder}").stdout
        assert shown in facts
