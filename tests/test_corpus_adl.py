"""../shared/corpus-adl: IPC ADL domains with Fast Downward plans (INDEX.tsv; design-adl.md).
Every triple validates; the short ones are explained exactly as the brute force explains them,
and those of middling length are explained completely. Skipped when the folder is absent
(users will not have it); `python benchmarks/run.py --only corpus-adl` times every triple."""

from __future__ import annotations

import pytest

from aspexplain.api import explain_task
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from conftest import CORPUS_ADL, Triple, corpus_triples
from reference import assert_agrees

TRIPLES = corpus_triples(CORPUS_ADL)
BRUTE_FORCE_MAX_STEPS = 9  # the reference searches subsequences; 10 steps took 35 s, longer minutes
EXPLAINED_MAX_STEPS = 30  # the longer ones are the benchmark's, to keep the suite short
needs_corpus_adl = pytest.mark.skipif(not TRIPLES, reason=f"no ADL corpus at {CORPUS_ADL}")


@needs_corpus_adl
@pytest.mark.parametrize("triple", TRIPLES, ids=lambda t: t.name)
def test_adl_corpus_plan_validates(triple: Triple) -> None:
    loaded = load(triple.domain, triple.problem, triple.plan)
    final = validate(loaded.task, loaded.plan_name)
    assert len(loaded.task.steps) == triple.length
    assert final == loaded.task.states()[-1]


@needs_corpus_adl
@pytest.mark.parametrize("triple", [t for t in TRIPLES if t.length <= BRUTE_FORCE_MAX_STEPS],
                         ids=lambda t: t.name)
def test_adl_corpus_links_equal_brute_force(triple: Triple) -> None:
    task = load(triple.domain, triple.problem, triple.plan).task
    explanation = explain_task(task)
    assert_agrees(explanation, task)


@needs_corpus_adl
@pytest.mark.parametrize("triple", [t for t in TRIPLES
                                    if BRUTE_FORCE_MAX_STEPS < t.length <= EXPLAINED_MAX_STEPS],
                         ids=lambda t: t.name)
def test_adl_corpus_plan_is_explained_completely(triple: Triple) -> None:
    task = load(triple.domain, triple.problem, triple.plan).task
    explanation = explain_task(task)
    assert explanation.complete
    steps = [entry.step for entry in explanation.explanations if entry.action != "goal"]
    assert steps == list(range(triple.length))
    assert explanation.links
