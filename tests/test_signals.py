"""Ctrl-C at any moment of a run, start-up included, ends it with one line and exit 130.

SIGINT is sent at several delays after `main` has begun: its first act is `import signal`,
which an audit hook (installed by a `sitecustomize`) reports through a pipe. Every import of
weight (argparse, the API, clingo) comes after that point, inside `main`'s handling. Before it
run only Python's start-up, runpy or pip's console-script wrapper, and the package's and
`aspexplain.cli.run`'s own few lines, which import nothing but `aspexplain.exitcodes`; waiting for
the marker keeps the test deterministic when the machine is loaded. For the signal that must
find the run still starting, the hook also holds the child there until the signal has been
sent: on a loaded machine the test itself could otherwise be kept from running until the child
had finished.
"""

from __future__ import annotations

import os
import select
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import EXAMPLES, REPO

sys.path.insert(0, str(REPO / "benchmarks"))
from families import random_3cnf, sat_reduction

INTERRUPTED = "aspexplain: interrupted\n"
HOOK = """import os
import sys

_fd = os.environ.pop("ASPEXPLAIN_TEST_READY_FD", None)
_hold = os.environ.pop("ASPEXPLAIN_TEST_HOLD_FD", None)


def _ready(event, args):
    global _fd, _hold
    if _fd is not None and event == "import" and args[0] == "signal":
        ready, _fd = int(_fd), None
        os.write(ready, b"r")
        os.close(ready)
        if _hold is not None:
            # wait until the test has sent its signal (it closes the pipe then): the
            # KeyboardInterrupt leaves from here, at main's `import signal`, at any speed
            hold, _hold = int(_hold), None
            os.read(hold, 1)
            os.close(hold)


sys.addaudithook(_ready)
"""

def _as_from_a_terminal() -> None:
    """In the child before it starts: SIGINT as a terminal's shell leaves it. A test run in the
    background of a non-interactive shell (`pytest &`) has SIGINT ignored, which its children
    would inherit, and a signal sent during start-up, before `main` sets its handler, would be
    lost."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _interrupt(command: list[str], delay: float, hook: Path,
               hold: bool = False) -> subprocess.CompletedProcess[str]:
    """Run `command`, send it SIGINT `delay` seconds after its `main` began, and return how it
    ended. With `hold`, the child waits at that point until the signal has been sent, so the
    signal finds it there however slow the machine or late this process is scheduled."""
    read, write = os.pipe()
    held, release = os.pipe() if hold else (-1, -1)
    env = {**os.environ, "PYTHONPATH": str(hook), "ASPEXPLAIN_TEST_READY_FD": str(write)}
    if hold:
        env["ASPEXPLAIN_TEST_HOLD_FD"] = str(held)
    try:
        child = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True, cwd=REPO, env=env,
                                 pass_fds=(write, held) if hold else (write,),
                                 preexec_fn=_as_from_a_terminal)
    finally:
        os.close(write)
        if hold:
            os.close(held)
    try:
        try:
            # bounded: a child that never imports signal would block on its full stdout pipe
            started = select.select([read], [], [], 60)[0] and os.read(read, 1) == b"r"
        finally:
            os.close(read)
        if not started:
            child.kill()
            child.communicate()
            pytest.fail("main never began (no `import signal` within 60 s)")
        time.sleep(delay)
        child.send_signal(signal.SIGINT)
    finally:
        if hold:
            os.close(release)  # the signal is on its way (or the child is killed): let it go on
    out, err = child.communicate(timeout=120)
    return subprocess.CompletedProcess(command, child.returncode, out, err)


@pytest.fixture()
def hook(tmp_path: Path) -> Path:
    (tmp_path / "sitecustomize.py").write_text(HOOK)
    return tmp_path


def _commands() -> dict[str, list[str]]:
    script = shutil.which("aspexplain", path=str(Path(sys.executable).parent))
    assert script is not None
    return {"module": [sys.executable, "-m", "aspexplain"], "script": [script]}


@pytest.mark.parametrize("entry", ["module", "script"])
def test_sigint_during_start_up_is_one_line_exit_130(entry: str, hook: Path) -> None:
    command = [*_commands()[entry], "explain", str(EXAMPLES / "door")]
    finished = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    outcomes = []
    for delay in (0.0, 0.002, 0.005, 0.01, 0.02, 0.04, 0.07, 0.1, 0.15, 0.25):
        # the first signal is sent while the child is held at the start of main; the later ones
        # land wherever the run has got to, so either outcome is right for them
        result = _interrupt(command, delay, hook, hold=delay == 0.0)
        assert "Traceback" not in result.stderr, (delay, result.stderr)
        if result.returncode == 0:  # done before the signal came
            assert (result.stdout, result.stderr) == (finished, ""), delay
        else:
            assert (result.returncode, result.stderr) == (130, INTERRUPTED), (delay,
                                                                              result.stderr)
        outcomes.append(result.returncode)
    assert outcomes[0] == 130, "the first signal, at once, must find the run still starting"


def test_sigint_while_clingo_searches_is_one_line_exit_130(hook: Path, tmp_path: Path) -> None:
    problem = sat_reduction(random_3cnf(60, 4.26, 1), 60)  # about 10 s of search today
    folder = tmp_path / "sat"
    folder.mkdir()
    for name, text in (("domain.pddl", problem.domain), ("problem.pddl", problem.problem),
                       ("plan", problem.plan)):
        (folder / name).write_text(text)
    for delay in (0.6, 1.2):
        result = _interrupt([sys.executable, "-m", "aspexplain", "explain", str(folder)], delay,
                            hook)
        assert "Traceback" not in result.stderr
        if result.returncode != 0:
            assert (result.returncode, result.stderr) == (130, INTERRUPTED)


def test_an_interrupt_python_cannot_raise_still_ends_the_run_in_one_line() -> None:
    # a Ctrl-C inside an import lock's weakref callback reaches sys.unraisablehook instead of
    # main; it must end the run the same way, not print "Exception ignored" and go on
    check = ("import sys\nfrom types import SimpleNamespace\n"
             "from aspexplain.cli import run as cli\n"
             "cli.on_unraisable(SimpleNamespace(exc_value=KeyboardInterrupt()))\n"
             "print('went on')\n")
    result = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True)
    assert (result.returncode, result.stdout, result.stderr) == (130, "", INTERRUPTED)


def test_an_interrupt_inside_a_call_clingo_makes_into_python_stops_the_solve() -> None:
    # clingo calls Python during a solve (each model, and the statistics at its end); a
    # KeyboardInterrupt raised there made clingo end the process ("going to terminate",
    # exit 1). The Ctrl-C lands in such a call here, at the statistics, every time.
    check = ("import os, signal, clingo\nfrom aspexplain.cli import run as cli\n"
             "from aspexplain.solve import solver\n"
             "signal.signal(signal.SIGINT, cli.on_interrupt)\n"
             "control = clingo.Control(['0'])\n"
             "control.add('base', [], '{a; b}.')\n"
             "control.ground([('base', [])])\n"
             "def ctrl_c(step, accumulated):\n"
             "    os.kill(os.getpid(), signal.SIGINT)\n"
             "try:\n"
             "    solver.solve_here(control, on_statistics=ctrl_c)\n"
             "except KeyboardInterrupt:\n"
             "    print('interrupted')\n")
    result = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True)
    assert (result.returncode, result.stdout, result.stderr) == (0, "interrupted\n", "")


def test_an_interrupt_wrapped_while_a_class_is_made_is_exit_130(
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    """Python 3.11 wraps an exception raised while a class is made (an Enum's members are
    made by __set_name__) in a RuntimeError: a Ctrl-C while an import defines an Enum came out
    as an internal error, exit 70 (seen once in a loaded run of the start-up test)."""
    import aspexplain.cli.run as cli

    class Member:
        def __set_name__(self, owner: type, name: str) -> None:
            raise KeyboardInterrupt  # as the SIGINT handler raises it there

    def made_during_an_import(arguments: object) -> int:
        class Defined:  # its making is interrupted
            member = Member()
        return 0

    monkeypatch.setattr(cli, "_run", made_during_an_import)
    code = cli.main(["explain", str(EXAMPLES / "door")])
    assert (code, capsys.readouterr().err) == (130, INTERRUPTED)
