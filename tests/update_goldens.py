"""Regenerate the golden outputs: run deliberately, then review the diff like code.

    python tests/update_goldens.py
"""

from __future__ import annotations

import sys
from pathlib import Path

from conftest import EXAMPLES, REPO, run_cli
from test_examples import RUNS, golden_args, summary_golden
from test_verbalize import BLOCKS_GOLDEN, blocks_args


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
    return 0


if __name__ == "__main__":
    sys.exit(main())
