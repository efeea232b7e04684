"""The encodings ground without a single clingo message on every example and corpus instance.

An undefined atom or an unsafe variable is a bug of ours; clingo reports them as messages,
and this test turns any message into a failure. The roots are grounded, not solved.
"""

from __future__ import annotations

from pathlib import Path

import clingo
import pytest

from aspexplain.solve.encodings import encoding
from aspexplain.solve.instance import fact_term, instance_facts
from aspexplain.task.model import Atom, Fact
from aspexplain.task.sources import load
from conftest import DATA, EXAMPLES, corpus_triples

DENSE_MAX_STEPS = 30  # demanders.lp asks about every fact before every step

INSTANCES = [
    (name, folder / "domain.pddl", folder / problem, folder / "plan")
    for name, folder, problem in [
        ("coke", EXAMPLES / "coke", "problem.pddl"),
        ("proxemics", EXAMPLES / "proxemics", "problem.pddl"),
        ("chair-hallway", EXAMPLES / "chair", "hallway.pddl"),
        ("chair-out-of-office", EXAMPLES / "chair", "out-of-office.pddl"),
        ("door", EXAMPLES / "door", "problem.pddl"),
        ("door-as-published", DATA / "door-as-published", "problem.pddl"),
    ]
] + [(t.name, t.domain, t.problem, t.plan) for t in corpus_triples()]


def _messages(root: str, program: str) -> list[str]:
    messages: list[str] = []
    control = clingo.Control(logger=lambda code, text: messages.append(f"{code}: {text}"))
    control.load(str(encoding(root)))
    control.add("base", [], program)
    control.ground([("base", [])])
    return messages


@pytest.mark.parametrize(("name", "domain", "problem", "plan"), INSTANCES,
                         ids=[i[0] for i in INSTANCES])
def test_encodings_ground_without_messages(name: str, domain: Path, problem: Path,
                                           plan: Path) -> None:
    task = load(domain, problem, plan).task
    instance = instance_facts(task)
    questions = "".join(f"candidate(none,{s.index}).\n" for s in task.steps)
    if task.steps:
        first = task.steps[0].precondition[:1] or task.goal[:1]
        questions += "".join(f"candidate({fact_term(f)},0).\n" for f in first)
    demander = "".join(f"demander({fact_term(f)},{len(task.steps) - 1}).\n"
                       for f in task.goal[:1]) if task.steps else ""
    assert _messages("decide.lp", instance + questions) == []
    assert _messages("links.lp", instance + demander) == []
    assert _messages("link_windows.lp", instance + demander) == []
    assert _messages("superfluous.lp", instance) == []
    if len(task.steps) <= DENSE_MAX_STEPS:
        assert _messages("demanders.lp", instance) == []


@pytest.mark.parametrize("name", ["a\\b", 'x"y', "l\nm", "é ü", "(at r1 l-1_2)", "tab\there"])
def test_clingo_prints_a_fact_term_as_instance_py_writes_it(name: str) -> None:
    """solver.py reads the links' facts back by their text (a dictionary of fact_term)."""
    for positive in (True, False):
        term = fact_term(Fact(Atom(name, ()), positive))
        assert str(clingo.parse_term(term)) == term
