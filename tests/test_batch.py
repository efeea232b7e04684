"""`aspexplain batch`: many triples in one call, a summary table, --resume (issue 24, item 3).

Run by the CLI as a user would. Each triple's JSON must be what `explain --format json` prints
for it, byte for byte; a failing triple is a row with its error and the batch goes on.
"""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import pytest

from aspexplain.cli.batch import COLUMNS
from conftest import (
    CORPUS,
    CORPUS_TEMPORAL,
    EXAMPLES,
    corpus_triples,
    process_group,
    run_cli,
    temporal_triples,
)


def _inputs(tmp_path: Path) -> Path:
    """A tree of two example folders and a folder whose plan is invalid."""
    tree = tmp_path / "in"
    for name in ("coke", "door"):
        shutil.copytree(EXAMPLES / name, tree / name)
    bad = tree / "bad"
    bad.mkdir()
    for name in ("domain.pddl", "problem.pddl"):
        shutil.copy(EXAMPLES / "coke" / name, bad / name)
    (bad / "plan").write_text("(RefillFridge coke)\n")
    return tree


def _rows(out: Path) -> list[dict[str, object]]:
    lines = (out / "summary.jsonl").read_text(encoding="utf-8").splitlines()
    return [json.loads(line) for line in lines]


def test_a_tree_gives_each_triple_its_json_and_a_row(tmp_path: Path) -> None:
    tree, out = _inputs(tmp_path), tmp_path / "out"
    done = run_cli("batch", str(tree), "--out", str(out), "--jobs", "2")
    assert done.returncode == 2, done.stderr  # one triple failed, the batch went on
    assert done.stderr == ""
    assert "3 triples" in done.stdout and "1 failed" in done.stdout
    rows = {row["triple"]: row for row in _rows(out)}
    assert list(rows) == ["bad", "coke", "door"]  # in the order of the triples
    for name in ("coke", "door"):
        alone = run_cli("explain", str(tree / name), "--format", "json", "--jobs", "1")
        assert (out / f"{name}.json").read_text(encoding="utf-8") == alone.stdout
        explained = json.loads(alone.stdout)
        row = rows[name]
        assert row["steps"] == len(explained["plan"])
        assert row["links"] == len(explained["links"])
        assert row["d_links"] + row["e_links"] == row["links"]  # type: ignore[operator]
        assert row["causal_links"] == len(explained["causal_links"])
        assert row["superfluous_steps"] == len(explained["superfluous_steps"])
        assert row["complete"] is True and row["error"] is None
        assert row["cpu_seconds"] > 0 and row["peak_mb"] > 0  # type: ignore[operator]
    assert "step 0 (RefillFridge coke) is not applicable" in str(rows["bad"]["error"])
    assert rows["bad"]["complete"] is False and not (out / "bad.json").exists()
    with (out / "summary.csv").open(encoding="utf-8") as stream:
        table = list(csv.reader(stream))
    assert tuple(table[0]) == COLUMNS
    assert [line[0] for line in table[1:]] == ["bad", "coke", "door"]
    assert table[2][COLUMNS.index("complete")] == "yes"


def test_resume_skips_what_is_done_and_a_second_run_without_it_is_refused(
        tmp_path: Path) -> None:
    tree, out = _inputs(tmp_path), tmp_path / "out"
    assert run_cli("batch", str(tree), "--out", str(out)).returncode == 2
    refused = run_cli("batch", str(tree), "--out", str(out))
    assert refused.returncode == 2 and refused.stdout == ""
    assert refused.stderr.count("\n") == 1 and "--resume" in refused.stderr
    first = (out / "summary.jsonl").read_text(encoding="utf-8")
    again = run_cli("batch", str(tree), "--out", str(out), "--resume")
    assert "0 explained now, 3 done before" in again.stdout
    assert (out / "summary.jsonl").read_text(encoding="utf-8") == first
    # a row taken away is done again, and only it
    kept = [line for line in first.splitlines() if '"door"' not in line]
    (out / "summary.jsonl").write_text("\n".join(kept) + "\n", encoding="utf-8")
    (out / "door.json").unlink()
    resumed = run_cli("batch", str(tree), "--out", str(out), "--resume")
    assert "1 explained now, 2 done before" in resumed.stdout
    assert [row["triple"] for row in _rows(out)] == ["bad", "coke", "door"]
    assert (out / "door.json").is_file()


def test_an_index_and_a_list_name_their_triples(tmp_path: Path) -> None:
    tree = _inputs(tmp_path)
    index = tree / "INDEX.tsv"
    index.write_text("domain\tproblem\tplan_file\tplan_length\n"
                     "coke\tcoke/problem.pddl\tcoke/plan\t2\n", encoding="utf-8")
    listing = tmp_path / "triples.txt"
    listing.write_text("# the door, then a folder\n"
                       "in/door/domain.pddl in/door/problem.pddl in/door/plan\n\nin/coke\n",
                       encoding="utf-8")
    out = tmp_path / "out"
    done = run_cli("batch", str(index), str(listing), "--out", str(out))
    assert done.returncode == 0, done.stderr
    assert [row["triple"] for row in _rows(out)] == ["coke/problem", "in/door/problem",
                                                     "in/coke"]
    assert all(row["complete"] for row in _rows(out))


def test_report_writes_each_triples_html_beside_its_json(tmp_path: Path) -> None:
    tree, out = tmp_path / "in", tmp_path / "out"
    shutil.copytree(EXAMPLES / "door", tree / "door")
    assert run_cli("batch", str(tree), "--out", str(out), "--report").returncode == 0
    page = tmp_path / "door.html"
    assert run_cli("report", str(tree / "door"), "-o", str(page)).returncode == 0
    assert (out / "door.html").read_bytes() == page.read_bytes()


def test_timeout_is_per_triple_and_marks_the_row_incomplete(tmp_path: Path) -> None:
    tree, out = tmp_path / "in", tmp_path / "out"
    shutil.copytree(EXAMPLES / "door", tree / "door")
    done = run_cli("batch", str(tree), "--out", str(out), "--timeout", "1e-9")
    assert done.returncode in (2, 3), done  # cut short: partial (3), or before anything (2)
    row = _rows(out)[0]
    assert row["complete"] is False
    assert (row["error"] is None) == (done.returncode == 3)


@pytest.mark.parametrize(("arguments", "said"), [
    (["{tree}"], "--out DIR is required"),
    (["{tree}", "--out", "{tree}/coke/plan"], "is not a folder"),
    (["{tmp}/nowhere", "--out", "{tmp}/out"], "is not there"),
    (["{tree}", "--out", "{tmp}/out", "--jobs", "0"], "--jobs"),
    (["{tree}/coke/plan", "--out", "{tmp}/out"], "a line is DOMAIN PROBLEM PLAN"),
    (["{tree}/coke/lexicon.toml", "--out", "{tmp}/out"], "a line is DOMAIN PROBLEM PLAN"),
])
def test_bad_usage_is_one_line_and_exit_2(arguments: list[str], said: str,
                                          tmp_path: Path) -> None:
    tree = _inputs(tmp_path)
    given = [a.replace("{tree}", str(tree)).replace("{tmp}", str(tmp_path)) for a in arguments]
    done = run_cli("batch", *given)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and said in done.stderr, done.stderr


@pytest.mark.skipif(not corpus_triples(), reason=f"no IPC corpus at {CORPUS}")
def test_a_corpus_domain_is_explained_as_explain_does(tmp_path: Path) -> None:
    out = tmp_path / "out"
    done = run_cli("batch", str(CORPUS / "gripper"), "--out", str(out), "--jobs", "2")
    assert done.returncode == 0, done.stderr
    rows = _rows(out)
    expected = [t for t in corpus_triples() if t.name.startswith("gripper/")]
    assert [row["triple"] for row in rows] == [t.name for t in expected]
    for triple, row in zip(expected, rows, strict=True):
        assert row["steps"] == triple.length and row["complete"] is True
    first = expected[0]
    alone = run_cli("explain", str(first.domain), str(first.problem), str(first.plan),
                    "--format", "json")
    assert (out / f"{first.name}.json").read_text(encoding="utf-8") == alone.stdout


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
@pytest.mark.skipif(not corpus_triples(), reason=f"no IPC corpus at {CORPUS}")
def test_ctrl_c_stops_the_batch_and_its_children_exit_130(tmp_path: Path) -> None:
    import os
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "out"
    child = subprocess.Popen([sys.executable, "-m", "aspexplain", "batch", str(CORPUS / "termes"),
                              "--out", str(out), "--jobs", "2"], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, start_new_session=True)
    for _ in range(600):  # until both triples' processes run: waits, does not time
        if len(process_group(child.pid)) >= 3 or child.poll() is not None:
            break
        time.sleep(0.1)
    os.killpg(child.pid, signal.SIGINT)  # as a terminal does: the whole group
    stdout, stderr = child.communicate(timeout=120)
    assert (child.returncode, stdout, stderr) == (130, "", "aspexplain: interrupted\n")
    assert process_group(child.pid) == []
    rows = _rows(out) if (out / "summary.jsonl").exists() else []
    assert all(row["error"] is None for row in rows)  # no row for a triple cut short


def test_max_input_mb_is_each_triples_limit(tmp_path: Path) -> None:
    tree, out = tmp_path / "in", tmp_path / "out"
    shutil.copytree(EXAMPLES / "door", tree / "door")
    done = run_cli("batch", str(tree), "--out", str(out), "--max-input-mb", "0.0001")
    assert done.returncode == 2
    assert "over the input limit" in str(_rows(out)[0]["error"])


def test_names_stay_inside_out(tmp_path: Path) -> None:
    tree = _inputs(tmp_path)
    listing = tmp_path / "list" / "triples.txt"
    listing.parent.mkdir()
    door = tree / "door"
    listing.write_text(f"{door}/domain.pddl {door}/problem.pddl {door}/plan\n"
                       "../in/coke\n", encoding="utf-8")
    out = tmp_path / "out"
    assert run_cli("batch", str(listing), "--out", str(out)).returncode == 0
    written = sorted(p.relative_to(out).as_posix() for p in out.rglob("*.json"))
    assert written == ["in/coke.json", f"{door.relative_to(door.anchor).as_posix()}/problem.json"]
    assert not (door / "problem.json").exists()


def test_temporal_triples_and_epsilon_go_to_each_triple(tmp_path: Path) -> None:
    """A tree of temporal and sequential folders: --epsilon reaches each triple's explain, so
    a temporal plan is checked with it (5 is too little for the door's snaps 3.01 apart) and a
    sequential one refuses it, each in its row."""
    tree = tmp_path / "in"
    for name in ("door-temporal", "coke"):
        shutil.copytree(EXAMPLES / name, tree / name)
    out = tmp_path / "out"
    done = run_cli("batch", str(tree), "--out", str(out), "--epsilon", "0.001")
    assert done.returncode == 2 and "1 failed" in done.stdout, done
    rows = {row["triple"]: row for row in _rows(out)}
    alone = run_cli("explain", str(tree / "door-temporal"), "--format", "json")
    assert (out / "door-temporal.json").read_text(encoding="utf-8") == alone.stdout
    assert rows["door-temporal"]["complete"] is True
    assert "--epsilon: the plan is sequential" in str(rows["coke"]["error"])
    wide = tmp_path / "wide"
    done = run_cli("batch", str(tree / "door-temporal"), "--out", str(wide), "--epsilon", "5")
    assert done.returncode == 2
    assert "at least 5 apart (--epsilon)" in str(_rows(wide)[0]["error"])


@pytest.mark.skipif(not temporal_triples(), reason=f"no temporal corpus at {CORPUS_TEMPORAL}")
def test_the_temporal_corpus_layout_by_tree_and_by_index(tmp_path: Path) -> None:
    """../shared/corpus-temporal's layout (DOMAIN/domain.pddl, pNN.pddl, pNN.plan) and its
    INDEX.tsv (with a domain_file column) name the same triples: two of its domains here."""
    tree = tmp_path / "in"
    for name in ("match-cellar", "depots-time-simple"):
        shutil.copytree(CORPUS_TEMPORAL / name, tree / name)
    lines = (CORPUS_TEMPORAL / "INDEX.tsv").read_text(encoding="utf-8").splitlines()
    kept = [line for line in lines[1:] if line.split("\t")[0] in ("match-cellar",
                                                                   "depots-time-simple")]
    by_tree, by_index = tmp_path / "tree", tmp_path / "index"
    assert run_cli("batch", str(tree), "--out", str(by_tree), "--jobs", "2").returncode == 0
    (tree / "INDEX.tsv").write_text("\n".join([lines[0], *kept]) + "\n", encoding="utf-8")
    assert run_cli("batch", str(tree), "--out", str(by_index)).returncode == 0
    written = sorted(p.relative_to(by_tree).as_posix() for p in by_tree.rglob("*.json"))
    assert len(written) == len(kept) == 7
    for name in written:
        assert (by_index / name).read_bytes() == (by_tree / name).read_bytes(), name
    folder = tree / "match-cellar"
    alone = run_cli("explain", str(folder / "domain.pddl"), str(folder / "p02.pddl"),
                    str(folder / "p02.plan"), "--format", "json")
    assert (by_tree / "match-cellar" / "p02.json").read_text(encoding="utf-8") == alone.stdout
    assert '"schedule"' in alone.stdout
