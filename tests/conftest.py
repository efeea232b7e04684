"""Shared paths and helpers: the examples, the IPC corpus (optional), running the CLI."""

from __future__ import annotations

import compileall
import logging
import os
import signal
import subprocess
import sys
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, TypeVar

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis.strategies import SearchStrategy

from aspexplain.decide.decided import PATHS, Decisions

# reference.assert_agrees asserts for the tests: let pytest show what differs, as in a test
pytest.register_assert_rewrite("reference")

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"
DATA = Path(__file__).resolve().parent / "data"
CORPUS = Path(os.environ.get("ASPEXPLAIN_CORPUS", REPO.parent / "shared" / "corpus"))
CORPUS_LARGE = Path(os.environ.get("ASPEXPLAIN_CORPUS_LARGE",
                                   REPO.parent / "shared" / "corpus-large"))
CORPUS_ADL = Path(os.environ.get("ASPEXPLAIN_CORPUS_ADL", REPO.parent / "shared" / "corpus-adl"))
CORPUS_TEMPORAL = Path(os.environ.get("ASPEXPLAIN_CORPUS_TEMPORAL",
                                      REPO.parent / "shared" / "corpus-temporal"))


@dataclass(frozen=True)
class Triple:
    """One corpus entry: domain, problem and plan files, and the plan's length."""

    name: str
    domain: Path
    problem: Path
    plan: Path
    length: int


def corpus_triples(corpus: Path = CORPUS) -> list[Triple]:
    """Every triple listed in a corpus index; empty when the corpus is absent."""
    index = corpus / "INDEX.tsv"
    if not index.is_file():
        return []
    triples = []
    for line in index.read_text().splitlines()[1:]:
        domain, problem, plan, length, *_ = line.split("\t")
        triples.append(Triple(problem.removesuffix(".pddl"), corpus / domain / "domain.pddl",
                              corpus / problem, corpus / plan, int(length)))
    return triples


def temporal_triples(corpus: Path = CORPUS_TEMPORAL) -> list[Triple]:
    """Every triple of the temporal corpus (its INDEX.tsv has named columns)."""
    index = corpus / "INDEX.tsv"
    if not index.is_file():
        return []
    rows = [line.split("\t") for line in index.read_text().splitlines()]
    names = rows[0]
    triples = []
    for row in rows[1:]:
        entry = dict(zip(names, row, strict=True))
        triples.append(Triple(entry["plan_file"].removesuffix(".plan"),
                              corpus / entry["domain_file"], corpus / entry["problem"],
                              corpus / entry["plan_file"], int(entry["n_actions"])))
    return triples


def process_group(pgid: int) -> list[int]:
    """The live processes of a process group (Linux: /proc), for the tests that stop a run
    with Ctrl-C and check that no worker is left."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[2]) == pgid and fields[0] != "Z":
                found.append(int(entry.name))
    return found


def needs_corpus() -> pytest.MarkDecorator:
    return pytest.mark.skipif(not corpus_triples(), reason=f"no IPC corpus at {CORPUS}")


def run_cli(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    """Run aspexplain as a user would, in a fresh interpreter."""
    return subprocess.run([sys.executable, "-m", "aspexplain", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=600, check=False)


@pytest.fixture(autouse=True)
def no_clingo_messages(caplog: pytest.LogCaptureFixture) -> Iterator[None]:
    """clingo's warnings (undefined atoms, unsafe variables) are bugs of ours: fail on them."""
    caplog.set_level(logging.WARNING, logger="aspexplain.clingo")
    yield
    messages = [r.getMessage() for r in caplog.records if r.name == "aspexplain.clingo"]
    assert not messages, f"clingo reported: {messages}"


@pytest.fixture(autouse=True)
def sigint_left_as_it_was() -> Iterator[None]:
    """A test (or the code it calls in this process) that left SIGINT ignored would make a
    later test's children start with Ctrl-C ignored (test_signals.py): fail the test that
    did it, not the one that finds it."""
    handler = signal.getsignal(signal.SIGINT)
    yield
    assert signal.getsignal(signal.SIGINT) == handler, "SIGINT's handler was left changed"


T = TypeVar("T")


class PathsTaken:
    """Which ways of settling questions (decisions.PATHS) a property test's random cases
    took: a property test is only as good as the code paths its cases reach."""

    reports: ClassVar[list[str]] = []  # one line per test, printed at the end of the run

    def __init__(self, name: str) -> None:
        self.name = name
        self.cases = 0
        self.by_path: dict[str, int] = {}

    def add(self, decisions: Decisions) -> None:
        """Count one case: each path that settled at least one of its questions."""
        self.cases += 1
        for path in PATHS:
            if decisions.paths[path]:
                self.by_path[path] = self.by_path.get(path, 0) + 1

    def check(self, plans: SearchStrategy[T], body: Callable[[T, Decisions], None],
              max_examples: int, *examples: T) -> None:
        """Run `body(plan, decisions)` as a property test over `plans` (and `examples`
        first), and count the paths of each case from the Decisions it filled."""

        def case(plan: T) -> None:
            decisions = Decisions()
            body(plan, decisions)
            self.add(decisions)

        # the same source in every test: without this, a derandomized run (hypothesis's ci
        # profile, CI=true) would draw the same cases for each of them, as it seeds by digest
        case._hypothesis_internal_add_digest = self.name.encode()  # type: ignore[attr-defined]
        for plan in reversed(examples):
            case = example(plan)(case)
        settings(max_examples=max_examples, deadline=None,
                 suppress_health_check=[HealthCheck.too_slow])(given(plans)(case))()

    def require(self, *paths: str) -> None:
        """Report the counts; fail unless every one of `paths` was taken by some case."""
        counts = ", ".join(f"{p} {self.by_path.get(p, 0)}" for p in PATHS)
        PathsTaken.reports.append(f"{self.name}: {self.cases} cases; cases per path: {counts}")
        missed = [p for p in paths if not self.by_path.get(p)]
        assert not missed, f"no random case reached {missed}: {counts}"


@pytest.fixture
def paths_taken(request: pytest.FixtureRequest) -> PathsTaken:
    return PathsTaken(request.node.name)


def pytest_configure(config: pytest.Config) -> None:
    """Compile the package once, for every Python the tests start.

    Many tests run the CLI in a fresh interpreter, as a user would. Where
    PYTHONDONTWRITEBYTECODE is set (as on this workplace's machines), no run keeps the bytecode
    it compiles, so each compiled the whole package again: 0.28 s a run of coke's `explain`
    against 0.12 s from bytecode. The controller compiles it into a cache outside the tree
    (PYTHONPYCACHEPREFIX, so nothing is written beside the sources) before pytest-xdist starts
    its workers; they and every process they start inherit the variable and read from there."""
    if hasattr(config, "workerinput"):  # an xdist worker: the controller did it
        return
    user = getattr(os, "getuid", lambda: "")()
    prefix = Path(tempfile.gettempdir()) / f"aspexplain-tests-pycache-{user}"
    os.environ["PYTHONPYCACHEPREFIX"] = str(prefix)
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    sys.pycache_prefix = str(prefix)  # where compileall writes, and this process reads
    compileall.compile_dir(REPO / "src", quiet=1)


def pytest_sessionfinish(session: pytest.Session) -> None:
    """Under pytest-xdist (the README's `-n auto`), a worker hands its reports to the
    controller, which prints them: without this they were lost with the worker."""
    workeroutput = getattr(session.config, "workeroutput", None)
    if workeroutput is not None:
        workeroutput["paths_taken"] = list(PathsTaken.reports)


@pytest.hookimpl(optionalhook=True)  # an xdist hook: unknown when xdist is not installed
def pytest_testnodedown(node: object, error: object) -> None:
    PathsTaken.reports.extend(getattr(node, "workeroutput", {}).get("paths_taken", []))


def pytest_terminal_summary(terminalreporter: pytest.TerminalReporter) -> None:
    if PathsTaken.reports:
        terminalreporter.section("paths taken by the random cases")
        for line in sorted(PathsTaken.reports):
            terminalreporter.write_line(line)


def run_commands_in(folder: Path, commands: list[str]) -> list[str]:
    """Run each shell command in `folder` as a reader of the docs would (this Python's
    aspexplain and clingo on the PATH); each must succeed. Their outputs, in order."""
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    outputs = []
    for command in commands:
        result = subprocess.run(["bash", "-c", f"set -o pipefail; {command}"], cwd=folder,
                                env=env, capture_output=True, text=True, check=False)
        assert result.returncode == 0, (command, result.stderr)
        outputs.append(result.stdout)
    return outputs
