"""../shared/corpus-large: STRIPS plans of 1,500 to 10,000 steps (INDEX.tsv). Each validates,
and is explained under a time limit, with a paragraph for every step; skipped when the folder
is absent (users will not have it). `python benchmarks/run.py --only large` times them."""

from __future__ import annotations

import pytest

from aspexplain.api import explain_task
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from conftest import CORPUS_LARGE, Triple, corpus_triples

# each domain's first and last (longest) plan: the ones between repeat the same check at a
# size in between (all of them: `python benchmarks/run.py --only large`)
TRIPLES = [t for t in corpus_triples(CORPUS_LARGE)
           if t.name.endswith("/p01") or t.name in ("hanoi/p03", "visitall/p04")]
TIME_LIMIT = 5.0  # seconds of search per triple; what is left is listed as undecided


@pytest.mark.skipif(not TRIPLES, reason=f"no large corpus at {CORPUS_LARGE}")
@pytest.mark.parametrize("triple", TRIPLES, ids=lambda t: t.name)
def test_large_plan_validates_and_every_step_is_explained(triple: Triple) -> None:
    loaded = load(triple.domain, triple.problem, triple.plan)
    assert len(loaded.task.steps) == triple.length
    validate(loaded.task, loaded.plan_name)
    explanation = explain_task(loaded.task, timeout=TIME_LIMIT)
    steps = [entry.step for entry in explanation.explanations if entry.action != "goal"]
    assert steps == list(range(triple.length))
    assert all(entry.text for entry in explanation.explanations)
    if not explanation.complete:
        assert explanation.undecided or explanation.unexamined_steps or \
            explanation.undecided_steps
