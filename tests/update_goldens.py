"""Regenerate the golden outputs: run deliberately, then review the diff like code.

    python tests/update_goldens.py

It also rewrites tests/data/default-wording/names.tsv, the table of every corpus and example
name with its default phrase (tests/names_table.py; read its diff too).
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from conftest import EXAMPLES, REPO, run_cli
from names_table import write_table
from test_examples import RUNS, golden_args, summary_golden
from test_focus import FOCUS, FOCUS_RUNS
from test_naming import (
    CORPUS_PARAGRAPHS,
    DEFAULT_WORDING,
    LEXICONS,
    STARTERS,
    corpus_paragraph_args,
    corpus_paragraph_skip,
    starter_args,
    without_lexicon,
)
from test_pictures import DOT_GOLDEN, dot_args
from test_plan import (
    COSTS_RUNS,
    GRIPPER,
    GRIPPER_GOLDEN,
    GRIPPER_WHYNOT,
    WHYNOT_RUNS,
    costs_args,
    costs_golden,
    gripper_args,
    gripper_whynot_args,
    gripper_whynot_golden,
    whynot_args,
    whynot_golden,
)
from test_verbalize import BLOCKS_GOLDEN, BRIEF, BRIEF_RUNS, blocks_args, brief_args
from test_why import WHY_RUNS, golden, golden_outputs


def _write(args: list[str], target: Path) -> bool:
    result = run_cli(*args)
    if result.returncode != 0:
        print(result.stderr, file=sys.stderr)
        return False
    target.write_text(result.stdout)
    print(f"wrote {target.relative_to(REPO)}")
    return True


def main() -> int:
    for run, (folder, _, expected) in RUNS.items():
        for suffix, extra in ((".json", ["--format", "json"]), (".txt", [])):
            if not _write(golden_args(run) + extra, EXAMPLES / folder / f"{expected}{suffix}"):
                return 1
        if not _write(*summary_golden(run)):
            return 1
    if blocks_args() and not _write(blocks_args(), BLOCKS_GOLDEN):
        return 1
    BRIEF.mkdir(exist_ok=True)
    for name, inputs in BRIEF_RUNS.items():
        if Path(inputs[0]).exists() and not _write(brief_args(name), BRIEF / f"{name}.txt"):
            return 1
    for run in WHY_RUNS:  # explain --why, why on every step, minimize
        for kind, output in golden_outputs(run).items():
            if output is None:
                print(f"{run}: {kind} failed", file=sys.stderr)
                return 1
            golden(run, kind).write_text(output)
            print(f"wrote {golden(run, kind).relative_to(REPO)}")
    if not _write(dot_args(), DOT_GOLDEN):
        return 1
    if not _plans():
        return 1
    return _default_wording()


def _plans() -> bool:
    """The door's whynot answers; the plan and whynot answers of the domain with costs;
    gripper p01's plan and whynot answers, with the corpus."""
    for name in WHYNOT_RUNS:
        for suffix, extra in ((".txt", []), (".json", ["--format", "json"])):
            if not _write(whynot_args(name) + extra, whynot_golden(name, suffix)):
                return False
    for name in COSTS_RUNS:
        kinds = [(".txt", [])] + ([(".json", ["--format", "json"])] if name != "plan" else [])
        for suffix, extra in kinds:
            if not _write(costs_args(name) + extra, costs_golden(name, suffix)):
                return False
    if not (GRIPPER / "p01.pddl").is_file():
        print(f"skipped the gripper goldens: no corpus at {GRIPPER}")
        return True
    if not _write(gripper_args(), GRIPPER_GOLDEN):
        return False
    return all(_write(gripper_whynot_args(name), gripper_whynot_golden(name))
               for name in GRIPPER_WHYNOT)


def _default_wording() -> int:
    """The examples without their lexicons, corpus paragraphs, starter lexicons, the table
    of names."""
    print(f"wrote {write_table().relative_to(REPO)}")
    for run in RUNS:
        with tempfile.TemporaryDirectory() as folder:
            if not _write(without_lexicon(run, Path(folder)), DEFAULT_WORDING / f"{run}.txt"):
                return 1
    for name in CORPUS_PARAGRAPHS:
        reason = corpus_paragraph_skip(name)
        if reason:
            print(f"skipped {name}: {reason}")
        elif not _write(corpus_paragraph_args(name), DEFAULT_WORDING / f"{name}.txt"):
            return 1
    for name, (domain, _) in STARTERS.items():
        if domain.is_file() and not _write(starter_args(name), LEXICONS / f"{name}.toml"):
            return 1
    for name, args in FOCUS_RUNS.items():
        if Path(args[1]).exists() and not _write(args, FOCUS / f"{name}.txt"):
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
