"""Explain every triple of a corpus once, by the CLI of the Python that runs this script:
one command for the whole corpus, to time two checkouts side by side with farm-bench.

    farm-bench -n 3 --vs 'OTHER/.venv/bin/python benchmarks/corpus_pass.py' -- \\
        .venv/bin/python benchmarks/corpus_pass.py

Each triple is explained with `--format json` in a fresh process, as a user runs it; the exit
code is 1 if any triple fails. The corpus is ../shared/corpus (or the folder given); the
arguments after the folder go to every `explain` (`corpus_pass.py FOLDER --jobs 1`: one
process, to compare with a checkout from before --jobs).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def main() -> int:
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else REPO.parent / "shared" / "corpus"
    extra = sys.argv[2:]
    failed = 0
    for line in (folder / "INDEX.tsv").read_text().splitlines()[1:]:
        domain, problem, plan, *_ = line.split("\t")
        paths = [str(folder / domain / "domain.pddl"), str(folder / problem), str(folder / plan)]
        result = subprocess.run([sys.executable, "-m", "aspexplain", "explain", *paths,
                                 "--format", "json", *extra], capture_output=True, check=False)
        failed |= result.returncode != 0
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
