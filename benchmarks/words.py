"""How speakable the words are: sentence and paragraph lengths, repeats and the summary's
coverage on the corpus p01/p02 plans without a lexicon (issue 23's "Done when").

    python benchmarks/words.py [--corpus DIR ...] [--problems p01,p02]

For every triple, `aspexplain explain --format json --summary` and `explain --format json --why`
are run by the CLI of the interpreter running this script (`sys.executable -m aspexplain`), so
the same script measures any installed version: run it with another worktree's venv to compare.
Per plan it prints the words per sentence (median, max), the sentences over 60 words, the
sentences said twice in one paragraph or in the summary, the words per step paragraph (median,
max), the summary's words and sentences, the goal facts the summary leaves out (a goal fact is
the fact of a link to the goal; the summary covers it when one of its sentences words such a
link), and the longest counterfactual sentence `--why` adds. The last lines total them over
all plans.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parent.parent
CORPORA = [REPO.parent / "shared" / "corpus", REPO.parent / "shared" / "corpus-adl"]
LONG = 60  # words: a sentence longer than this is too long to say


def _run(*args: str) -> dict[str, Any] | None:
    result = subprocess.run([sys.executable, "-m", "aspexplain", *args],
                            capture_output=True, text=True, check=False)
    if result.returncode != 0:
        print(f"  exit {result.returncode}: {result.stderr.strip()[:200]}")
        return None
    return json.loads(result.stdout)


def _words(text: str) -> int:
    return len(text.split())


def _repeats(sentences: list[dict[str, Any]]) -> int:
    texts = [s["text"] for s in sentences]
    return len(texts) - len(set(texts))


def _triples(folders: list[Path], problems: list[str]) -> list[tuple[str, list[str]]]:
    found = []
    for folder in folders:
        index = folder / "INDEX.tsv"
        if not index.is_file():
            print(f"no corpus at {folder}: skipped")
            continue
        for line in index.read_text().splitlines()[1:]:
            domain, problem, plan, *_ = line.split("\t")
            if Path(problem).stem in problems:
                found.append((f"{domain}/{Path(problem).stem}",
                              [str(folder / domain / "domain.pddl"), str(folder / problem),
                               str(folder / plan)]))
    return found


def measure(name: str, paths: list[str]) -> dict[str, Any] | None:
    data = _run("explain", *paths, "--no-lexicon", "--format", "json", "--summary")
    why = _run("explain", *paths, "--no-lexicon", "--format", "json", "--why")
    if data is None or why is None:
        return None
    sentences = [s for entry in data["explanations"] for s in entry["sentences"]]
    lengths = [_words(s["text"]) for s in sentences] or [0]
    paragraphs = [_words(entry["text"]) for entry in data["explanations"]] or [0]
    summary = data["summary"]
    goal_facts = {link["fact"] for link in data["links"] if link["consumer"] == "goal"}
    covered = {link["fact"] for s in summary["sentences"] for link in s["links"]
               if link["consumer"] == "goal"}
    # --why adds each step's counterfactual sentences after its paragraph's
    why_lengths = [_words(s["text"]) for entry, plain in zip(why["explanations"],
                                                             data["explanations"], strict=True)
                   for s in entry["sentences"][len(plain["sentences"]):]] or [0]
    return {
        "name": name,
        "sentences": len(sentences),
        "median": statistics.median(lengths),
        "max": max(lengths),
        "long": sum(length > LONG for length in lengths),
        "repeats": sum(_repeats(entry["sentences"]) for entry in data["explanations"]),
        "step_median": statistics.median(paragraphs),
        "step_max": max(paragraphs),
        "summary_words": _words(summary["text"]),
        "summary_sentences": len(summary["sentences"]),
        "summary_repeats": _repeats(summary["sentences"]),
        "goal_facts": len(goal_facts),
        "missing": len(goal_facts - covered),
        "why_max": max(why_lengths),
        "why_long": sum(length > LONG for length in why_lengths),
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", type=Path, action="append",
                        help="a corpus folder with INDEX.tsv (default: ../shared/corpus and "
                        "../shared/corpus-adl)")
    parser.add_argument("--problems", default="p01,p02", help="problem names to measure")
    arguments = parser.parse_args()
    rows = []
    print(f"{'plan':24} {'sent':>5} {'med':>4} {'max':>4} {'>60':>4} {'rep':>4} "
          f"{'step med':>8} {'step max':>8} {'sum w':>6} {'sum s':>5} {'sum rep':>7} "
          f"{'goals':>5} {'miss':>4} {'why max':>7} {'why>60':>6}")
    for name, paths in _triples(arguments.corpus or CORPORA, arguments.problems.split(",")):
        row = measure(name, paths)
        if row is None:
            print(f"{name:24} failed")
            continue
        rows.append(row)
        print(f"{name:24} {row['sentences']:5d} {row['median']:4g} {row['max']:4d} "
              f"{row['long']:4d} {row['repeats']:4d} {row['step_median']:8g} "
              f"{row['step_max']:8d} {row['summary_words']:6d} {row['summary_sentences']:5d} "
              f"{row['summary_repeats']:7d} {row['goal_facts']:5d} {row['missing']:4d} "
              f"{row['why_max']:7d} {row['why_long']:6d}", flush=True)
    if not rows:
        return 1
    total = sum(row["sentences"] for row in rows)
    print(f"{len(rows)} plans, {total} sentences: words per sentence median of medians "
          f"{statistics.median(r['median'] for r in rows):g}, max {max(r['max'] for r in rows)}; "
          f"over {LONG} words {sum(r['long'] for r in rows)}; said twice in a paragraph "
          f"{sum(r['repeats'] for r in rows)}")
    print(f"words per step paragraph: median of medians "
          f"{statistics.median(r['step_median'] for r in rows):g}, max "
          f"{max(r['step_max'] for r in rows)}")
    print(f"summary words: median {statistics.median(r['summary_words'] for r in rows):g}, max "
          f"{max(r['summary_words'] for r in rows)}, over 150: "
          f"{sum(r['summary_words'] > 150 for r in rows)} plans; said twice in a summary "
          f"{sum(r['summary_repeats'] for r in rows)}; goal facts missing "
          f"{sum(r['missing'] for r in rows)} of {sum(r['goal_facts'] for r in rows)} "
          f"(in {sum(r['missing'] > 0 for r in rows)} plans)")
    print(f"--why sentences: max {max(r['why_max'] for r in rows)} words, over {LONG} words "
          f"{sum(r['why_long'] for r in rows)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
