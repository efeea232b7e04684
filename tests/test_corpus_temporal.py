"""../shared/corpus-temporal: IPC PDDL 2.1 problems with up-tamer and up-aries plans, valid
under VAL (design-temporal.md). Every plan validates and is explained completely, from the
command line as a user would; the short ones exactly as the brute-force reference of
section 4 explains them. Skipped when the folder is absent (users will not have it);
`python benchmarks/run.py --only temporal` times every triple against `--links causal`."""

from __future__ import annotations

import json

import pytest

from aspexplain.api import explain_task
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from conftest import CORPUS_TEMPORAL, Triple, run_cli, temporal_triples
from reference import assert_agrees_temporal

TRIPLES = temporal_triples()
BRUTE_FORCE_MAX_STEPS = 9  # the reference tries every subset of the later steps (10: 45 s)
# the domains whose short plans are checked against the reference, 10 s each: overlapping
# actions and invariants (match-cellar), a duration from a static function (driverlog-time),
# concurrent rovers; the other domains' agreement is the differential test's and witnesses'
BRUTE_FORCE_DOMAINS = ("match-cellar", "driverlog-time", "rovers-time-simple")
needs_corpus_temporal = pytest.mark.skipif(
    not TRIPLES, reason=f"no temporal corpus at {CORPUS_TEMPORAL}")


@needs_corpus_temporal
@pytest.mark.parametrize("triple", TRIPLES, ids=lambda t: t.name)
def test_temporal_plan_validates_and_is_explained_completely(triple: Triple) -> None:
    result = run_cli("explain", str(triple.domain), str(triple.problem), str(triple.plan),
                     "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert "undecided" not in data
    assert len(data["schedule"]) == len(data["plan"]) == triple.length
    assert data["explanations"] and all(e["text"] for e in data["explanations"])
    # every link names the snaps it joins: a step's producer snap, a consumer's snap
    for link in data["links"]:
        if link["producer"] != "init":
            assert link["producer_snap"] in ("start", "end")
        if link["consumer"] != "goal":
            assert link["consumer_snap"] in ("start", "over all", "end")


@needs_corpus_temporal
@pytest.mark.parametrize("triple", [t for t in TRIPLES if t.length <= BRUTE_FORCE_MAX_STEPS
                                    and t.name.split("/")[0] in BRUTE_FORCE_DOMAINS],
                         ids=lambda t: t.name)
def test_short_temporal_plans_equal_brute_force(triple: Triple) -> None:
    loaded = load(triple.domain, triple.problem, triple.plan)
    validate(loaded.task, loaded.plan_name)
    assert_agrees_temporal(explain_task(loaded.task), loaded.task)
