"""--jobs N: the demanders of a large plan decided in worker processes (decide/parallel.py).

The output is the same bytes for every N; a small plan starts no worker; a share of the steps
decided alone is what the whole plan's decision says of those steps; bad values are one line
and exit 2; --timeout holds; Ctrl-C ends the run and every worker (exit 130), and a worker
whose parent was killed ends too.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from aspexplain.decide import parallel
from aspexplain.decide.decided import Decisions
from aspexplain.decide.demanders import decide_all
from aspexplain.solve.instance import instance_facts
from aspexplain.task.sources import load
from conftest import (
    CORPUS,
    CORPUS_LARGE,
    CORPUS_TEMPORAL,
    EXAMPLES,
    REPO,
    corpus_triples,
    process_group,
    run_cli,
    temporal_triples,
)

# plans that start workers (parallel.worth_workers), of a few seconds each
SHARED = ["blocks/p07", "termes/p02"]


def _paths(name: str, corpus: Path = CORPUS) -> list[str]:
    domain = name.split("/")[0]
    return [str(corpus / domain / "domain.pddl"), str(corpus / f"{name}.pddl"),
            str(corpus / f"{name}.plan")]


def needs(corpus: Path) -> pytest.MarkDecorator:
    return pytest.mark.skipif(not corpus_triples(corpus), reason=f"no corpus at {corpus}")


@needs(CORPUS)
@pytest.mark.parametrize("name", SHARED)
def test_jobs_2_writes_the_same_bytes_as_jobs_1(name: str) -> None:
    paths = _paths(name)
    assert parallel.worth_workers(load(*paths).task, 2), "the plan must start workers"
    one = run_cli("explain", *paths, "--format", "json", "--jobs", "1")
    assert one.returncode == 0, one.stderr
    for jobs in ("2", "3"):
        many = run_cli("explain", *paths, "--format", "json", "--jobs", jobs)
        assert (many.returncode, many.stdout, many.stderr) == (0, one.stdout, one.stderr), jobs


@needs(CORPUS)
def test_report_and_why_are_the_same_with_workers(tmp_path: Path) -> None:
    paths = _paths("termes/p02")
    pages = []
    for jobs in ("1", "2"):
        page = tmp_path / f"{jobs}.html"
        done = run_cli("report", *paths, "-o", str(page), "--jobs", jobs)
        assert done.returncode == 0, done.stderr
        pages.append(page.read_bytes())
    assert pages[0] == pages[1]
    answers = [run_cli("why", *paths, "5", "--format", "json", "--jobs", jobs)
               for jobs in ("1", "2")]
    assert answers[0].returncode == 0, answers[0].stderr
    assert answers[0].stdout == answers[1].stdout


def _task(name: str) -> tuple[object, str]:
    return _task_of(_paths(name))


def _task_of(paths: list[str]) -> tuple[object, str]:
    task = load(*paths).task
    return task, instance_facts(task)


@needs(CORPUS)
@pytest.mark.parametrize("name", ["blocks/p04", "depot/p03", "logistics/p03", "termes/p01",
                                  "rovers/p04", "visitall/p02"])
@pytest.mark.parametrize("jobs", [2, 3, 5])
def test_the_shares_decided_alone_add_up_to_the_whole_decision(name: str, jobs: int) -> None:
    # differential: each share of the steps decided on its own (as a worker does, without
    # processes here) says of its steps what the whole plan's decision says
    task, instance = _task(name)
    whole = decide_all(task, instance)  # type: ignore[arg-type]
    parts = parallel.shares(len(task.steps), jobs)  # type: ignore[attr-defined]
    assert sorted(t for part in parts for t in part) == list(range(len(task.steps)))  # type: ignore[attr-defined]
    merged = Decisions()
    for part in parts:
        parallel.merge(merged, decide_all(task, instance, steps=part))  # type: ignore[arg-type]
    assert merged == whole
    assert whole.demanders and not whole.undecided


@needs(CORPUS)
def test_decide_jobs_in_workers_equals_one_process() -> None:
    task, instance = _task("termes/p02")
    whole = decide_all(task, instance)  # type: ignore[arg-type]
    shown: list[tuple[int, int]] = []
    shared = parallel.decide_jobs(task, instance, 2,  # type: ignore[arg-type]
                                  progress=lambda done, total: shown.append((done, total)))
    assert shared == whole
    assert shown and all(0 <= done <= total for done, total in shown)


def test_shares_deal_every_step_once_in_blocks() -> None:
    for n in (1, 2, 3, 4, 7, 100, 301):
        for jobs in (1, 2, 3, 8):
            parts = parallel.shares(n, jobs)
            steps = sorted(t for part in parts for t in part)
            assert steps == list(range(n)), (n, jobs)
            assert all(part for part in parts) and len(parts) <= jobs


def test_a_small_plan_starts_no_worker(monkeypatch: pytest.MonkeyPatch,
                                       capsys: pytest.CaptureFixture[str]) -> None:
    from aspexplain.cli import main

    def refuse(job: bytes) -> None:
        raise AssertionError("a worker was started for a small plan")

    monkeypatch.setattr(parallel._Process, "start", staticmethod(refuse))
    assert main(["explain", str(EXAMPLES / "coke"), "--jobs", "8"]) == 0
    assert main(["explain", str(EXAMPLES / "coke")]) == 0
    out = capsys.readouterr().out
    assert out.count("\n") > 2


@pytest.mark.parametrize("value", ["0", "-1", "two", "1.5", ""])
@pytest.mark.parametrize("command", ["explain", "report", "why"])
def test_a_bad_jobs_value_is_one_line_and_exit_2(command: str, value: str) -> None:
    extra = ["0"] if command == "why" else []
    done = run_cli(command, str(EXAMPLES / "coke"), *extra, "--jobs", value)
    assert done.returncode == 2
    assert done.stdout == ""
    assert done.stderr.count("\n") == 1 and "--jobs" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr


@needs(CORPUS_LARGE)
def test_timeout_holds_across_workers() -> None:
    import json

    paths = _paths("hanoi/p01", CORPUS_LARGE)
    done = run_cli("explain", *paths, "--format", "json", "--jobs", "2", "--timeout", "3")
    assert done.returncode == 3, done.stderr
    undecided = json.loads(done.stdout)["undecided"]
    assert undecided["facts"] or undecided["steps"]
    assert "time limit of 3 s" in done.stderr


def _start_with_workers() -> subprocess.Popen[str]:
    """aspexplain on hanoi p01 with 2 jobs, in a process group of its own, once its worker
    runs (the group holds more than the one process)."""
    child = subprocess.Popen([sys.executable, "-m", "aspexplain", "explain",
                              *_paths("hanoi/p01", CORPUS_LARGE), "--jobs", "2"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                             cwd=REPO, start_new_session=True)
    for _ in range(600):  # polls until the worker is there: the test waits, it does not time
        if len(process_group(child.pid)) > 1:
            return child
        if child.poll() is not None:
            break
        time.sleep(0.1)
    child.kill()
    pytest.fail("no worker process was started")


linux_only = pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")


@linux_only
@needs(CORPUS_LARGE)
def test_ctrl_c_ends_the_run_and_its_workers_exit_130() -> None:
    child = _start_with_workers()
    time.sleep(0.5)  # well into the search
    os.killpg(child.pid, signal.SIGINT)  # as a terminal does: the whole group
    _, err = child.communicate(timeout=120)
    assert (child.returncode, err) == (130, "aspexplain: interrupted\n")
    assert process_group(child.pid) == []


@linux_only
@needs(CORPUS_LARGE)
def test_a_worker_whose_parent_is_killed_ends() -> None:
    child = _start_with_workers()
    child.kill()
    child.communicate(timeout=120)
    for _ in range(600):
        if not process_group(child.pid):
            break
        time.sleep(0.1)
    assert process_group(child.pid) == []


# the largest plans of ../shared/corpus-temporal (51, 47 and 40 steps): under MIN_STEPS, so the
# tests below lower the threshold to share them out
TEMPORAL = ["zenotravel-time-simple/p04", "satellite-time-simple/p07", "rovers-time-simple/p05"]
needs_temporal = pytest.mark.skipif(not temporal_triples(), reason=f"no temporal corpus at "
                                    f"{CORPUS_TEMPORAL}")


@pytest.fixture
def share_everything(monkeypatch: pytest.MonkeyPatch) -> list[int]:
    """Every plan worth workers (the threshold is read in this process, which deals the shares
    out); the number of workers started, as they are."""
    started: list[int] = []
    start = parallel._Process.start

    def counted(job: bytes) -> parallel._Process:
        started.append(1)
        return start(job)

    monkeypatch.setattr(parallel, "MIN_STEPS", 1)
    monkeypatch.setattr(parallel, "ATOMS_PER_STEP", 10**9)
    monkeypatch.setattr(parallel._Process, "start", staticmethod(counted))
    return started


def _in_process(*argv: str) -> tuple[int, str, str]:
    import contextlib
    import io

    from aspexplain.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([*argv])
    return code, out.getvalue(), err.getvalue()


@needs_temporal
@pytest.mark.parametrize("name", TEMPORAL)
def test_a_temporal_plan_shared_out_writes_the_same_bytes(name: str,
                                                          share_everything: list[int]) -> None:
    """A worker gets the task itself (pickled), its durative steps and timeline included, as
    validated here with --epsilon: it decides its share of that task, never reading or
    validating again, so --epsilon needs no passing on and cannot be lost on the way."""
    paths = _paths(name, CORPUS_TEMPORAL)
    one = _in_process("explain", *paths, "--format", "json", "--jobs", "1")
    assert one[0] == 0, one
    assert not share_everything
    for extra in (["--jobs", "2"], ["--jobs", "3", "--epsilon", "0.001"]):
        assert _in_process("explain", *paths, "--format", "json", *extra) == one, extra
    assert len(share_everything) == 1 + 2  # one worker for --jobs 2, two for --jobs 3
    why = [_in_process("why", *paths, "2", "--format", "json", "--jobs", jobs)
           for jobs in ("1", "2")]
    assert why[0][0] == 0 and why[0] == why[1]


@needs_temporal
@pytest.mark.parametrize("name", TEMPORAL)
def test_a_temporal_plans_shares_decided_alone_add_up(name: str) -> None:
    task, instance = _task_of(_paths(name, CORPUS_TEMPORAL))
    assert task.temporal  # type: ignore[attr-defined]
    whole = decide_all(task, instance)  # type: ignore[arg-type]
    merged = Decisions()
    for part in parallel.shares(len(task.steps), 2):  # type: ignore[attr-defined]
        parallel.merge(merged, decide_all(task, instance, steps=part))  # type: ignore[arg-type]
    assert merged == whole
    assert whole.demanders and not whole.undecided
