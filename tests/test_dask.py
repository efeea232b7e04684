"""--scheduler: the step shares decided on a Dask cluster (issue 24, item 2), here a
LocalCluster of two worker processes; skipped without the dask extra (`distributed`)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from conftest import CORPUS, CORPUS_TEMPORAL, EXAMPLES, corpus_triples, run_cli, temporal_triples

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def scheduler() -> Iterator[str]:
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        yield cluster.scheduler_address


def _paths(name: str) -> list[str]:
    domain = name.split("/")[0]
    return [str(CORPUS / domain / "domain.pddl"), str(CORPUS / f"{name}.pddl"),
            str(CORPUS / f"{name}.plan")]


@pytest.mark.skipif(not corpus_triples(), reason=f"no IPC corpus at {CORPUS}")
@pytest.mark.parametrize("name", ["blocks/p07"])
def test_a_cluster_of_two_workers_writes_the_same_bytes(name: str, scheduler: str) -> None:
    from aspexplain.decide.parallel import worth_workers
    from aspexplain.task.sources import load

    assert worth_workers(load(*_paths(name)).task, 2), "the plan must go to the cluster"
    alone = run_cli("explain", *_paths(name), "--format", "json", "--jobs", "1")
    assert alone.returncode == 0
    for extra in ([], ["--jobs", "3"]):
        shared = run_cli("explain", *_paths(name), "--format", "json", "--scheduler",
                         scheduler, *extra)
        assert (shared.returncode, shared.stdout, shared.stderr) == (0, alone.stdout,
                                                                    alone.stderr), extra


def test_a_small_plan_does_not_need_the_cluster(scheduler: str) -> None:
    done = run_cli("explain", str(EXAMPLES / "coke"), "--scheduler", scheduler)
    assert (done.returncode, done.stdout) == (0, run_cli("explain", str(EXAMPLES / "coke")).stdout)


@pytest.mark.skipif(not corpus_triples(), reason=f"no IPC corpus at {CORPUS}")
def test_an_unreachable_scheduler_is_one_line_and_exit_74() -> None:
    done = run_cli("explain", *_paths("termes/p02"), "--scheduler", "tcp://127.0.0.1:9")
    assert done.returncode == 74 and done.stdout == ""
    assert done.stderr.count("\n") == 1
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:9" in done.stderr


def test_without_the_extra_scheduler_is_refused_before_reading(
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    import importlib.util

    from aspexplain.cli import main

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *rest: None if name == "distributed" else real(name, *rest))
    code = main(["explain", str(EXAMPLES / "nowhere"), "--scheduler", "tcp://127.0.0.1:8786"])
    assert code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "pip install 'aspexplain[dask]'" in err


@pytest.mark.skipif(not corpus_triples(), reason=f"no IPC corpus at {CORPUS}")
def test_batch_sends_each_triples_shares_to_the_cluster(scheduler: str, tmp_path) -> None:  # type: ignore[no-untyped-def]
    listing = tmp_path / "triples.txt"
    listing.write_text(" ".join(_paths("termes/p02")) + "\n", encoding="utf-8")
    out = tmp_path / "out"
    done = run_cli("batch", str(listing), "--out", str(out), "--scheduler", scheduler)
    assert done.returncode == 0, done.stderr
    alone = run_cli("explain", *_paths("termes/p02"), "--format", "json", "--jobs", "1")
    # a list's absolute paths name the triple inside --out, never beside the input
    written = out / f"{CORPUS / 'termes' / 'p02'}.json".lstrip("/")
    assert written.read_text(encoding="utf-8") == alone.stdout
    assert not (CORPUS / "termes" / "p02.json").exists()


@pytest.mark.skipif(not temporal_triples(), reason=f"no temporal corpus at {CORPUS_TEMPORAL}")
def test_a_temporal_plan_on_the_cluster_writes_the_same_bytes(
        scheduler: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """zenotravel-time-simple p04 (51 durative steps), shared out with the threshold lowered
    in this process, which deals the shares: each task holds the temporal task itself."""
    import contextlib
    import io

    from aspexplain.cli import main
    from aspexplain.decide import parallel

    def run(*argv: str) -> tuple[int, str, str]:
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main([*argv])
        return code, out.getvalue(), err.getvalue()

    folder = CORPUS_TEMPORAL / "zenotravel-time-simple"
    paths = [str(folder / name) for name in ("domain.pddl", "p04.pddl", "p04.plan")]
    alone = run("explain", *paths, "--format", "json", "--jobs", "1")
    assert alone[0] == 0
    monkeypatch.setattr(parallel, "MIN_STEPS", 1)
    monkeypatch.setattr(parallel, "ATOMS_PER_STEP", 10**9)
    sent: list[int] = []
    real = distributed.Client.submit

    def submit(self, *args, **kwargs):  # type: ignore[no-untyped-def]
        sent.append(1)
        return real(self, *args, **kwargs)

    monkeypatch.setattr(distributed.Client, "submit", submit)
    shared = run("explain", *paths, "--format", "json", "--scheduler", scheduler,
                 "--epsilon", "0.001")
    assert shared == alone
    assert len(sent) == 2  # a share for each of the cluster's two threads
