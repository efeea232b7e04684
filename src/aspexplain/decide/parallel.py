"""Deciding in worker processes (`--jobs N`): the questions of different steps are independent.

The questions about step t (its demanders, whether it is superfluous) depend on the task and on
t alone, and every answer is exact. So the steps are shared out among N worker processes, each
share is decided by demanders.decide_all (with its own clingo), and the Decisions are merged:
their sets are unions, whatever the order the workers finish in, so a complete run decides the
same for every N, and the output is the same bytes. (The counts of Decisions.paths may differ,
as the witnesses reused differ from share to share; they are no part of what is decided.)

- Which plans. Each worker repeats what does not split: it starts an interpreter that imports
  aspexplain and clingo (0.08 s here), makes the runs, and grounds the instance for its own
  programs (on visitall p05, 763 steps and 3,360 atoms, that is 0.23 s of the 0.49 s that
  deciding takes in one process). What splits is the work per question, mostly the search,
  which grows with the steps; the grounding grows with the atoms. So only a plan of at least
  MIN_STEPS steps and at most ATOMS_PER_STEP atoms a step is shared out (termes p02-p05,
  blocks p07-p08, hanoi; not visitall p03 or p05, 1,472 and 3,360 atoms, where two workers
  took a third longer than one on the whole command). Any other is decided here, with
  nothing imported for the workers: a small plan's start-up does not grow.
- The shares. The steps are cut into blocks of BLOCK steps, dealt to the N workers in turn:
  worker k decides the questions of blocks k, k + N, ... A step's questions cost about as much
  as the run over the later steps, and neighbouring steps about alike, so the shares cost
  about the same; blocks rather than single steps keep a witness's neighbours in its share
  (reuse.py tries a witness on the steps just before its own), and steps dealt out one by one
  would give a plan that alternates two kinds of step (hanoi's smallest disk) one kind each.
  Each worker makes its own runs and grounds its own programs, once for its whole share:
  ranges handed out one after another would ground the instance again for each (on termes
  p04, decided in 8 ranges one after another, that cost half again the CPU of one).
- Processes. Each worker is a fresh interpreter (`python -c`, serve() below), started with
  SIGINT ignored, that reads its share from a pipe and writes what it decided back: not a
  fork of this process, whose threads and clingo state a fork would copy, and not
  multiprocessing, whose start methods leave a process of their own behind (the resource
  tracker, or the forkserver) until this one exits. Ctrl-C, which a terminal sends to the
  whole process group, interrupts this process alone, which then kills every worker and
  waits for it before KeyboardInterrupt goes on (exit 130, no process left behind). A worker
  whose parent is gone (killed) sees its input pipe close and ends at once.
- One progress bar. Each worker says how far it is, at most every PROGRESS_EVERY seconds;
  this process draws the mean of their shares done.
- The time limit. Each worker gets the deadline as it stands when the shares are handed out,
  as an end in time.monotonic (one clock for every process of the machine), less room for
  the links of the demanders it finds, counted as if every worker found as many: the room the
  caller's deadline (api.explain_task) keeps for the links and words after the search.
- Errors. What a worker raises is sent back and raised here (a TimeLimitError while the
  worker makes its runs, say), as in one process.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Container
from typing import Any

from aspexplain.deadline import SECONDS_PER_DEMANDER, Deadline
from aspexplain.decide.decided import Decisions
from aspexplain.decide.demanders import decide_all
from aspexplain.task.model import Task

MIN_STEPS = 300
ATOMS_PER_STEP = 2
BLOCK = 3
PROGRESS_EVERY = 0.2


def usable_cpus() -> int:
    """The CPUs this process may run on (os.process_cpu_count of Python 3.13)."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except (AttributeError, OSError):  # not Linux
        return os.cpu_count() or 1


def worth_workers(task: Task, jobs: int) -> bool:
    """Whether deciding the task in `jobs` workers is worth starting them."""
    n = len(task.steps)
    return jobs > 1 and n >= MIN_STEPS and len(task.atoms) <= ATOMS_PER_STEP * n


def shares(n: int, jobs: int) -> list[range | frozenset[int]]:
    """Steps 0..n-1 dealt to `jobs` workers in blocks of BLOCK (see above); none empty."""
    if n <= BLOCK:
        return [range(n)]
    return [frozenset(t for t in range(n) if (t // BLOCK) % jobs == k)
            for k in range(min(jobs, -(-n // BLOCK)))]


def merge(into: Decisions, part: Decisions) -> None:
    """Add what a range decided to what the others did."""
    into.demanders |= part.demanders
    into.superfluous_steps |= part.superfluous_steps
    into.undecided |= part.undecided
    into.undecided_steps |= part.undecided_steps
    into.unexamined_steps |= part.unexamined_steps
    into.paths.update(part.paths)


def decide_jobs(task: Task, instance: str, jobs: int, shortcuts: bool = True,
                deadline: Deadline | None = None,
                progress: Callable[[int, int], None] = lambda done, total: None,
                decisions: Decisions | None = None) -> Decisions:
    """decide_all, in `jobs` worker processes when the task is worth them (worth_workers);
    the same Decisions (but for their paths) either way."""
    deadline = deadline or Deadline(None)
    decisions = Decisions() if decisions is None else decisions
    if not worth_workers(task, jobs):
        return decide_all(task, instance, shortcuts, deadline, progress, decisions)
    import pickle
    import time

    parts = shares(len(task.steps), jobs)
    left = deadline.left()
    end = None if left is None else time.monotonic() + left
    workers: list[_Process] = []
    try:
        for steps in parts[1:]:
            workers.append(_Process.start(pickle.dumps(
                (task, instance, shortcuts, end, deadline.seconds, len(parts), steps),
                pickle.HIGHEST_PROTOCOL)))
        pipes = _Pipes(workers)
        here = [0.0]

        def report() -> None:
            progress(int(1000 * (here[0] + sum(w.share for w in workers)) / len(parts)), 1000)

        def progress_here(done: int, total: int) -> None:
            here[0] = done / max(total, 1)
            pipes.read(0.0)
            report()

        # this process decides the first share itself, meanwhile: a worker fewer to start
        decide_all(task, instance, shortcuts, _Sharing(deadline, len(parts), decisions),
                   progress_here, decisions, parts[0])
        here[0] = 1.0
        while pipes.read(None):
            report()
        for worker in workers:
            assert worker.result is not None
            merge(decisions, worker.result)
    finally:
        for worker in workers:
            worker.stop()
    return decisions


class _Sharing(Deadline):
    """The caller's deadline, less room for the links of the demanders the other workers
    find, counted as if each found as many as this process has."""

    def __init__(self, inner: Deadline, parts: int, decisions: Decisions) -> None:
        super().__init__(None)
        self.seconds, self.end = inner.seconds, inner.end
        self.inner, self.others, self.decisions = inner, parts - 1, decisions

    def left(self) -> float | None:
        left = self.inner.left()
        if left is None:
            return None
        others = SECONDS_PER_DEMANDER * self.others * len(self.decisions.demanders)
        return left - min(others, 0.8 * (self.seconds or 0))


_LENGTH = 8  # bytes of the length before each message on a pipe


class _Process:
    """One worker: its process, and the messages read from it so far."""

    def __init__(self, process: Any) -> None:
        self.process = process
        self.buffer = b""
        self.share = 0.0
        self.result: Decisions | None = None

    @classmethod
    def start(cls, job: bytes) -> _Process:
        import os
        import signal
        import subprocess
        import sys
        from pathlib import Path

        # the child imports this package from where this process did
        root = str(Path(__file__).resolve().parents[2])
        path = os.environ.get("PYTHONPATH")
        env = {**os.environ, "PYTHONPATH": root if not path else root + os.pathsep + path}
        process = subprocess.Popen(
            [sys.executable, "-c", "from aspexplain.decide.parallel import serve; serve()"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env,
            # ignored from the start (an ignored signal stays so across exec): Ctrl-C is
            # this process's to handle, see the module docstring
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
        assert process.stdin is not None
        process.stdin.write(len(job).to_bytes(_LENGTH, "big") + job)
        process.stdin.flush()  # stdin stays open: its end tells the worker this process ended
        return cls(process)

    def take(self, data: bytes) -> None:
        """Read the messages in `data`: progress ("p"), the result ("r"), an error ("e")."""
        import pickle

        self.buffer += data
        while len(self.buffer) >= _LENGTH:
            size = int.from_bytes(self.buffer[:_LENGTH], "big")
            if len(self.buffer) < _LENGTH + size:
                return
            kind, value = pickle.loads(self.buffer[_LENGTH:_LENGTH + size])
            self.buffer = self.buffer[_LENGTH + size:]
            if kind == "p":
                self.share = value
            elif kind == "r":
                self.result = value
            else:
                raise value

    def stop(self) -> None:
        """Kill the worker if it still runs, and wait for it."""
        process = self.process
        if process.poll() is None:
            process.kill()
        process.wait()
        for stream in (process.stdin, process.stdout):
            stream.close()


class _Pipes:
    """The workers' pipes, read as their messages come."""

    def __init__(self, workers: list[_Process]) -> None:
        import selectors

        self.selector = selectors.DefaultSelector()
        for worker in workers:
            self.selector.register(worker.process.stdout, selectors.EVENT_READ, worker)
        self.open = len(workers)

    def read(self, timeout: float | None) -> int:
        """Read what has come within `timeout` seconds (None: until something comes); the
        number of workers still to answer."""
        import os

        if not self.open:
            return 0
        for key, _ in self.selector.select(timeout):
            worker = key.data
            data = os.read(key.fileobj.fileno(), 1 << 16)  # type: ignore[union-attr]
            if data:
                worker.take(data)
                continue
            self.selector.unregister(key.fileobj)
            self.open -= 1
            if worker.result is None:
                raise RuntimeError(f"a worker process ended with exit code "
                                   f"{worker.process.wait()} before it answered: a bug in "
                                   "aspexplain, or the process was killed")
        if not self.open:
            self.selector.close()
        return self.open


def serve() -> None:
    """A worker's life: read its share on stdin, decide it, write what it decided to stdout
    (the messages _Process.take reads), and end when stdin closes."""
    import contextlib
    import os
    import pickle
    import sys
    import threading
    import time

    stdin, stdout = sys.stdin.buffer, sys.stdout.buffer
    lock = threading.Lock()

    def send(kind: str, value: object) -> None:
        message = pickle.dumps((kind, value), pickle.HIGHEST_PROTOCOL)
        with lock:
            try:
                stdout.write(len(message).to_bytes(_LENGTH, "big") + message)
                stdout.flush()
            except OSError:  # the parent is gone or stopping (Ctrl-C): nobody to tell
                os._exit(0)

    def watch() -> None:
        stdin.read()  # only the end comes: the parent is gone (or done), so is this worker
        os._exit(0)

    try:
        header = stdin.read(_LENGTH)
        size = int.from_bytes(header, "big")
        data = stdin.read(size)
        if len(header) < _LENGTH or len(data) < size:
            os._exit(0)  # the parent stopped while sending the share (Ctrl-C): end quietly
        task, instance, shortcuts, end, seconds, jobs, steps = pickle.loads(data)
        threading.Thread(target=watch, daemon=True).start()
        sent = [time.monotonic()]

        def progress(done: int, total: int) -> None:
            now = time.monotonic()
            if now - sent[0] >= PROGRESS_EVERY:
                sent[0] = now
                send("p", done / max(total, 1))

        send("r", _decide_share(task, instance, shortcuts, end, seconds, jobs, steps, progress))
    except Exception as error:
        try:
            pickle.loads(pickle.dumps(error))
        except Exception:
            error = RuntimeError(f"{type(error).__name__}: {error}")
        send("e", error)
    with contextlib.suppress(OSError):
        stdout.flush()
    os._exit(0)


def _decide_share(task: Task, instance: str, shortcuts: bool, end: float | None,
                  seconds: float | None, jobs: int, steps: Container[int],
                  progress: Callable[[int, int], None]) -> Decisions:
    """What a worker decides of its share, by `end` (time.monotonic), leaving room for the
    links of the demanders all `jobs` find (the module docstring)."""
    decisions = Decisions()
    limit = Deadline(None)
    limit.seconds, limit.end = seconds, end
    cap = 0.8 * (seconds or 0)
    deadline = limit.reserving(
        lambda: min(SECONDS_PER_DEMANDER * jobs * len(decisions.demanders), cap))
    decide_all(task, instance, shortcuts, deadline, progress, decisions, steps)
    return decisions


def decide_on_cluster(task: Task, instance: str, scheduler: str, jobs: int | None,
                      shortcuts: bool = True, deadline: Deadline | None = None,
                      progress: Callable[[int, int], None] = lambda done, total: None,
                      decisions: Decisions | None = None) -> Decisions:
    """decide_jobs on the workers of a Dask cluster (`--scheduler tcp://HOST:8786`): the same
    shares, one task each, `jobs` of them (None: one a thread of the cluster's workers); the
    same Decisions. A plan not worth sharing out (worth_workers) is decided here, and the
    scheduler is not even asked. Each worker needs aspexplain, of this version, installed.
    The time limit goes as the seconds left, which the worker counts from when it starts
    the task on its own clock: the machines' clocks need not agree."""
    deadline = deadline or Deadline(None)
    decisions = Decisions() if decisions is None else decisions
    if not worth_workers(task, jobs or 2):
        return decide_all(task, instance, shortcuts, deadline, progress, decisions)
    try:
        import distributed
    except ImportError:  # checked with the options (cli/usage.py); the API says it here
        from aspexplain.errors import UsageError

        raise UsageError("--scheduler needs the dask extra: pip install 'aspexplain[dask]'"
                         ) from None
    try:
        _refuse_refused(scheduler)
        client = distributed.Client(scheduler, timeout=10)
    except (OSError, TimeoutError, ValueError, TypeError) as error:
        raise OSError(f"cannot reach the Dask scheduler at {scheduler}: {error}") from None
    try:
        threads = sum(client.nthreads().values())
        parts = shares(len(task.steps), jobs or max(threads, 1))
        left = deadline.left()
        futures = [client.submit(_decide_remote, task, instance, shortcuts, left,
                                 deadline.seconds, len(parts), steps, pure=False)
                   for steps in parts]
        try:
            for done, future in enumerate(distributed.as_completed(futures), 1):
                merge(decisions, future.result())
                progress(done, len(parts))
        except BaseException:
            client.cancel(futures)
            raise
    finally:
        client.close()
    return decisions


def _refuse_refused(scheduler: str) -> None:
    """ConnectionRefusedError when nothing listens at a tcp:// or tls:// scheduler's port:
    distributed.Client tries again and again until its timeout (10 s) before it says so,
    where the machine has answered at once. Any other outcome is left to the client (a host
    that does not answer, a name it resolves otherwise)."""
    import socket

    from distributed.comm import parse_address, parse_host_port

    protocol, where = parse_address(scheduler)
    if protocol not in ("tcp", "tls"):
        return
    host, port = parse_host_port(where, default_port=8786)
    try:
        socket.create_connection((host, port), timeout=1.0).close()
    except ConnectionRefusedError:
        raise
    except OSError:
        return


def _decide_remote(task: Task, instance: str, shortcuts: bool, left: float | None,
                   seconds: float | None, jobs: int, steps: Container[int]) -> Decisions:
    """A share, on a Dask worker: `left` seconds from now on its own clock."""
    import time

    end = None if left is None else time.monotonic() + left
    return _decide_share(task, instance, shortcuts, end, seconds, jobs, steps,
                         lambda done, total: None)
