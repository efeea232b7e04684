"""The progress line (show/progress.py, drawn by tqdm): on a terminal only, once the run has
taken its delay, naming each phase; never on a redirected, piped, closed or failing standard
error, and nothing at all without tqdm.

The terminal is real where it matters: the CLI runs with its standard error on a
pseudo-terminal (pty), and ASPEXPLAIN_PROGRESS_AFTER=0 draws the line from the start instead
of after a second, so nothing here depends on how fast the machine is.
"""

from __future__ import annotations

import io
import os
import pty
import select
import subprocess
import sys
from pathlib import Path

import pytest

from aspexplain.show import progress as progress_module
from aspexplain.show.progress import Progress
from conftest import EXAMPLES, REPO

DOOR = EXAMPLES / "door"
COKE = EXAMPLES / "coke"

pytest.importorskip("tqdm", reason="the progress line needs tqdm (a runtime dependency)")


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


class _GoneTerminal(_Terminal):
    """A terminal that went away after the first write."""

    def __init__(self) -> None:
        super().__init__()
        self.writes = 0

    def write(self, text: str) -> int:
        self.writes += 1
        if self.writes > 1:
            raise OSError(5, "Input/output error")
        return super().write(text)


@pytest.fixture
def at_once(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ASPEXPLAIN_PROGRESS_AFTER", "0")
    monkeypatch.setattr(progress_module, "DRAW_EVERY_SECONDS", 0.0)


def test_a_terminal_gets_each_phase_and_the_bar_then_a_cleared_line(at_once: None) -> None:
    terminal = _Terminal()
    with Progress(terminal) as progress:
        with progress.phase("reading"):
            pass
        with progress.phase("deciding"):
            progress(5, 10)
    drawn = terminal.getvalue()
    assert "aspexplain: reading" in drawn
    assert "aspexplain: deciding" in drawn and " 50%|" in drawn
    assert drawn.endswith("\r")  # tqdm's leave=False: the line is wiped at the end
    assert drawn.rsplit("\r", 2)[-2].strip() == ""


def test_nothing_is_drawn_before_the_delay(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("ASPEXPLAIN_PROGRESS_AFTER", "3600")
    terminal = _Terminal()
    with Progress(terminal) as progress, progress.phase("deciding"):
        progress(5, 10)
    assert terminal.getvalue() == ""


def test_no_line_off_a_terminal_or_without_tqdm(at_once: None,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    pipe = io.StringIO()  # isatty() is False: a file, a pipe
    with Progress(pipe) as progress, progress.phase("deciding"):
        progress(5, 10)
    assert pipe.getvalue() == ""
    assert not Progress(pipe).enabled
    monkeypatch.setattr(progress_module, "_tqdm", lambda: None)  # the extra not installed
    terminal = _Terminal()
    with Progress(terminal) as progress, progress.phase("deciding"):
        progress(5, 10)
    assert terminal.getvalue() == ""


def test_a_terminal_that_fails_stops_the_line_not_the_run(at_once: None) -> None:
    terminal = _GoneTerminal()
    with Progress(terminal) as progress:
        for phase in ("reading", "grounding", "deciding"):
            with progress.phase(phase, total=4):
                for done in range(5):
                    progress(done, 4)
    assert terminal.writes >= 2  # it tried, failed once, and then wrote no more


def _on_a_pty(*args: str, cwd: Path = REPO) -> tuple[int, str, bytes]:
    """Run the CLI with standard error on a pseudo-terminal and stdout on a pipe: the exit
    code, stdout, and every byte the terminal received."""
    main, other = pty.openpty()
    env = {**os.environ, "ASPEXPLAIN_PROGRESS_AFTER": "0"}
    child = subprocess.Popen([sys.executable, "-m", "aspexplain", *args], cwd=cwd, env=env,
                             stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=other)
    os.close(other)
    received = b""
    while True:
        ready, _, _ = select.select([main], [], [], 1.0)
        if ready:
            try:
                chunk = os.read(main, 65536)
            except OSError:  # EIO: the child closed its end
                break
            if not chunk:
                break
            received += chunk
        elif child.poll() is not None:
            break
    assert child.stdout is not None
    stdout = child.stdout.read().decode()
    child.wait(timeout=600)
    os.close(main)
    return child.returncode, stdout, received


@pytest.mark.parametrize(("args", "phases"), [
    (["explain", str(DOOR)], ["reading", "grounding", "validating", "deciding", "links",
                              "words", "writing"]),
    (["report", str(DOOR), "-o", "{tmp}/door.html"],
     ["reading", "grounding", "deciding", "links", "words", "writing"]),
    (["why", str(DOOR), "1"], ["reading", "grounding", "deciding", "witnesses", "words",
                               "writing"]),
    (["minimize", str(COKE)], ["reading", "grounding", "minimizing", "writing"]),
], ids=["explain", "report", "why", "minimize"])
def test_the_cli_names_every_phase_on_a_terminal(args: list[str], phases: list[str],
                                                 tmp_path: Path) -> None:
    args = [arg.replace("{tmp}", str(tmp_path)) for arg in args]
    code, stdout, received = _on_a_pty(*args)
    assert code == 0, received
    piped = subprocess.run([sys.executable, "-m", "aspexplain", *args], cwd=REPO,
                           capture_output=True, text=True, check=False, timeout=600)
    assert stdout == piped.stdout  # the line goes to the terminal, never into the output
    text = received.decode()
    shown = [phase for phase in phases if f"aspexplain: {phase} " in text]
    assert shown == phases, text
    assert text.endswith("\r")  # and the line is cleared at the end


def test_redirected_or_piped_stderr_gets_no_line(tmp_path: Path) -> None:
    env = {**os.environ, "ASPEXPLAIN_PROGRESS_AFTER": "0"}
    log = tmp_path / "stderr.txt"
    with log.open("w") as redirected:
        to_file = subprocess.run([sys.executable, "-m", "aspexplain", "explain", str(DOOR)],
                                 cwd=REPO, env=env, stdout=subprocess.PIPE, stderr=redirected,
                                 text=True, check=False, timeout=600)
    assert to_file.returncode == 0
    assert log.read_text() == ""
    piped = subprocess.run([sys.executable, "-m", "aspexplain", "report", str(DOOR)], cwd=REPO,
                           env=env, capture_output=True, text=True, check=False, timeout=600)
    assert piped.returncode == 0
    assert piped.stderr == ""
    assert (DOOR / "expected.txt").read_text() == to_file.stdout
