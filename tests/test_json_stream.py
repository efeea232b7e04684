"""`--format json` is written as it is made (issue 26, class 5): the links come one at a time
from the link groups, so a plan that re-produces one fact thousands of times (2,000 toggles:
2 million links, 3.8 GB when spelled out) is written in the memory of its groups.

The text must stay byte for byte what the whole structure gave: each test here compares the
streamed text with json.dumps of the structure as it was built before streaming (spelled out
by a copy of the old `Explanation.links`), and checks that writing never asks for `links`.
"""

from __future__ import annotations

import json
import sys
from typing import Any
from unittest import mock

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import aspexplain
from aspexplain.cli import run as cli
from aspexplain.explanation import (
    GOAL,
    INIT,
    Consumer,
    Explanation,
    Link,
    LinkGroup,
    StepExplanation,
    _consumer_key,
)
from aspexplain.show import jsontext
from aspexplain.show.render import to_json, write_json, write_plan_explainer
from aspexplain.task.sources import load
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.summary import summarize
from conftest import EXAMPLES, REPO

sys.path.insert(0, str(REPO / "benchmarks"))
import families

# (folder, problem file) of every example
EXAMPLE_RUNS = [("coke", "problem.pddl"), ("proxemics", "problem.pddl"),
                ("chair", "hallway.pddl"), ("chair", "out-of-office.pddl"),
                ("door", "problem.pddl"), ("drinks", "problem.pddl"), ("lamp", "problem.pddl"),
                ("tidy", "problem.pddl")]


def _old_links(explanation: Explanation) -> tuple[Link, ...]:
    """`Explanation.links` as it was before streaming: every link, then sorted per consumer."""
    by_consumer: dict[Consumer, list[Link]] = {}
    for group in explanation.link_groups:
        by_consumer.setdefault(group.consumer, []).extend(group.links())
    ordered = sorted(by_consumer, key=_consumer_key)
    return tuple(link for consumer in ordered
                 for link in sorted(by_consumer[consumer], key=Link.sort_key))


def _old_entry_json(entry: StepExplanation) -> dict[str, Any]:
    """`StepExplanation.to_json()` as it was before streaming."""
    sentences = []
    for sentence in entry.sentences:
        links = [{"type": link.kind, "fact": link.fact, "consumer": link.consumer,
                  "producers": list(link.producers),
                  **({"static": True} if link.static else {})} if isinstance(link, LinkGroup)
                 else {"fact": link.fact, "consumer": link.consumer,
                       "producers": [link.producer]}
                 for link in sentence.links]
        sentences.append({"text": sentence.text, "links": links,
                          "referents": list(sentence.referents)})
    return {"step": entry.step, "action": entry.action, "text": entry.text,
            "sentences": sentences}


def _old_json(explanation: Explanation) -> dict[str, Any]:
    """`Explanation.to_json()` as it was before streaming: a dict of lists."""
    data: dict[str, Any] = {"plan": list(explanation.plan)}
    if not explanation.causal_only:
        data["links"] = [link.to_json() for link in _old_links(explanation)]
    data["causal_links"] = [link.to_json() for link in explanation.causal_links]
    if not explanation.causal_only:
        data["demanders"] = [demander.to_json() for demander in explanation.demanders]
        data["superfluous_steps"] = list(explanation.superfluous_steps)
    if not explanation.complete:
        data["undecided"] = {
            "facts": [demander.to_json() for demander in explanation.undecided],
            "steps": list(explanation.unexamined_steps),
            "superfluous": list(explanation.undecided_steps),
        }
    data["explanations"] = [_old_entry_json(entry) for entry in explanation.explanations]
    return data


def _old_plan_explainer(explanation: Explanation) -> dict[str, Any]:
    """The --format plan-explainer structure as it was: rows from the old links, D then E."""
    links = _old_links(explanation)
    goal = len(explanation.plan)

    def row(link: Link) -> list[Any]:
        producer = ([-1, "Init"] if link.producer == INIT
                    else [link.producer, explanation.plan[int(link.producer)].lower()])
        consumer = ([goal, "Goal"] if link.consumer == GOAL
                    else [link.consumer, explanation.plan[int(link.consumer)].lower()])
        return [*producer, link.fact.lower(), *consumer]

    data: dict[str, Any] = {
        "D-LINKS": [row(link) for link in links if link.kind == "D"],
        "E-LINKS": [row(link) for link in links if link.kind == "E"],
        "VERBALIZATION": {f"ACTION{e.step}": e.text for e in explanation.explanations
                          if e.action != "goal"},
    }
    if not explanation.complete:
        data["UNDECIDED"] = {
            "facts": [{"fact": d.fact.lower(), "step": d.step} for d in explanation.undecided],
            "steps": list(explanation.unexamined_steps),
            "superfluous": list(explanation.undecided_steps),
        }
    return data


def _standard(data: Any) -> str:
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


def _written(write: Any, *args: Any) -> tuple[str, int]:
    """The text a streaming writer hands on, and in how many pieces."""
    pieces: list[str] = []
    write(*args, pieces.append)
    return "".join(pieces), len(pieces)


def _toggles(n: int) -> Explanation:
    problem = families.toggles(n)
    return aspexplain.explain(problem.domain, problem.problem, problem.plan)


_TOGGLES = (families.toggles(40).domain, families.toggles(40).problem, families.toggles(40).plan)


def _cases() -> list[tuple[str, Explanation]]:
    cases = [(f"{folder}/{problem}", aspexplain.explain(
        EXAMPLES / folder / "domain.pddl", EXAMPLES / folder / problem, EXAMPLES / folder / "plan"))
        for folder, problem in EXAMPLE_RUNS]
    return [*cases, ("toggles-40", aspexplain.explain(*_TOGGLES))]


CASES = _cases()


@pytest.mark.parametrize(("name", "explanation"), CASES, ids=[name for name, _ in CASES])
def test_streamed_json_is_the_old_structure_dumped(name: str, explanation: Explanation) -> None:
    want = _standard(_old_json(explanation))
    entries = explanation.explanations
    with mock.patch.object(jsontext, "_SPILL", 16):  # many pieces even for a small example
        text, pieces = _written(write_json, explanation, entries, None)
    assert text == want
    assert pieces > 1
    assert to_json(explanation, entries) == want
    assert _standard(explanation.to_json()) == want  # the API's dict is unchanged too
    assert explanation.links == _old_links(explanation)
    assert [entry.to_json() for entry in entries] == want_entries(explanation)


def want_entries(explanation: Explanation) -> list[dict[str, Any]]:
    return [_old_entry_json(entry) for entry in explanation.explanations]


@pytest.mark.parametrize(("name", "explanation"), CASES, ids=[name for name, _ in CASES])
def test_streamed_summary_and_causal_words_are_the_old_structure(
        name: str, explanation: Explanation) -> None:
    """--summary and --links causal: the summary's sentences (thousands of groups, for a
    repeated plan) and the causal paragraphs stream as they dumped."""
    folder, _, problem = name.partition("/")
    task = (load(*(EXAMPLES / folder / f for f in ("domain.pddl", problem, "plan"))).task
            if problem else load(*_TOGGLES).task)
    summary = summarize(explanation, task, Lexicon())
    want = {**_old_json(explanation), "explanations": [
        _old_entry_json(entry) for entry in explanation.causal_explanations],
        "summary": _old_entry_json(summary)}
    with mock.patch.object(jsontext, "_SPILL", 16):
        text, _ = _written(write_json, explanation, explanation.causal_explanations, summary)
    assert text == _standard(want)


@pytest.mark.parametrize(("name", "explanation"), CASES, ids=[name for name, _ in CASES])
def test_streamed_plan_explainer_is_the_old_structure_dumped(name: str,
                                                            explanation: Explanation) -> None:
    with mock.patch.object(jsontext, "_SPILL", 16):
        text, _ = _written(write_plan_explainer, explanation, explanation.explanations)
    assert text == _standard(_old_plan_explainer(explanation))


def test_causal_only_and_undecided_stream_as_before() -> None:
    explanation = _toggles(6)
    causal = explanation._replace(causal_only=True, link_groups=())
    cut = explanation._replace(undecided=explanation.demanders[:1], unexamined_steps=(2,))
    for case in (causal, cut):
        assert _written(write_json, case, case.explanations, None)[0] == _standard(
            _old_json(case))


def test_groups_not_in_plan_order_are_still_sorted() -> None:
    """Groups made by hand may list their steps in any order: the links come out sorted."""
    groups = (LinkGroup("D", "(p)", 5, True, (3, 1)), LinkGroup("E", "(a)", 5, False, (4, 0)),
              LinkGroup("E", "(q)", GOAL, False, (2, 0, 1)), LinkGroup("E", "(a)", 2, True, ()))
    explanation = Explanation(plan=("(x)",) * 6, link_groups=groups, causal_links=(),
                              demanders=(), superfluous_steps=())
    assert tuple(explanation.iter_links()) == _old_links(explanation)
    assert [(link.consumer, link.producer) for link in explanation.iter_links()] == [
        (2, INIT), (5, INIT), (5, 0), (5, 1), (5, 3), (5, 4), (GOAL, 0), (GOAL, 1), (GOAL, 2)]


class _Unspelled(Explanation):
    """An explanation whose spelled-out links must not be asked for."""

    @property  # type: ignore[override]
    def links(self) -> tuple[Link, ...]:
        raise AssertionError("Explanation.links was spelled out")


def test_json_of_a_repeated_plan_never_spells_out_the_links() -> None:
    explanation = _Unspelled(*_toggles(60))
    with pytest.raises(AssertionError, match="spelled out"):
        _ = explanation.e_links  # the guard works
    text, pieces = _written(write_json, explanation, explanation.explanations, None)
    assert pieces > 1  # handed on as it was made, not as one string
    links = json.loads(text)["links"]
    assert len(links) == sum(len(group.producers) for group in explanation.link_groups)
    assert len(links) > 60 * 59 // 2  # quadratic: (on) demands each toggle from every earlier
    _written(write_plan_explainer, explanation, explanation.explanations)


@pytest.mark.parametrize("extra", [[], ["--why"], ["--summary"], ["--format", "plan-explainer"],
                                   ["--order", "e-first"], ["--step", "3"]])
def test_the_command_line_writes_json_without_spelling_out_the_links(
        tmp_path: Any, capsys: pytest.CaptureFixture[str], extra: list[str]) -> None:
    """The whole `explain --format json` run, words included, in this process, with `links`
    made to fail: only the groups are read."""
    problem = families.toggles(30)
    for name, text in (("domain.pddl", problem.domain), ("problem.pddl", problem.problem),
                       ("plan", problem.plan)):
        (tmp_path / name).write_text(text)

    def refuse(self: Explanation) -> tuple[Link, ...]:
        raise AssertionError("Explanation.links was spelled out")

    with mock.patch.object(Explanation, "links", property(refuse)):
        code = cli.main(["explain", str(tmp_path), "--format", "json", *extra])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "internal error" not in err
    assert json.loads(out)


SCALARS = st.none() | st.booleans() | st.integers() | st.text()
VALUES = st.recursive(SCALARS, lambda inner: st.lists(inner)
                      | st.dictionaries(st.text(), inner), max_leaves=20)


def _as_iterators(value: Any, flags: list[bool]) -> Any:
    """`value` with some of its lists (as `flags` say, in turn) made iterators."""
    if isinstance(value, dict):
        return {key: _as_iterators(item, flags) for key, item in value.items()}
    if isinstance(value, list):
        items = [_as_iterators(item, flags) for item in value]
        return iter(items) if flags and flags.pop() else items
    return value


@settings(max_examples=60, deadline=None)
@given(VALUES, st.lists(st.booleans(), max_size=40), st.integers(1, 8))
def test_iterators_write_as_lists(data: Any, flags: list[bool], spill: int) -> None:
    with mock.patch.object(jsontext, "_SPILL", spill):
        pieces: list[str] = []
        jsontext.write(_as_iterators(data, list(flags)), pieces.append)
        assert "".join(pieces) == _standard(data)
        assert jsontext.dumps(_as_iterators(data, list(flags))) == _standard(data)
