"""`aspexplain batch INPUT... --out DIR`: explain many triples in one call (issue 24, item 3).

An INPUT is a folder tree laid out as ../shared/corpus (`DOMAIN/domain.pddl` beside `pNN.pddl`
and `pNN.plan`; a folder with domain.pddl and no such pairs is one FOLDER triple, as explain
reads it), an index (`INDEX.tsv` with the columns domain, problem, plan_file, and domain_file
when the domain is not DOMAIN/domain.pddl; or a folder that holds one), or a list: a text file
of one triple a line (DOMAIN PROBLEM PLAN, or one FOLDER; relative to the list's folder; `#`
starts a comment).

Each triple, sequential or temporal, is explained by `aspexplain explain --format json --jobs
1` (with the batch's --timeout, --max-input-mb, --scheduler and --epsilon) in a process of its
own (`--jobs` of them at a time), so a failing triple is its exit code and one line, never the
end of the batch, and its CPU time and peak memory are the operating system's accounting of
that process. Its JSON goes to DIR/NAME.json (NAME: the triple's path under its INPUT, such as
termes/p04), with `--report` its HTML report to DIR/NAME.html (a second process, `aspexplain
report`), and its row to DIR/summary.csv and DIR/summary.jsonl as soon as it is done: triple,
steps, links, D-links, E-links, causal links, superfluous steps, complete, CPU seconds, peak
MB, error. When the batch ends the two summaries are rewritten in the order of the triples,
so that they do not depend on which finished first. `--resume` skips the triples that have a
row already; without it, a DIR that holds a summary is refused.
"""

from __future__ import annotations

import sys

from aspexplain.exitcodes import EXIT_BAD_INPUT, EXIT_OK, EXIT_TIMEOUT

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    import argparse
    import subprocess
    from collections.abc import Callable
    from pathlib import Path
    from typing import IO

COLUMNS = ("triple", "steps", "links", "d_links", "e_links", "causal_links",
           "superfluous_steps", "complete", "cpu_seconds", "peak_mb", "error")
SUMMARY = "summary"


class Triple:
    """One triple of the batch: its name, and the inputs `explain` takes for it."""

    def __init__(self, name: str, inputs: list[str]) -> None:
        self.name = name
        self.inputs = inputs


def check_usage(arguments: argparse.Namespace) -> None:
    """What batch refuses before it reads anything: no --out, or a --out with a summary
    already and no --resume."""
    from pathlib import Path

    error = arguments.command_parser.error
    if not arguments.out:
        error("--out DIR is required: the folder for the JSON files and the summary")
    out = Path(arguments.out)
    if out.exists() and not out.is_dir():
        error(f"--out {arguments.out} is not a folder")
    if (out / f"{SUMMARY}.jsonl").exists() and not arguments.resume:
        error(f"--out {arguments.out} holds a batch already: --resume goes on with it, "
              "or give another folder")


def triples(inputs: list[str]) -> list[Triple]:
    """The triples of the inputs, in order; a name met again gets a suffix (#2, ...)."""
    from pathlib import Path

    from aspexplain.errors import InputError, Location

    found: list[Triple] = []
    for given in inputs:
        path = Path(given)
        if path.is_dir():
            found += _index(path / "INDEX.tsv") if (path / "INDEX.tsv").is_file() else _tree(path)
        elif path.is_file() and path.suffix == ".tsv":
            found += _index(path)
        elif path.is_file():
            found += _listed(path)
        else:
            raise InputError("is not there: give a folder, an INDEX.tsv or a list of triples",
                             Location(given))
    seen: dict[str, int] = {}
    for triple in found:
        triple.name = _relative(triple.name)
        seen[triple.name] = seen.get(triple.name, 0) + 1
        if seen[triple.name] > 1:
            triple.name += f"#{seen[triple.name]}"
    return found


def _relative(name: str) -> str:
    """A name as a path inside --out: no root, no '..' (a list may name /abs/p01.pddl)."""
    from pathlib import PurePath

    parts = [part for part in PurePath(name).parts
             if part not in ("..", ".") and part != PurePath(name).anchor]
    return "/".join(parts) or "triple"


def _index(index: Path) -> list[Triple]:
    from aspexplain.errors import InputError, Location

    lines = index.read_text(encoding="utf-8").splitlines()
    header = lines[0].split("\t") if lines else []
    if header[:3] != ["domain", "problem", "plan_file"]:
        raise InputError("is not an index: its first line must start with the columns "
                         "domain, problem, plan_file", Location(str(index), 1))
    root = index.parent
    column = header.index("domain_file") if "domain_file" in header else None
    listed = []
    for line in lines[1:]:
        if line.strip():
            cells = line.split("\t")
            domain, problem, plan = cells[:3]
            domain_file = (root / cells[column] if column is not None and len(cells) > column
                           else root / domain / "domain.pddl")
            listed.append(Triple(problem.removesuffix(".pddl"),
                                 [str(domain_file), str(root / problem), str(root / plan)]))
    return listed


def _tree(root: Path) -> list[Triple]:
    """The triples of a folder tree (see the module docstring)."""
    listed = []
    for domain in sorted(root.rglob("domain.pddl")):
        folder = domain.parent
        name = folder.relative_to(root).as_posix()
        name = root.resolve().name if name == "." else name
        pairs = [problem for problem in sorted(folder.glob("*.pddl"))
                 if problem.name != "domain.pddl" and problem.with_suffix(".plan").is_file()]
        if not pairs:
            listed.append(Triple(name, [str(folder)]))
        for problem in pairs:
            listed.append(Triple(f"{name}/{problem.stem}", [str(domain), str(problem),
                                        str(problem.with_suffix(".plan"))]))
    return listed


def _listed(path: Path) -> list[Triple]:
    from aspexplain.errors import InputError, Location

    listed = []
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        if len(words) not in (1, 3):
            raise InputError(f"holds {len(words)} names: a line is DOMAIN PROBLEM PLAN or "
                             "one FOLDER", Location(str(path), number))
        files = [str(path.parent / word) for word in words]
        name = words[0] if len(words) == 1 else words[1]
        listed.append(Triple(name.removesuffix(".pddl").rstrip("/"), files))
    return listed


class Row:
    """What one triple's processes gave: its summary row."""

    def __init__(self, triple: Triple) -> None:
        self.values: dict[str, object] = dict.fromkeys(COLUMNS)  # None: not known
        self.values["triple"] = triple.name
        self.cpu = 0.0
        self.peak_mb = 0
        self.code = EXIT_OK


class Running:
    """The children that run now; once `stop` is called, none is started any more."""

    def __init__(self) -> None:
        import threading

        self.lock = threading.Lock()
        self.processes: set[subprocess.Popen[bytes]] = set()
        self.stopped = False

    def start(self, command: list[str], stdout: IO[bytes] | None) -> subprocess.Popen[bytes] | None:
        import subprocess

        with self.lock:
            if self.stopped:
                return None
            process = subprocess.Popen(command, stdout=stdout, stderr=subprocess.PIPE,
                                       env=_environment())
            self.processes.add(process)
            return process

    def stop(self) -> None:
        """Kill every child that runs, and start no other."""
        with self.lock:
            self.stopped = True
            for process in self.processes:
                process.kill()


def _environment() -> dict[str, str]:
    """This process's environment, with this package first on PYTHONPATH for the children."""
    import os
    from pathlib import Path

    root = str(Path(__file__).resolve().parents[2])
    path = os.environ.get("PYTHONPATH")
    return {**os.environ, "PYTHONPATH": root if not path else root + os.pathsep + path}


def _child(arguments: list[str], stdout: IO[bytes] | None, row: Row, running: Running) -> str:
    """Run `python -m aspexplain ARGUMENTS`; add its CPU and memory to the row; return the
    last line of its stderr (empty when it said nothing) and leave its exit code in row."""
    import os

    process = running.start([sys.executable, "-m", "aspexplain", *arguments], stdout)
    if process is None:  # the batch is being stopped
        row.code = EXIT_BAD_INPUT
        return "stopped"
    try:
        assert process.stderr is not None
        said = process.stderr.read().decode("utf-8", "replace")
        process.stderr.close()
        _, status, usage = os.wait4(process.pid, 0)
        process.returncode = os.waitstatus_to_exitcode(status)
    finally:
        with running.lock:
            running.processes.discard(process)
    row.cpu += usage.ru_utime + usage.ru_stime
    row.peak_mb = max(row.peak_mb, usage.ru_maxrss // 1024)
    row.values["cpu_seconds"] = round(row.cpu, 2)
    row.values["peak_mb"] = row.peak_mb
    row.code = process.returncode
    lines = [line for line in said.splitlines() if line.strip()]
    errors = [line for line in lines if not line.startswith("aspexplain: warning:")]
    return (errors or [""])[-1].removeprefix("aspexplain: ")


def _explain_one(triple: Triple, arguments: argparse.Namespace, running: Running) -> Row:
    """Explain one triple into DIR; its row."""
    import json
    import os
    from pathlib import Path

    row = Row(triple)
    target = Path(arguments.out) / f"{triple.name}.json"
    target.parent.mkdir(parents=True, exist_ok=True)
    limits = ["--max-input-mb", f"{arguments.max_input_mb:g}"]
    if arguments.timeout is not None:
        limits += ["--timeout", f"{arguments.timeout:g}"]
    if arguments.scheduler is not None:
        limits += ["--scheduler", arguments.scheduler]
    if arguments.epsilon is not None:  # a sequential triple refuses it: a row with that error
        limits += ["--epsilon", str(arguments.epsilon)]
    part = target.with_name(target.name + ".part")
    with part.open("wb") as stdout:
        said = _child(["explain", *triple.inputs, "--format", "json", "--jobs", "1", *limits],
                      stdout, row, running)
    if row.code not in (EXIT_OK, EXIT_TIMEOUT):
        part.unlink()
        row.values["error"] = said or f"exit code {row.code}"
        row.values["complete"] = False
        return row
    os.replace(part, target)
    with target.open(encoding="utf-8") as stream:
        explained = json.load(stream)
    links = explained["links"]
    row.values.update(
        steps=len(explained["plan"]), links=len(links),
        d_links=sum(1 for link in links if link["type"] == "D"),
        e_links=sum(1 for link in links if link["type"] == "E"),
        causal_links=len(explained["causal_links"]),
        superfluous_steps=len(explained["superfluous_steps"]),
        complete="undecided" not in explained)
    if arguments.report:
        code = row.code
        said = _child(["report", *triple.inputs, "-o", str(target.with_suffix(".html")),
                       "--jobs", "1", *limits], None, row, running)
        if row.code not in (EXIT_OK, EXIT_TIMEOUT):
            row.values["error"] = f"report: {said or f'exit code {row.code}'}"
        else:
            row.code = max(code, row.code)
    return row


def _append(out: Path, row: Row) -> None:
    """The row at the end of both summaries (CSV with its header when new, JSON lines)."""
    import csv
    import io
    import json

    csv_file = out / f"{SUMMARY}.csv"
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    if not csv_file.exists():
        writer.writerow(COLUMNS)
    writer.writerow([_cell(row.values[column]) for column in COLUMNS])
    with csv_file.open("a", encoding="utf-8") as stream:
        stream.write(text.getvalue())
    with (out / f"{SUMMARY}.jsonl").open("a", encoding="utf-8") as stream:
        stream.write(json.dumps(row.values, ensure_ascii=False) + "\n")


def _cell(value: object) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "yes" if value else "no"
    return str(value)


def _done(out: Path) -> dict[str, dict[str, object]]:
    """The rows of the summary so far, by triple."""
    import json

    summary = out / f"{SUMMARY}.jsonl"
    if not summary.exists():
        return {}
    rows = {}
    for line in summary.read_text(encoding="utf-8").splitlines():
        if line.strip():
            row = json.loads(line)
            rows[row["triple"]] = row
    return rows


def _rewrite(out: Path, order: list[str]) -> None:
    """Both summaries again, one row a triple, in the order of the triples."""
    rows = _done(out)
    rank = {name: i for i, name in enumerate(order)}
    for name in (f"{SUMMARY}.csv", f"{SUMMARY}.jsonl"):
        (out / name).unlink(missing_ok=True)
    for name in sorted(rows, key=lambda name: (rank.get(name, len(rank)), name)):
        row = Row(Triple(name, []))
        row.values = {column: rows[name].get(column) for column in COLUMNS}
        _append(out, row)


def run(arguments: argparse.Namespace, write: Callable[[str], None], jobs: int) -> int:
    """The batch; its exit code: 0 when every triple was explained in full, 3 when --timeout
    cut one short, 2 when one failed (its row says why)."""
    import concurrent.futures
    from pathlib import Path

    out = Path(arguments.out)
    listed = triples(arguments.inputs)
    out.mkdir(parents=True, exist_ok=True)
    done = _done(out)
    todo = [triple for triple in listed if triple.name not in done]
    running = Running()
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs))
    try:
        progress = arguments.progress
        with progress.phase("explaining the triples", len(todo)):
            futures = [pool.submit(_explain_one, triple, arguments, running) for triple in todo]
            for finished, future in enumerate(concurrent.futures.as_completed(futures), 1):
                _append(out, future.result())
                progress(finished, len(todo))
    except BaseException:
        running.stop()  # Ctrl-C: no row for what was cut, so --resume does it again
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
    _rewrite(out, [triple.name for triple in listed])
    rows = [row for name, row in _done(out).items() if name in {t.name for t in listed}]
    failed = sum(1 for row in rows if row.get("error"))
    cut = sum(1 for row in rows if not row.get("error") and not row.get("complete"))
    write(f"{len(rows)} triples in {out} ({len(todo)} explained now, "
          f"{len(listed) - len(todo)} done before): {len(rows) - failed - cut} complete, "
          f"{cut} cut by --timeout, {failed} failed; summary: {out / (SUMMARY + '.csv')}\n")
    return EXIT_BAD_INPUT if failed else EXIT_TIMEOUT if cut else EXIT_OK
