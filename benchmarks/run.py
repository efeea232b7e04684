"""Benchmark aspexplain end to end: corpus, doors-k, 3SAT, a repeated step, --timeout overshoot.

The parts: the IPC corpus; the doors-k family against the paper tool's algorithm; the
appendix's 3SAT reduction; a plan that repeats one step; and how far --timeout overshoots.

    python benchmarks/run.py [--corpus DIR]
                             [--only corpus,large,corpus-adl,temporal,doors,sat,repeats,timeout,
                                      startup,report,reading,why,minimize,exactness,phases,plan,
                                      jobs,batch,dask]
                             [--baseline-limit 300]

Every corpus triple is explained by the CLI in a fresh process (`--format json`), once in full
and once with `--links causal`. The wall time and the child's peak memory are per run; the
summary gives the median, the p90 (nearest rank) and the maximum, and the median ratio of full
to causal time, the child's CPU time, and the share of CPU spent in clingo and the answer sets
the search found (both measured in-process), then the fitted growth exponent of CPU time
against steps per domain. `large` does the same for
../shared/corpus-large (1,500-10,000 steps), each with --timeout 60 (--large-timeout).
`corpus-adl` does the same as `corpus` for ../shared/corpus-adl (IPC ADL domains).
`temporal` explains every plan of ../shared/corpus-temporal by the CLI, in full and with
`--links causal`: the child's CPU seconds and peak memory, and the CPU ratio of the two.
`repeats` explains 1,000 and 2,000 (toggle) steps then (finish) by the CLI
(wall and CPU time, peak memory, text size). `timeout` measures how far --timeout overshoots:
the seconds from the end of reading to the finished text, minus the limit, on the 3SAT
reduction with 120 variables (--timeout 0.5) and the 1,000-toggle plan (--timeout 1); then,
by the CLI from the start of the command, where the time goes before the search: a 3-level
nested forall over 40 and 60 objects (--timeout 1, 2) and 100,000 objects (--timeout 1).
`startup` times `aspexplain --version` and `aspexplain explain examples/coke` beside
`python -c pass` (medians of 21).
`why` times `explain --format json` with and without `--why` (witnesses) on the corpus, and
`minimize` counts the steps `aspexplain minimize` removes per corpus domain, and `plan` runs
`aspexplain plan --timeout 60` on each corpus problem, per domain by size until one is not
solved: the largest solved optimally per domain and its CPU seconds (Fast Downward's
seq-opt-lmcut beside it when up-fast-downward is installed).
`report` times `aspexplain report` of visitall p06 (1,130 steps) against the text explanation
of the same plan, and gives the HTML file's size; then, in headless Chromium (tests/browser.py;
skipped without one), the milliseconds to the page's first frame after loading, and from a
click on a step, an arrow key and a search to the frame that shows it (medians of 5 steps).
`reading` reads generated visitall problems of 5 and 50 MB (families.grid) and the largest
problem of each corpus: in a fresh process, the CPU time of tokenizing and building domain and
problem, and of all of `load` (the plan, grounding and the task too), each also as MB/s of
problem; then `aspexplain validate` by the CLI (CPU seconds, peak memory, peak over size).
`exactness` explains every corpus triple with the plain ASP search (`shortcuts=False`, every
question asked of clingo) under a 60 s limit (--plain-limit) and, where it finished, compares
the whole explanation with the fast path's.
`phases` splits the decision of the slowest triples (corpus-large's and SLOWEST of the corpus)
in two: the sound tests of decisions.py alone (the CPU seconds of decide_all with the search
left out, and how many questions they leave to it, less those of steps the search itself
finds droppable, asked only once it has), then the search on an evenly spaced sample
of those questions, one solve each without the witness pool (the median milliseconds of a
solve, and how many of the sample are yes). Open questions times that median is what the
search would cost without reused witnesses: it says which part a triple's time is in.
`jobs` explains termes p04 and blocks p08 with `--jobs 1` and `--jobs 2` (wall seconds, the
speedup, and whether the two JSON outputs are the same bytes), and hanoi p01 of corpus-large
under --large-timeout: the questions the search settled in the time (those the sound tests
leave open, as in `phases`, less those still undecided) and the ratio of questions settled
per second; then hanoi p01-p03 under the same limit with the default jobs, and the share of
all their questions decided (of the open ones too, where every step was examined). It
first says how many cores the machine gives two busy processes at the time, the bound on
any speedup. `batch` runs `aspexplain batch` on the whole
corpus with --jobs 1 and --jobs 2 (wall seconds, and whether the JSON files are the same),
and `dask` explains termes p04 on a LocalCluster of two worker processes against --jobs 1
(skipped without the dask extra).
Figures are from one run: the machine is noisy, so read ratios and medians.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
from families import (
    OutOfTime,
    Problem,
    doors,
    dpll,
    grid,
    paper_demanders,
    random_3cnf,
    sat_reduction,
    toggles,
)

from aspexplain.api import explain_task
from aspexplain.deadline import Deadline
from aspexplain.decide.demanders import decide_all
from aspexplain.decide.reuse import WitnessPool
from aspexplain.show.render import to_text
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.solve.questions import Question
from aspexplain.task.model import Atom, Fact
from aspexplain.task.sources import load

REPO = Path(__file__).resolve().parents[1]


_LAST_CPU = [0.0]


def run_cli(*args: str) -> tuple[float, int, subprocess.CompletedProcess[str] | None, str]:
    """Run `python -m aspexplain ARGS`; return wall seconds, peak memory (MB), exit code, stdout.
    The child's CPU seconds are left in _LAST_CPU[0]."""
    started = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-m", "aspexplain", *args], text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    stdout = process.stdout.read() if process.stdout else ""
    _, status, usage = os.wait4(process.pid, 0)
    seconds = time.perf_counter() - started
    _LAST_CPU[0] = usage.ru_utime + usage.ru_stime
    process.returncode = os.waitstatus_to_exitcode(status)
    return seconds, usage.ru_maxrss // 1024, process.returncode, stdout


def p90(values: list[float]) -> float:
    ordered = sorted(values)
    return ordered[math.ceil(0.9 * len(ordered)) - 1]


def clingo_share(paths: list[str], timeout: float | None = None) -> tuple[float, float, int]:
    """CPU seconds of explaining in a fresh process, the share of them spent in clingo, and
    how many answer sets the search handed to the witness pool (models found).

    The child measures itself (`--share`): measuring in this process would grow it, and every
    child forked from it afterwards would report this process's memory as its own peak."""
    limit = [] if timeout is None else [f"{timeout:g}"]
    result = subprocess.run([sys.executable, __file__, "--share", *paths, *limit],
                            capture_output=True, text=True, check=True)
    cpu, share, models = result.stdout.split()
    return float(cpu), float(share), int(models)


def _measure_share(paths: list[str], timeout: float | None = None) -> tuple[float, float, int]:
    """Explain in this process; return CPU seconds, the share of them spent in clingo
    (grounding and solving: every call of the one module that imports it, less the witness
    pool's Python work that runs inside a solve, on each model), and the models found."""
    spent = [0.0]
    models = [0]
    # _solve_by is every solve but _single_model's (enumerations, omittable, witnesses)
    originals = {name: getattr(solver, name) for name in
                 ("_control", "_solve_by", "_single_model")}
    found = WitnessPool.found

    def timed(function: Any) -> Any:
        def call(*args: Any, **kwargs: Any) -> Any:
            started = time.process_time()
            try:
                return function(*args, **kwargs)
            finally:
                spent[0] += time.process_time() - started
        return call

    def pool_found(*args: Any, **kwargs: Any) -> Any:
        started = time.process_time()
        try:
            return found(*args, **kwargs)
        finally:
            spent[0] -= time.process_time() - started
            models[0] += 1

    for name, function in originals.items():
        setattr(solver, name, timed(function))
    WitnessPool.found = pool_found  # type: ignore[method-assign]
    try:
        task = load(*paths).task
        started = time.process_time()
        explain_task(task, timeout=timeout, causal_words=False)  # as `aspexplain explain` does
        cpu = time.process_time() - started
    finally:
        for name, function in originals.items():
            setattr(solver, name, function)
        WitnessPool.found = found  # type: ignore[method-assign]
    return cpu, spent[0] / cpu if cpu else 0.0, models[0]


def growth(rows: list[tuple[str, int, float]]) -> None:
    """Per family, the exponent k of CPU time ~ steps^k, fitted by least squares on logs."""
    families: dict[str, list[tuple[int, float]]] = {}
    for family, steps, cpu in rows:
        families.setdefault(family, []).append((steps, cpu))
    shown = []
    for family, points in sorted(families.items()):
        points = [(x, y) for x, y in points if x > 1 and y > 0]
        if len(points) < 3:
            continue
        xs = [math.log(x) for x, _ in points]
        ys = [math.log(y) for _, y in points]
        mx, my = statistics.fmean(xs), statistics.fmean(ys)
        slope = (sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True))
                 / sum((x - mx) ** 2 for x in xs))
        shown.append(f"{family} {slope:.2f}")
    print("growth exponent of CPU time against steps: " + ", ".join(shown))


def corpus(folder: Path, timeout: float | None = None, causal: bool = True) -> None:
    """Every triple of a corpus folder (its INDEX.tsv): the CLI end to end, and in-process for
    the CPU split between clingo and Python."""
    index = folder / "INDEX.tsv"
    if not index.is_file():
        print(f"no corpus at {folder}: skipped")
        return
    print(f"{'triple':16} {'steps':>5} {'candidates':>10} {'demanders':>9} {'full s':>7} "
          f"{'CPU s':>6} {'MB':>5} {'causal s':>8} {'ratio':>6} {'clingo':>6} {'models':>6}")
    times, memories, ratios, cpus, rows = [], [], [], [], []
    limit = ["--timeout", f"{timeout:g}"] if timeout else []
    for line in index.read_text().splitlines()[1:]:
        domain, problem, plan, steps, *_ = line.split("\t")
        paths = [str(folder / domain / "domain.pddl"), str(folder / problem), str(folder / plan)]
        task = load(*paths).task
        candidates = len(task.atoms) * len(task.steps)
        seconds, memory, code, stdout = run_cli("explain", *paths, "--format", "json", *limit)
        cpu = _LAST_CPU[0]
        if code in (0, 3):  # 3: cut by --timeout, so at least this many
            demanders = f"{len(json.loads(stdout)['demanders'])}{'+' if code else ''}"
        else:
            demanders = f"exit {code}"
        causal_s = (run_cli("explain", *paths, "--format", "json", "--links", "causal")[0]
                    if causal else float("nan"))
        _, share, models = clingo_share(paths, timeout)
        times.append(seconds)
        cpus.append(cpu)
        memories.append(memory)
        ratios.append(seconds / causal_s)
        rows.append((domain, int(steps), cpu))
        print(f"{problem.removesuffix('.pddl'):16} {steps:>5} {candidates:>10} {demanders!s:>9} "
              f"{seconds:7.2f} {cpu:6.2f} {memory:5d} {causal_s:8.2f} {seconds / causal_s:6.2f} "
              f"{share:6.0%} {models:6d}", flush=True)
    print(f"{folder.name}: {len(times)} triples; wall s: median {statistics.median(times):.2f}, "
          f"p90 {p90(times):.2f}, max {max(times):.2f}; CPU s: median "
          f"{statistics.median(cpus):.2f}, max {max(cpus):.2f}; peak MB max {max(memories)}"
          + (f"; full/causal ratio median {statistics.median(ratios):.2f}" if causal else ""))
    growth(rows)


def doors_family(limit: float) -> None:
    print(f"{'family':8} {'steps':>5} {'aspexplain s':>12} {'explain s':>9} {'baseline s':>10} "
          f"{'ratio':>8}")
    for k in range(1, 5):
        problem = doors(k)
        task = load(problem.domain, problem.problem, problem.plan).task
        started = time.perf_counter()
        ours = decide_all(task, instance_facts(task)).demanders
        decided = time.perf_counter() - started
        with tempfile.TemporaryDirectory() as folder:
            for name, text in (("domain.pddl", problem.domain),
                               ("problem.pddl", problem.problem), ("plan", problem.plan)):
                Path(folder, name).write_text(text)
            started = time.perf_counter()
            from aspexplain import explain
            explain(*(Path(folder, n) for n in ("domain.pddl", "problem.pddl", "plan")))
            whole = time.perf_counter() - started
        started = time.perf_counter()
        try:
            theirs = paper_demanders(task, limit)
            baseline = time.perf_counter() - started
            agree = "" if theirs == ours else "  DIFFERENT DEMANDERS"
            shown, ratio = f"{baseline:10.2f}", f"{baseline / decided:8.0f}"
        except OutOfTime:
            shown, ratio, agree = f">{limit:9.0f}", f">{limit / decided:7.0f}", ""
        print(f"{problem.name:8} {3 * k:5d} {decided:12.4f} {whole:9.4f} {shown} {ratio}{agree}",
              flush=True)
    print("aspexplain s: deciding every demander (shortcuts and ASP), the baseline's job; "
          "explain s: the whole explain() call")


def sat_family() -> None:
    """The appendix's reduction: (p) demands step 0 iff the formula is satisfiable (checked
    against DPLL). CPU is the CLI child's; clingo is its share of an in-process run."""
    print(f"{'variables':>9} {'clauses':>7} {'steps':>5} {'wall s':>7} {'CPU s':>6} "
          f"{'clingo':>6} {'demands':>7} {'sat':>5}")
    for variables in (10, 20, 40, 60, 100, 150):
        clauses = random_3cnf(variables, 4.26, seed=variables)
        problem = sat_reduction(clauses, variables)
        with tempfile.TemporaryDirectory() as folder:
            _folder(problem, folder)
            seconds, _, code, stdout = run_cli("explain", folder, "--format", "json")
            cpu = _LAST_CPU[0]
            _, share, _ = clingo_share([str(Path(folder, name)) for name in
                                     ("domain.pddl", "problem.pddl", "plan")])
        demanders = json.loads(stdout)["demanders"] if code == 0 else []
        demands = {"fact": str(Fact(Atom("p"))), "step": 0} in demanders
        truth = dpll(clauses)
        flag = "" if demands == truth else "  WRONG"
        steps = 1 + 3 * variables + 3 * len(clauses)
        print(f"{variables:9d} {len(clauses):7d} {steps:5d} {seconds:7.2f} {cpu:6.2f} "
              f"{share:6.0%} {demands!s:>7} {truth!s:>5}{flag}", flush=True)


def startup(runs: int = 21) -> None:
    """Wall time of the smallest jobs, side by side with a bare interpreter (medians). Byte code
    is cached as it is for users (main unsets PYTHONDONTWRITEBYTECODE)."""

    def median_wall(command: list[str]) -> float:
        walls = []
        for _ in range(runs):
            started = time.perf_counter()
            subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           check=False)
            walls.append(time.perf_counter() - started)
        return statistics.median(walls)

    bare = median_wall([sys.executable, "-c", "pass"])
    version = median_wall([sys.executable, "-m", "aspexplain", "--version"])
    coke = median_wall([sys.executable, "-m", "aspexplain", "explain", str(REPO / "examples" /
                                                                            "coke")])
    print(f"start-up, median of {runs}: python -c pass {bare:.3f} s; aspexplain --version "
          f"{version:.3f} s; aspexplain explain examples/coke {coke:.3f} s (python -m)")
    script = Path(sys.executable).with_name("aspexplain")  # the console script pip installed
    if script.is_file():
        typed = median_wall([str(script), "explain", str(REPO / "examples" / "coke")])
        print(f"as typed, the console script: aspexplain explain examples/coke {typed:.3f} s")


def reading(corpora: list[Path]) -> None:
    """How fast and how lean the reader is on large problems."""
    print(f"{'problem':26} {'MB':>6} {'parse s':>7} {'MB/s':>7} {'load s':>6} {'MB/s':>6} "
          f"{'validate s':>10} {'peak MB':>7} {'peak/size':>9} {'exit':>4}")

    def measure(name: str, paths: list[str]) -> None:
        size = Path(paths[1]).stat().st_size / 2**20
        result = subprocess.run([sys.executable, __file__, "--load", *paths],
                                capture_output=True, text=True, check=True)
        parse_cpu, load_cpu = map(float, result.stdout.split())
        _, memory, code, _ = run_cli("validate", *paths, "--max-input-mb", "1000")
        print(f"{name:26} {size:6.1f} {parse_cpu:7.2f} {size / parse_cpu:7.1f} {load_cpu:6.2f} "
              f"{size / load_cpu:6.1f} {_LAST_CPU[0]:10.2f} {memory:7d} {memory / size:9.1f} "
              f"{code:4d}", flush=True)

    for side in (180, 550):
        with tempfile.TemporaryDirectory() as folder:
            # written by a child: a child forked from a large process reports its size as peak
            subprocess.run([sys.executable, __file__, "--grid", str(side), folder], check=True)
            measure(f"grid-{side}", [str(Path(folder, name)) for name in
                                     ("domain.pddl", "problem.pddl", "plan")])
    for folder in corpora:
        index = folder / "INDEX.tsv"
        if not index.is_file():
            continue
        rows = [line.split("\t") for line in index.read_text().splitlines()[1:]]
        domain, problem, plan, *_ = max(rows, key=lambda row: (folder / row[1]).stat().st_size)
        measure(f"{folder.name}/{problem.removesuffix('.pddl')}",
                [str(folder / domain / "domain.pddl"), str(folder / problem), str(folder / plan)])


def _reading_cpu(domain: str, problem: str, plan: str) -> tuple[float, float]:
    """CPU seconds of tokenizing and building the domain and problem (as `load` does it, without
    cycle collection), and of the whole `load`: that, the plan, grounding and the task."""
    import gc

    from aspexplain.pddl.domain import parse_domain, parse_problem
    from aspexplain.task.sources import read_pddl

    gc.disable()
    started = time.process_time()
    domain_text = read_pddl(Path(domain), "domain", 1000)
    problem_text = read_pddl(Path(problem), "problem", 1000)
    parsed, _ = parse_domain(domain_text.text, domain_text.name)
    parse_problem(problem_text.text, problem_text.name, parsed)
    parse_cpu = time.process_time() - started
    gc.enable()
    del domain_text, problem_text, parsed
    gc.collect()
    started = time.process_time()
    load(domain, problem, plan, max_mb=1000)
    return parse_cpu, time.process_time() - started


def _folder(problem: Problem, folder: str) -> str:
    for name, text in (("domain.pddl", problem.domain), ("problem.pddl", problem.problem),
                       ("plan", problem.plan)):
        Path(folder, name).write_text(text)
    return folder


def repeats() -> None:
    """The plan that repeats one step: n*n links, worded in text linear in the plan."""
    print(f"{'plan':12} {'steps':>5} {'wall s':>7} {'CPU s':>6} {'MB':>5} {'text KB':>7} "
          f"{'exit':>4}")
    for n in (1000, 2000):
        with tempfile.TemporaryDirectory() as folder:
            started = _children_cpu()
            seconds, memory, code, stdout = run_cli("explain", _folder(toggles(n), folder))
            cpu = _children_cpu() - started
        print(f"{'toggles-' + str(n):12} {n + 1:5d} {seconds:7.2f} {cpu:6.2f} {memory:5d} "
              f"{len(stdout.encode()) // 1024:7d} {code:4d}", flush=True)


def _children_cpu() -> float:
    """CPU seconds of all finished children so far (user + system)."""
    usage = os.times()
    return usage.children_user + usage.children_system


def overshoot() -> None:
    """--timeout T: seconds from the end of reading the input to the text, minus T."""
    print(f"{'plan':12} {'steps':>5} {'timeout':>7} {'after reading s':>15} {'overshoot s':>11} "
          f"{'complete':>8}")
    cases = [(sat_reduction(random_3cnf(120, 4.26, seed=120), 120), 0.5), (toggles(1000), 1.0)]
    for problem, limit in cases:
        task = load(problem.domain, problem.problem, problem.plan).task
        started = time.perf_counter()
        explanation = explain_task(task, timeout=limit, causal_words=False)  # as explain does
        to_text(explanation.explanations)
        after = time.perf_counter() - started
        print(f"{problem.name:12} {len(task.steps):5d} {limit:7.1f} {after:15.2f} "
              f"{after - limit:11.2f} {explanation.complete!s:>8}", flush=True)


def _before_search_cases(folder: Path) -> list[tuple[str, float, list[str]]]:
    """Issue 26's cases where the time went before the search: a 3-level nested forall over
    40 and 60 objects, and a 1-step plan in a problem of 100,000 objects."""
    nested = ("(define (domain nest) (:requirements :adl :typing) (:types t)\n"
              " (:predicates (p ?a ?b - t) (q ?c - t) (done))\n"
              " (:action go :parameters () :precondition (forall (?a - t) (forall (?b - t)\n"
              "  (forall (?c - t) (or (p ?a ?b) (q ?c))))) :effect (done)))\n")
    wide = ("(define (domain wide) (:requirements :strips) (:predicates (at ?x) (done))\n"
            " (:action go :parameters (?x) :precondition (at ?x) :effect (done)))\n")
    cases = []
    for name, domain, n, fact, step, limit in (
            ("forall-40", nested, 40, "q", "(go)", 1.0),
            ("forall-60", nested, 60, "q", "(go)", 2.0),
            ("objects-1e5", wide, 100_000, "at", "(go o0)", 1.0)):
        paths = [folder / f"{name}-{file}" for file in ("domain.pddl", "problem.pddl", "plan")]
        objects = " ".join(f"o{i}" for i in range(n))
        facts = " ".join(f"({fact} o{i})" for i in range(n))
        typed = " - t" if domain is nested else ""
        paths[0].write_text(domain)
        paths[1].write_text(f"(define (problem p) (:domain {domain.split()[2][:-1]}) "
                            f"(:objects {objects}{typed})\n (:init {facts}) (:goal (done)))\n")
        paths[2].write_text(step + "\n")
        cases.append((name, limit, [str(path) for path in paths]))
    return cases


def before_search_overshoot() -> None:
    """--timeout T from the start of the command (the CLI), when the time goes before the
    search: wall seconds, peak memory and exit code (3: stopped by the limit)."""
    print(f"{'case':12} {'timeout':>7} {'wall s':>7} {'overshoot s':>11} {'peak MB':>7} "
          f"{'exit':>4}")
    with tempfile.TemporaryDirectory() as folder:
        for name, limit, paths in _before_search_cases(Path(folder)):
            seconds, peak, code, _ = run_cli("explain", *paths, "--timeout", f"{limit:g}")
            print(f"{name:12} {limit:7.1f} {seconds:7.2f} {seconds - limit:11.2f} {peak:7d} "
                  f"{code:4d}", flush=True)


def _corpus_rows(folder: Path) -> list[tuple[str, str, list[str]]]:
    """(domain, triple name, [domain, problem, plan paths]) for each line of INDEX.tsv."""
    rows = []
    for line in (folder / "INDEX.tsv").read_text().splitlines()[1:]:
        domain, problem, plan, *_ = line.split("\t")
        rows.append((domain, problem.removesuffix(".pddl"),
                     [str(folder / domain / "domain.pddl"), str(folder / problem),
                      str(folder / plan)]))
    return rows


def witnesses_part(folder: Path) -> None:
    """`explain --format json` with and without `--why` (a witness for every demander, and
    its sentence), per triple, and the medians: issue 10 asks for at most 1.5x."""
    if not (folder / "INDEX.tsv").is_file():
        print(f"no corpus at {folder}: skipped")
        return
    print(f"{'triple':16} {'demanders':>9} {'without s':>9} {'--why s':>8} {'ratio':>6}")
    without, with_why, ratios = [], [], []
    for _, name, paths in _corpus_rows(folder):
        plain, _, code, _ = run_cli("explain", *paths, "--format", "json")
        why, _, why_code, stdout = run_cli("explain", *paths, "--format", "json", "--why")
        if code or why_code:
            print(f"{name:16} exit {code}, {why_code}")
            continue
        demanders = json.loads(stdout)["demanders"]
        flag = "" if all(d["witness"] is not None for d in demanders) else "  MISSING"
        without.append(plain)
        with_why.append(why)
        ratios.append(why / plain)
        print(f"{name:16} {len(demanders):9d} {plain:9.2f} {why:8.2f} {why / plain:6.2f}{flag}",
              flush=True)
    plain_median, why_median = statistics.median(without), statistics.median(with_why)
    print(f"{folder.name}: {len(ratios)} triples; wall s median without {plain_median:.2f}, "
          f"with --why {why_median:.2f} (ratio of medians {why_median / plain_median:.2f}); "
          f"median ratio {statistics.median(ratios):.2f}, max {max(ratios):.2f}")


def minimize_part(folder: Path, limit: float = 60.0) -> None:
    """`aspexplain minimize --timeout 60` on every triple: how many steps a shortest valid
    subsequence removes, per triple and per domain."""
    if not (folder / "INDEX.tsv").is_file():
        print(f"no corpus at {folder}: skipped")
        return
    print(f"{'triple':16} {'steps':>5} {'kept':>5} {'removed':>7} {'wall s':>7} {'optimal':>7}")
    domains: dict[str, list[tuple[int, int, bool]]] = {}
    for domain, name, paths in _corpus_rows(folder):
        seconds, _, code, stdout = run_cli("minimize", *paths, "--format", "json",
                                           "--timeout", f"{limit:g}")
        if code not in (0, 3):
            print(f"{name:16} exit {code}")
            continue
        data = json.loads(stdout)
        steps, removed = len(data["plan"]), len(data["removed"])
        domains.setdefault(domain, []).append((steps, removed, data["optimal"]))
        print(f"{name:16} {steps:5d} {len(data['kept']):5d} {removed:7d} {seconds:7.2f} "
              f"{data['optimal']!s:>7}", flush=True)
    for domain, rows in domains.items():
        steps = sum(r[0] for r in rows)
        removed = sum(r[1] for r in rows)
        proven = sum(r[2] for r in rows)
        print(f"{domain}: {len(rows)} plans, {steps} steps, minimize removes {removed} "
              f"({removed / steps:.0%}); per plan {', '.join(str(r[1]) for r in rows)}; "
              f"proven shortest {proven}/{len(rows)}")
def _fast_downward() -> str | None:
    """The Fast Downward driver that up-fast-downward installs, if it is installed."""
    import importlib.util

    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or spec.origin is None:
        return None
    driver = Path(spec.origin).parent / "downward" / "fast-downward.py"
    return str(driver) if driver.is_file() else None


def plan_part(folder: Path, limit: float = 60.0) -> None:
    """`aspexplain plan --timeout 60` on each corpus problem, per domain in INDEX.tsv's order
    (by size) until one is not solved in time: the largest solved optimally per domain, with
    its CPU seconds, its length against the corpus plan's, and Fast Downward's optimal search
    (seq-opt-lmcut) beside it when up-fast-downward is installed."""
    if not (folder / "INDEX.tsv").is_file():
        print(f"no corpus at {folder}: skipped")
        return
    driver = _fast_downward()
    print(f"{'triple':16} {'corpus':>6} {'ASP':>5} {'ASP cpu s':>9} {'FD':>5} {'FD cpu s':>8}")
    largest: dict[str, tuple[str, int, int, float, str]] = {}
    stopped: set[str] = set()
    for domain, name, paths in _corpus_rows(folder):
        if domain in stopped:
            continue
        given = sum(1 for line in Path(paths[2]).read_text().splitlines()
                    if line.strip().startswith("("))
        _, _, code, stdout = run_cli("plan", *paths[:2], "--format", "json",
                                     "--timeout", f"{limit:g}")
        cpu = _LAST_CPU[0]
        if code != 0:
            print(f"{name:16} {given:6d} {'-':>5} {cpu:9.2f}  (exit {code}: not solved in "
                  f"{limit:g} s)", flush=True)
            stopped.add(domain)
            continue
        steps = json.loads(stdout)["steps"]
        fd = "n/a"
        fd_cpu = float("nan")
        if driver is not None:
            fd, fd_cpu = _fd_length(driver, paths[:2], limit)
        print(f"{name:16} {given:6d} {steps:5d} {cpu:9.2f} {fd:>5} {fd_cpu:8.2f}", flush=True)
        largest[domain] = (name, given, steps, cpu, fd)
    print("largest solved optimally in "
          f"{limit:g} s per domain (ASP; Fast Downward "
          + ("seq-opt-lmcut beside it)" if driver else "not installed: pip install "
             "up-fast-downward)"))
    for domain, (name, given, steps, cpu, fd) in largest.items():
        print(f"{domain}: {name}, {steps} steps (corpus plan {given}), ASP {cpu:.2f} CPU s"
              + (f", Fast Downward {fd} steps" if driver else ""))
    for domain in sorted(stopped - set(largest)):
        print(f"{domain}: none solved in {limit:g} s")


def _fd_length(driver: str, paths: list[str], limit: float) -> tuple[str, float]:
    """Fast Downward's optimal plan length (seq-opt-lmcut) and CPU seconds, in a temporary
    folder; '-' when it found none in time."""
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        before = _children_cpu()
        subprocess.run([sys.executable, driver, "--overall-time-limit", f"{limit:g}s",
                        "--alias", "seq-opt-lmcut", *paths], cwd=folder,
                       capture_output=True, text=True, check=False)
        plan = Path(folder) / "sas_plan"
        if not plan.is_file():
            return "-", _children_cpu() - before
        steps = sum(1 for line in plan.read_text().splitlines() if line.startswith("("))
        return str(steps), _children_cpu() - before


def report(folder: Path) -> None:
    """The HTML report of the corpus's longest plan against its text explanation (CLI), then
    the page in headless Chromium (tests/browser.py), when there is one."""
    paths = [str(folder / "visitall" / name) for name in ("domain.pddl", "p06.pddl", "p06.plan")]
    if not all(Path(path).is_file() for path in paths):
        print(f"no visitall p06 in {folder}: skipped")
        return
    text_s, text_mb, text_code, _ = run_cli("explain", *paths)
    with tempfile.TemporaryDirectory() as scratch:
        page = Path(scratch) / "report.html"
        report_s, report_mb, report_code, _ = run_cli("report", *paths, "-o", str(page))
        size = page.stat().st_size if page.is_file() else 0
        print(f"visitall p06 (1130 steps): text {text_s:.2f} s ({text_mb} MB, exit {text_code}); "
              f"report {report_s:.2f} s ({report_mb} MB, exit {report_code}); ratio "
              f"{report_s / text_s:.2f}; report {size / 2**20:.2f} MiB", flush=True)
        if report_code == 0:
            door = Path(scratch) / "door.html"
            run_cli("report", str(REPO / "examples" / "door"), "-o", str(door))
            report_in_browser(page, door)


# the milliseconds from an event dispatched in the page to the frame after the one it paints
# (Chromium starts a frame's script only once the previous frame is drawn)

_REPAINT = """async ([selector, kind, detail]) => {
  const target = selector === "document" ? document : document.querySelector(selector);
  if (!target) return null;
  const started = performance.now();
  if (kind === "click") target.dispatchEvent(new MouseEvent("click", {bubbles: true}));
  else if (kind === "key") target.dispatchEvent(new KeyboardEvent("keydown",
    {key: detail, bubbles: true}));
  else { target.value = detail; target.dispatchEvent(new Event("input", {bubbles: true}));
         target.dispatchEvent(new KeyboardEvent("keydown", {key: "Enter", bubbles: true})); }
  await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  return performance.now() - started;
}"""
_FRAMES = """() => new Promise((done) =>
  requestAnimationFrame(() => requestAnimationFrame(done)))"""
_READY = """async () => {
  await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  return performance.now();
}"""
REPORT_CLICKS = (100, 400, 700, 900, 1100)
REPORT_LOADS = 3  # fresh browsers that load the page; ready is their median


def _mouse_clicks(page: Any, steps: list[int]) -> list[float]:
    """Milliseconds of playwright's click on each step's box, to the frame after it."""
    times = []
    for step in steps:
        started = time.perf_counter()
        page.click(f'#timeline .node[data-node="{step}"]')
        page.evaluate(_FRAMES)
        times.append(1000 * (time.perf_counter() - started))
    return times


def _input_clicks(page: Any, steps: list[int]) -> list[float]:
    """Milliseconds of a mouse click on each step's box, already in view, as the browser gets
    it from a mouse (input events at the box's centre, without playwright's checks), to the
    frame after it."""
    times = []
    for step in steps:
        box = page.locator(f'#timeline .node[data-node="{step}"] rect')
        box.scroll_into_view_if_needed()
        page.evaluate(_FRAMES)
        where = box.bounding_box()
        x, y = where["x"] + where["width"] / 2, where["y"] + where["height"] / 2
        started = time.perf_counter()
        page.mouse.click(x, y)
        page.evaluate(_FRAMES)
        times.append(1000 * (time.perf_counter() - started))
    return times


def report_in_browser(page_file: Path, floor_file: Path | None = None) -> None:
    """Visitall p06's report in headless Chromium: the milliseconds from navigation to the
    first frame after the load event (ready, the median of REPORT_LOADS fresh browsers), and
    from a click on a step's box (an event in the page; and by playwright's mouse, which
    scrolls the box into view and moves there first, 50 steps earlier; and by mouse input
    events on a box already in view, 25 steps earlier), an arrow key and a
    search (a step number, an action's text) to the frame that shows it; each the median (and
    maximum) of the steps of REPORT_CLICKS. With `floor_file` (the door's report: three
    steps), the mouse click there too, the same number of times: what playwright's own
    checks, scrolling and round trips cost where the page has almost nothing to do."""
    sys.path.insert(0, str(REPO / "tests"))
    from browser import browser_page, why_no_browser

    reason = why_no_browser()
    if reason:
        print(f"report in the browser: skipped ({reason})")
        return
    readies = []
    for _ in range(REPORT_LOADS - 1):
        with browser_page() as page:
            page.goto(page_file.as_uri(), wait_until="load", timeout=600_000)
            readies.append(page.evaluate(_READY))
    with browser_page() as page:
        page.set_default_timeout(600_000)
        page.goto(page_file.as_uri(), wait_until="load")
        readies.append(page.evaluate(_READY))
        ready = statistics.median(readies)
        timed: dict[str, list[float]] = {"click": [], "mouse click": [],
                                         "mouse click (box in view)": [], "arrow key": [],
                                         "search (number)": [], "search (text)": []}
        actions = page.eval_on_selector_all(
            "#timeline .node", "nodes => nodes.map(n => n.querySelector('title').textContent)")
        for step in REPORT_CLICKS:
            box = f'#timeline .node[data-node="{step}"] rect'
            timed["click"].append(page.evaluate(_REPAINT, [box, "click", ""]))
            # as a user clicks: the mouse moves there first
            timed["mouse click"] += _mouse_clicks(page, [step - 50])
            timed["mouse click (box in view)"] += _input_clicks(page, [step - 25])
            timed["arrow key"].append(page.evaluate(_REPAINT, ["document", "key", "ArrowRight"]))
            action = actions[step + 1].split(" ", 1)[1].removesuffix(" (superfluous)")
            for name, query in (("search (number)", str(step)), ("search (text)", action)):
                timed[name].append(page.evaluate(_REPAINT, ["#search input", "search", query]))
    said = [f"ready median {ready:.0f} ms (max {max(readies):.0f})"]
    for name, values in timed.items():
        if None in values:
            said.append(f"{name}: none (no search box)")
        else:
            said.append(f"{name} median {statistics.median(values):.0f} ms "
                        f"(max {max(values):.0f})")
    print("visitall p06 report in headless Chromium: " + "; ".join(said), flush=True)
    if floor_file is not None and floor_file.is_file():
        with browser_page() as page:
            page.goto(floor_file.as_uri(), wait_until="load")
            page.evaluate(_READY)
            floor = _mouse_clicks(page, [i % 3 for i in range(len(REPORT_CLICKS))])
            floor_in_view = _input_clicks(page, [i % 3 for i in range(len(REPORT_CLICKS))])
        print(f"the same mouse clicks on the door's report (3 steps), the floor: playwright's "
              f"click median {statistics.median(floor):.0f} ms (max {max(floor):.0f}); box in "
              f"view median {statistics.median(floor_in_view):.0f} ms "
              f"(max {max(floor_in_view):.0f})", flush=True)


def exactness(folder: Path, limit: float) -> None:
    """The fast path against the plain ASP search, wherever the plain search finishes."""
    if not (folder / "INDEX.tsv").is_file():
        print(f"no corpus at {folder}: skipped")
        return
    rows = _corpus_rows(folder)
    print(f"{'triple':16} {'steps':>5} {'plain s':>7} {'fast s':>6}  result")
    finished = equal = 0
    for _, name, paths in rows:
        task = load(*paths).task
        started = time.process_time()
        plain = explain_task(task, shortcuts=False, timeout=limit)
        plain_s = time.process_time() - started
        started = time.process_time()
        fast = explain_task(task)
        fast_s = time.process_time() - started
        if not plain.complete:
            result = f"plain search cut at {limit:g} s"
        else:
            finished += 1
            equal += plain == fast
            result = "equal" if plain == fast else "DIFFERENT"
        print(f"{name:16} {len(task.steps):5d} {plain_s:7.2f} {fast_s:6.2f}  {result}", flush=True)
    print(f"exactness: the plain search finished on {finished} of {len(rows)} triples; the fast "
          f"path equals it on {equal} of those")


SLOWEST = ("termes/p04", "termes/p05", "visitall/p06")  # the corpus's, for `phases`
SAMPLE = 40  # open questions searched, one solve each, per triple of `phases`


def phases(corpus_folder: Path, large: Path) -> None:
    """The sound tests alone, then the search per question (see the module's docstring)."""
    rows = [(name, paths) for _, name, paths in _corpus_rows(corpus_folder)
            if name in SLOWEST] if (corpus_folder / "INDEX.tsv").is_file() else []
    if (large / "INDEX.tsv").is_file():
        rows += [(f"large {name}", paths) for _, name, paths in _corpus_rows(large)]
    if not rows:
        print("no corpus for phases: skipped")
        return
    print(f"{'triple':18} {'steps':>5} {'tests s':>7} {'open':>6} {'sample':>6} {'yes':>4} "
          f"{'ms/solve':>8} {'open x ms, s':>12}")
    for name, paths in rows:
        result = subprocess.run([sys.executable, __file__, "--phases", *paths],
                                capture_output=True, text=True, check=True)
        steps, tests, open_questions, sample, yes, median_ms = result.stdout.split()
        print(f"{name:18} {steps:>5} {float(tests):7.2f} {open_questions:>6} {sample:>6} "
              f"{yes:>4} {float(median_ms):8.1f} "
              f"{int(open_questions) * float(median_ms) / 1000:12.1f}", flush=True)


def _measure_phases(paths: list[str]) -> tuple[int, float, int, int, int, float]:
    """The child of `phases`: steps, CPU seconds of the sound tests, the questions they leave
    open, the sample searched, how many of it are yes, and the median milliseconds a solve."""
    task = load(*paths).task
    instance = instance_facts(task)
    left: list[Question] = []

    def leave(instance: str, questions: Any, *args: Any, **kwargs: Any) -> dict[Any, bool]:
        left.extend(questions)  # to the search: only counted here
        return {}

    originals = solver.decide, solver.omittable
    solver.decide = leave  # type: ignore[assignment]
    solver.omittable = lambda *args, **kwargs: {}  # type: ignore[assignment]
    try:
        started = time.process_time()
        decide_all(task, instance)
        tests = time.process_time() - started
    finally:
        solver.decide, solver.omittable = originals
    demanders = [q for q in left if q[0] is not None]
    sample = demanders[::max(1, len(demanders) // SAMPLE)][:SAMPLE]
    solves: list[float] = []
    solver.solve_seconds = solves  # each solve's CPU seconds
    try:
        found = solver.witness_steps(instance, sample, False, Deadline(None))
    finally:
        solver.solve_seconds = None
    median_ms = 1000 * statistics.median(solves) if solves else 0.0
    return len(task.steps), tests, len(left), len(sample), len(found), median_ms


def _busy() -> None:
    """A second of pure Python on one core (jobs_part's yardstick of the machine)."""
    x = 0
    for i in range(10_000_000):
        x += i


def _capacity() -> float:
    """How many cores the machine gives two processes now: twice the wall of one busy loop
    alone over the wall of two at once (2.0 on an idle machine of two cores or more)."""
    command = [sys.executable, __file__, "--busy"]
    started = time.perf_counter()
    subprocess.run(command, check=True)
    alone = time.perf_counter() - started
    started = time.perf_counter()
    both = [subprocess.Popen(command) for _ in range(2)]
    for process in both:
        process.wait()
    return 2 * alone / (time.perf_counter() - started)


def jobs_part(corpus_folder: Path, large: Path, limit: float = 60.0) -> None:
    """--jobs 2 against --jobs 1 by the CLI (see the module's docstring)."""
    print(f"the machine gives two busy processes {_capacity():.2f} cores now (2.00 when idle)")
    rows = []
    for name in ("termes/p04", "blocks/p08"):
        domain = name.split("/")[0]
        rows.append((name, [str(corpus_folder / domain / "domain.pddl"),
                            str(corpus_folder / f"{name}.pddl"),
                            str(corpus_folder / f"{name}.plan")], None))
    for name in ("hanoi/p01",):
        rows.append((f"large {name}", [str(large / "hanoi" / "domain.pddl"),
                                       str(large / f"{name}.pddl"), str(large / f"{name}.plan")],
                     limit))
    print(f"{'triple':16} {'timeout':>7} {'jobs 1 s':>8} {'jobs 2 s':>8} {'speedup':>7} "
          f"{'same bytes':>10} {'decided 1':>9} {'decided 2':>9} {'per s ratio':>11}")
    for name, paths, timeout in rows:
        if not Path(paths[1]).is_file():
            print(f"{name}: no such triple, skipped")
            continue
        extra = ["--timeout", f"{timeout:g}"] if timeout else []
        walls, outputs, decided = [], [], []
        open_questions = None
        if timeout:
            child = subprocess.run([sys.executable, __file__, "--phases", *paths],
                                   capture_output=True, text=True, check=True)
            open_questions = int(child.stdout.split()[2])
        for jobs in ("1", "2"):
            seconds, _, code, stdout = run_cli("explain", *paths, "--format", "json",
                                               "--jobs", jobs, *extra)
            walls.append(seconds)
            outputs.append(stdout)
            if open_questions is not None and code in (0, 3):
                undecided = json.loads(stdout).get("undecided", {})
                # the questions the search settled: those the sound tests left, less what is
                # still undecided; a step never examined has its open questions unlisted, and
                # then the count is not made
                if not undecided.get("steps"):
                    decided.append(open_questions - len(undecided.get("facts", [])))
        if len(decided) == 2:
            rate = (decided[1] / walls[1]) / (decided[0] / walls[0]) if decided[0] else math.nan
            tail = f"{decided[0]:9d} {decided[1]:9d} {rate:11.2f}"
            print(f"{name:16} {timeout:7g} {walls[0]:8.2f} {walls[1]:8.2f} "
                  f"{walls[0] / walls[1]:7.2f} {'-':>10} {tail}  (of {open_questions} open)",
                  flush=True)
        else:
            print(f"{name:16} {'-':>7} {walls[0]:8.2f} {walls[1]:8.2f} "
                  f"{walls[0] / walls[1]:7.2f} {outputs[0] == outputs[1]!s:>10}", flush=True)


def hanoi_shares(large: Path, limit: float) -> None:
    """hanoi p01-p03 under --timeout with the default --jobs: the share of all the plan's
    questions decided (one per step and atom, whether the fact holding there demands the step,
    and one per step, whether it is superfluous), by the sound tests or the search; and, where
    every step was examined, the share of those the sound tests leave open that the search
    settled (as jobs_part counts them). The count of the open ones (the `--phases` child) runs
    the sound tests to the end, 8 minutes on p03, whose sound tests alone outlast the limit
    many times over: there it is not made."""
    for name in ("p01", "p02", "p03"):
        paths = [str(large / "hanoi" / "domain.pddl"), str(large / "hanoi" / f"{name}.pddl"),
                 str(large / "hanoi" / f"{name}.plan")]
        if not Path(paths[1]).is_file():
            print(f"hanoi {name}: no such triple, skipped")
            continue
        task = load(*paths).task
        seconds, _, code, stdout = run_cli("explain", *paths, "--format", "json", "--timeout",
                                           f"{limit:g}")
        undecided = json.loads(stdout).get("undecided", {}) if code in (0, 3) else {}
        facts, steps = len(undecided.get("facts", [])), len(undecided.get("steps", []))
        superfluous = len(undecided.get("superfluous", []))
        n, atoms = len(task.steps), len(task.atoms)
        # the facts of a step never examined are not listed: each of its atoms is one
        demands_left = facts + steps * atoms
        line = (f"hanoi {name} --timeout {limit:g}, default jobs: {seconds:.1f} s, exit {code}; "
                f"decided {1 - demands_left / (n * atoms):.0%} of {n * atoms} demander "
                f"questions and {1 - superfluous / n:.0%} of {n} superfluous ones; {steps} "
                "steps unexamined")
        if name != "p03" and not steps:
            child = subprocess.run([sys.executable, __file__, "--phases", *paths],
                                   capture_output=True, text=True, check=True)
            open_questions = int(child.stdout.split()[2])
            line += (f"; of {open_questions} questions open after the sound tests, {facts} "
                     f"undecided ({1 - facts / max(open_questions, 1):.0%} settled)")
        print(line, flush=True)


def batch_part(corpus_folder: Path) -> None:
    """`aspexplain batch` of the whole corpus, --jobs 1 against --jobs 2 (wall seconds), and
    whether the two give the same JSON files."""
    if not (corpus_folder / "INDEX.tsv").is_file():
        print(f"no corpus at {corpus_folder}: skipped")
        return
    walls, outs, lines = [], [], []
    with tempfile.TemporaryDirectory() as scratch:
        for jobs in ("1", "2"):
            out = Path(scratch) / jobs
            started = time.perf_counter()
            done = subprocess.run([sys.executable, "-m", "aspexplain", "batch",
                                   str(corpus_folder), "--out", str(out), "--jobs", jobs],
                                  capture_output=True, text=True, check=False)
            walls.append(time.perf_counter() - started)
            lines.append(done.stdout.strip())
            outs.append({p.relative_to(out): p.read_bytes() for p in out.rglob("*.json")})
        rows = [json.loads(line) for line in
                (Path(scratch) / "2" / "summary.jsonl").read_text().splitlines()]
    slowest = max(rows, key=lambda row: row["cpu_seconds"] or 0)
    print(f"batch of {len(outs[0])} corpus triples: --jobs 1 {walls[0]:.1f} s, --jobs 2 "
          f"{walls[1]:.1f} s, speedup {walls[0] / walls[1]:.2f}; the same JSON files: "
          f"{outs[0] == outs[1]}; the most CPU: {slowest['triple']} "
          f"{slowest['cpu_seconds']} s\n  {lines[1]}")


def dask_part(corpus_folder: Path) -> None:
    """termes p04 by --scheduler on a LocalCluster of two worker processes against --jobs 1
    (wall seconds, the same bytes?); skipped without the dask extra."""
    try:
        import distributed
    except ImportError:
        print("no dask extra (pip install 'aspexplain[dask]'): dask skipped")
        return
    paths = [str(corpus_folder / "termes" / name) for name in
             ("domain.pddl", "p04.pddl", "p04.plan")]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        shared, _, code, on_cluster = run_cli("explain", *paths, "--format", "json",
                                              "--scheduler", cluster.scheduler_address)
    alone, _, _, here = run_cli("explain", *paths, "--format", "json", "--jobs", "1")
    print(f"termes p04 on a LocalCluster of 2: {shared:.2f} s (exit {code}), --jobs 1 "
          f"{alone:.2f} s, speedup {alone / shared:.2f}; the same bytes: {on_cluster == here}")


def temporal_part(folder: Path) -> None:
    """Every triple of ../shared/corpus-temporal (its INDEX.tsv has named columns): the CLI
    end to end, `--format json` in full and with `--links causal`; the child's CPU seconds and
    peak memory of each, and the CPU ratio of full to causal."""
    index = folder / "INDEX.tsv"
    if not index.is_file():
        print(f"no temporal corpus at {folder}: skipped")
        return
    rows = [line.split("\t") for line in index.read_text().splitlines()]
    names = rows[0]
    print(f"{'triple':30} {'steps':>5} {'links':>5} {'demanders':>9} {'CPU s':>6} {'MB':>5} "
          f"{'causal CPU s':>12} {'ratio':>6} {'complete':>8}")
    ratios, cpus, memories = [], [], []
    for row in rows[1:]:
        entry = dict(zip(names, row, strict=True))
        paths = [str(folder / entry[key]) for key in ("domain_file", "problem", "plan_file")]
        _, memory, code, stdout = run_cli("explain", *paths, "--format", "json")
        cpu = _LAST_CPU[0]
        data = json.loads(stdout) if code == 0 else {}
        run_cli("explain", *paths, "--format", "json", "--links", "causal")
        causal = _LAST_CPU[0]
        ratios.append(cpu / causal)
        cpus.append(cpu)
        memories.append(memory)
        print(f"{entry['plan_file']:30} {entry['n_actions']:>5} {len(data.get('links', [])):5d} "
              f"{len(data.get('demanders', [])):9d} {cpu:6.2f} {memory:5d} {causal:12.2f} "
              f"{cpu / causal:6.2f} {'yes' if code == 0 and 'undecided' not in data else 'NO':>8}",
              flush=True)
    print(f"{folder.name}: {len(cpus)} triples; CPU s: median {statistics.median(cpus):.2f}, "
          f"max {max(cpus):.2f}; peak MB max {max(memories)}; full/causal CPU ratio: median "
          f"{statistics.median(ratios):.2f}, max {max(ratios):.2f}")


def main() -> int:
    if sys.argv[1:2] == ["--busy"]:  # the child of _capacity
        _busy()
        return 0
    if sys.argv[1:2] == ["--share"]:  # the child of clingo_share
        paths, limit = sys.argv[2:5], sys.argv[5:6]
        print(*_measure_share(paths, float(limit[0]) if limit else None))
        return 0
    if sys.argv[1:2] == ["--phases"]:  # the child of phases
        print(*_measure_phases(sys.argv[2:5]))
        return 0
    if sys.argv[1:2] == ["--load"]:  # the child of reading: CPU seconds of parsing, of load
        print(*_reading_cpu(*sys.argv[2:5]))
        return 0
    if sys.argv[1:2] == ["--grid"]:  # the child of reading that writes a generated problem
        _folder(grid(int(sys.argv[2]), 100), sys.argv[3])
        return 0
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", type=Path, default=REPO.parent / "shared" / "corpus")
    parser.add_argument("--corpus-large", type=Path,
                        default=REPO.parent / "shared" / "corpus-large")
    parser.add_argument("--corpus-adl", type=Path, default=REPO.parent / "shared" / "corpus-adl")
    parser.add_argument("--corpus-temporal", type=Path,
                        default=REPO.parent / "shared" / "corpus-temporal")
    parser.add_argument("--large-timeout", type=float, default=60.0,
                        help="--timeout for each corpus-large triple (default: 60)")
    parser.add_argument("--only",
                        default="corpus,large,corpus-adl,temporal,doors,sat,repeats,timeout,"
                        "startup,report,reading,why,minimize,exactness,phases,plan,jobs,batch,"
                        "dask",
                        help="comma-separated parts to run (default: all)")
    parser.add_argument("--plain-limit", type=float, default=60.0,
                        help="seconds the plain ASP search may take per triple (exactness)")
    parser.add_argument("--baseline-limit", type=float, default=300.0,
                        help="seconds the paper tool's algorithm may take per plan")
    arguments = parser.parse_args()
    parts = set(arguments.only.split(","))
    # every child caches its byte code, as a user's Python does: where PYTHONDONTWRITEBYTECODE
    # is set (as on this workplace's machines), each run compiled the modules changed since
    # their cached byte code was written, up to the whole package (0.15 s of coke's 0.28 s)
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    if "corpus" in parts:
        corpus(arguments.corpus)
    if "large" in parts:
        corpus(arguments.corpus_large, timeout=arguments.large_timeout, causal=False)
    if "corpus-adl" in parts:
        corpus(arguments.corpus_adl)
    if "temporal" in parts:
        temporal_part(arguments.corpus_temporal)
    if "doors" in parts:
        doors_family(arguments.baseline_limit)
    if "sat" in parts:
        sat_family()
    if "repeats" in parts:
        repeats()
    if "timeout" in parts:
        overshoot()
        before_search_overshoot()
    if "startup" in parts:
        startup()
    if "why" in parts:
        witnesses_part(arguments.corpus)
    if "minimize" in parts:
        minimize_part(arguments.corpus)
    if "report" in parts:
        report(arguments.corpus)
    if "reading" in parts:
        reading([arguments.corpus, arguments.corpus_large])
    if "exactness" in parts:
        exactness(arguments.corpus, arguments.plain_limit)
    if "phases" in parts:
        phases(arguments.corpus, arguments.corpus_large)
    if "plan" in parts:
        plan_part(arguments.corpus)
    if "jobs" in parts:
        jobs_part(arguments.corpus, arguments.corpus_large, arguments.large_timeout)
        hanoi_shares(arguments.corpus_large, arguments.large_timeout)
    if "batch" in parts:
        batch_part(arguments.corpus)
    if "dask" in parts:
        dask_part(arguments.corpus)
    return 0


if __name__ == "__main__":
    sys.exit(main())
