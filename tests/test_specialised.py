"""The instance specialised to the runs of some questions (instance_facts with `flips`) answers
every question and every superfluous step as the whole instance does, and is smaller."""

from __future__ import annotations

import re
from collections.abc import Iterable

import pytest

from aspexplain.deadline import Deadline
from aspexplain.decide import demanders
from aspexplain.decide.demanders import decide_all
from aspexplain.solve import solver
from aspexplain.solve.instance import Specialised, fixed_values, instance_facts
from aspexplain.solve.questions import Question
from aspexplain.task.model import Atom, Fact, Task
from aspexplain.task.sources import load
from conftest import CORPUS, CORPUS_ADL, DATA, EXAMPLES, corpus_triples

BUNDLED = [(EXAMPLES / name / "domain.pddl", EXAMPLES / name / "problem.pddl",
            EXAMPLES / name / "plan") for name in ("coke", "door", "lamp", "tidy")]
BUNDLED.append((DATA / "adl-witness-reuse" / "domain.pddl",
                DATA / "adl-witness-reuse" / "problem.pddl",
                DATA / "adl-witness-reuse" / "plan"))
SMALL = [t for t in corpus_triples(CORPUS_ADL) + corpus_triples(CORPUS) if t.length <= 12]


def _questions(task: Task, atoms: Iterable[Atom]) -> list[Question]:
    """The questions about `atoms` before every step (both values: one is a fact of s_t)."""
    return [(Fact(a, a in state), t) for t, state in enumerate(task.states()[:-1])
            for a in sorted(atoms)]


def _same_answers(task: Task, monkeypatch: pytest.MonkeyPatch) -> None:
    """The plain search's answers to the questions about the atoms steps write (all static
    atoms fixed), and to those about each of a few static atoms (flipped alone), the
    superfluous steps, and decide_all's Decisions, on the specialised instance and on the
    whole one."""
    whole = instance_facts(task)
    deadline = Deadline(None)

    def specialise(flips: frozenset[Atom]) -> str:
        return instance_facts(task, flips=flips)

    static = sorted(fixed_values(task, ()))
    read = {f.atom for s in task.steps for f in s.literals()}
    chunks = [_questions(task, set(task.atoms) - set(static))]
    chunks += [_questions(task, [a]) for a in [a for a in static if a in read][:5]]
    for questions in chunks:
        assert (solver.decide(whole, questions, deadline, specialise=specialise)
                == solver.decide(whole, questions, deadline))
    steps = range(len(task.steps))
    assert (solver.omittable(specialise(frozenset()), steps, deadline)
            == solver.omittable(whole, steps, deadline))
    specialised = decide_all(task, whole)
    monkeypatch.setattr(demanders, "Specialised", lambda task, whole: lambda flips: whole)
    assert decide_all(task, whole) == specialised


@pytest.mark.parametrize("files", BUNDLED, ids=lambda files: files[0].parent.name)
def test_bundled_plans_answer_the_same_on_the_specialised_instance(files, monkeypatch) -> None:
    _same_answers(load(*files).task, monkeypatch)


@pytest.mark.parametrize("triple", SMALL, ids=lambda t: t.name)
def test_small_corpus_plans_answer_the_same_on_the_specialised_instance(triple,
                                                                       monkeypatch) -> None:
    _same_answers(load(triple.domain, triple.problem, triple.plan).task, monkeypatch)


def test_the_specialised_instance_keeps_only_what_a_run_can_change() -> None:
    """airport's conditional effects read static is-blocked facts: evaluated away, they leave
    few conditions; an atom in `flips` is kept wherever it is read."""
    folder = CORPUS_ADL / "airport-adl"
    if not folder.is_dir():
        pytest.skip("the ADL corpus is absent")
    task = load(folder / "domain.pddl", folder / "p01.pddl", folder / "p01.plan").task
    whole = instance_facts(task)
    none = instance_facts(task, flips=frozenset())
    assert instance_facts(task, flips=None) == whole
    assert len(none) < len(whole) / 2
    assert none.count("cond_pre(") < whole.count("cond_pre(") / 10
    read = re.search(r'cond_pre\(\d+,(?:pos|neg)\("(\(is-blocked [^"]*)"\)', whole)
    assert read is not None
    atom = next(a for a in task.atoms if str(a) == read.group(1))
    assert atom in fixed_values(task, frozenset())
    assert atom not in fixed_values(task, frozenset({atom}))
    kept = instance_facts(task, flips=frozenset({atom}))
    assert f'"{atom}"' in kept.replace(f'atom("{atom}")', "").replace(f'init("{atom}")', "")
    assert f'"{atom}"' not in none.replace(f'atom("{atom}")', "").replace(f'init("{atom}")', "")


def test_a_temporal_plans_instance_is_written_whole() -> None:
    """The temporal encodings read the happenings' conditions: their instance is not
    specialised, and every caller is handed the instance as written."""
    folder = EXAMPLES / "door-temporal"
    task = load(folder / "domain.pddl", folder / "problem.pddl", folder / "plan").task
    whole = instance_facts(task)
    assert instance_facts(task, flips=frozenset()) == whole
    assert Specialised(task, whole)(frozenset()) is whole
