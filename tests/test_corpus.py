"""Real IPC plans: every one validates; on the short ones the ASP equals the brute force."""

from __future__ import annotations

import pytest

from aspexplain.api import explain_task
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from conftest import Triple, corpus_triples, needs_corpus
from reference import assert_agrees

BRUTE_FORCE_MAX_STEPS = 21  # steps: rovers p03 (22) alone took 30 s
TRIPLES = corpus_triples()
SHORT = [t for t in TRIPLES if t.length <= BRUTE_FORCE_MAX_STEPS]


@needs_corpus()
@pytest.mark.parametrize("triple", TRIPLES, ids=lambda t: t.name)
def test_corpus_plan_validates(triple: Triple) -> None:
    loaded = load(triple.domain, triple.problem, triple.plan)
    final = validate(loaded.task, loaded.plan_name)
    assert len(loaded.task.steps) == triple.length
    assert final == loaded.task.states()[-1]


@needs_corpus()
@pytest.mark.parametrize("triple", SHORT, ids=lambda t: t.name)
def test_corpus_links_equal_brute_force(triple: Triple) -> None:
    task = load(triple.domain, triple.problem, triple.plan).task
    explanation = explain_task(task)
    assert_agrees(explanation, task)
