"""Pictures of the plan: the DOT graph (`--format dot`) and the HTML report (`report`).

What a browser does with the report is in test_report_browser.py; here, what the files hold.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path

import pytest

import aspexplain
from aspexplain.api import explain_task
from aspexplain.show.pictures import fact_phrases, link_arcs
from aspexplain.show.report import ReportExtras, to_html
from aspexplain.task.sources import load
from aspexplain.words.lexicon import Lexicon
from conftest import CORPUS, DATA, EXAMPLES, REPO, needs_corpus, run_cli
from test_examples import RUNS, golden_args

sys.path.insert(0, str(REPO / "benchmarks"))
from families import random_3cnf, sat_reduction

DOT_GOLDEN = EXAMPLES / "door" / "expected.dot"
DOOR = str(EXAMPLES / "door")
PUBLISHED = str(DATA / "door-as-published")
PICTURES_PAGE = (REPO / "docs" / "pictures.md").read_text()


def dot_args() -> list[str]:
    return [*golden_args("door"), "--format", "dot"]


def test_dot_of_the_door_matches_golden() -> None:
    result = run_cli(*dot_args())
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert result.stdout == DOT_GOLDEN.read_text()


def _edges(dot: str) -> list[str]:
    return [line.strip() for line in dot.splitlines()
            if "->" in line and "style=invis" not in line]


def test_dot_draws_each_link_kind_in_its_style() -> None:
    dot = run_cli(*dot_args()).stdout
    edges = _edges(dot)
    dashed = [e for e in edges if "style=dashed" in e]
    # the door's 4 D-links join 3 pairs of nodes, its 4 E-links 4 pairs
    assert len(dashed) == 3 and all('color="#b8322a"' in e for e in dashed)
    assert len(edges) - len(dashed) == 4
    assert all('color="#1f5fa6"' in e for e in edges if e not in dashed)
    assert 'init -> s0 [style=dashed, color="#b8322a", fontcolor="#b8322a", label="not being ' \
        'in the lab\\nthe lab door being closed"];' in edges


def test_dot_with_causal_links_draws_only_those() -> None:
    result = run_cli(*dot_args(), "--links", "causal")
    assert result.returncode == 0, result.stderr
    edges = _edges(result.stdout)
    causal = aspexplain.explain(EXAMPLES / "door" / "domain.pddl",
                                EXAMPLES / "door" / "problem.pddl",
                                EXAMPLES / "door" / "plan").causal_links
    assert len(edges) == len({(c.producer, c.consumer) for c in causal}) == 4
    assert not any("dashed" in e for e in edges)


def test_dot_greys_superfluous_steps() -> None:
    result = run_cli("explain", PUBLISHED, "--format", "dot")
    assert result.returncode == 0
    nodes = {line.split()[0]: line for line in result.stdout.splitlines()
             if re.match(r"\s+s\d+ \[", line)}
    assert "superfluous" in nodes["s0"] and 'color="#9a9a9a"' in nodes["s0"]
    assert "superfluous" in nodes["s2"]
    assert "superfluous" not in nodes["s1"] and "color" not in nodes["s1"]


def test_dot_does_not_go_with_step() -> None:
    result = run_cli(*dot_args(), "--step", "1")
    assert result.returncode == 2
    assert result.stdout == ""
    assert "--format dot draws the whole plan" in result.stderr
    assert len(result.stderr.splitlines()) == 1


def test_dot_quotes_names_and_phrases(tmp_path: Path) -> None:
    """A phrase with quotes and backslashes cannot end a DOT string early."""
    shutil.copytree(EXAMPLES / "door", tmp_path / "door")
    lexicon = tmp_path / "door" / "lexicon.toml"
    lexicon.write_text(lexicon.read_text().replace(
        '"the lab door being open"', "'the \"lab\" door \\ open'"))
    result = run_cli("explain", str(tmp_path / "door"), "--format", "dot")
    assert result.returncode == 0, result.stderr
    assert 'label="the \\"lab\\" door \\\\ open"' in result.stdout


DOT_RUNS = [[*golden_args(run), "--format", "dot"] for run in sorted(RUNS)]
DOT_RUNS += [[*dot_args(), "--links", "causal"], ["explain", PUBLISHED, "--format", "dot"]]


@pytest.mark.skipif(shutil.which("dot") is None,
                    reason="Graphviz's dot is not installed (apt-get install graphviz)")
@pytest.mark.parametrize("args", DOT_RUNS, ids=lambda args: " ".join(Path(a).name for a in args))
def test_dot_renders_without_warnings(args: list[str]) -> None:
    graph = run_cli(*args)
    assert graph.returncode == 0, graph.stderr
    rendered = subprocess.run(["dot", "-Tsvg"], input=graph.stdout, capture_output=True,
                              text=True, check=False, timeout=120)
    assert rendered.returncode == 0
    assert rendered.stderr == ""  # no warning of Graphviz's
    assert rendered.stdout.count('class="edge"') >= len(_edges(graph.stdout))


class _Page(HTMLParser):
    """The report's elements, for checks on what it holds and what it would load."""

    def __init__(self) -> None:
        super().__init__()
        self.links: list[dict[str, str | None]] = []
        self.nodes: list[dict[str, str | None]] = []
        self.loads: list[str] = []
        self.tags: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        attributes = dict(attrs)
        self.tags.append(tag)
        classes = (attributes.get("class") or "").split()
        if tag == "g" and "link" in classes:
            self.links.append(attributes)
        if tag == "g" and "node" in classes:
            self.nodes.append(attributes)
        for name in ("src", "href", "xlink:href", "srcset", "action", "data"):
            if attributes.get(name):
                self.loads.append(f"{tag} {name}={attributes[name]}")


def _parse(html: str) -> _Page:
    page = _Page()
    page.feed(html)
    return page


def _report(*inputs: str) -> str:
    result = run_cli("report", *inputs)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_report_is_self_contained_and_holds_every_link() -> None:
    html = _report(DOOR)
    page = _parse(html)
    assert page.loads == []  # nothing fetched: no src, no href
    assert not set(page.tags) & {"link", "img", "iframe", "object", "embed"}
    assert "http://" not in html and "https://" not in html and "url(" not in html
    assert "default-src 'none'" in html  # the page's policy forbids any load
    data = json.loads(run_cli("explain", DOOR, "--format", "json").stdout)
    drawn = {(link["data-kind"], link["data-from"], link["data-to"], link["data-fact"])
             for link in page.links}
    expected = {(link["type"], str(link["producer"]), str(link["consumer"]), link["fact"])
                for link in data["links"]}
    expected |= {("C", str(link["producer"]), str(link["consumer"]), link["fact"])
                 for link in data["causal_links"]}
    assert drawn == expected
    assert len(page.links) == len(expected)
    assert [node["data-node"] for node in page.nodes] == ["init", "0", "1", "2", "goal"]
    for entry in data["explanations"]:  # every paragraph is there, escaped as HTML
        assert f'<p class="text">{entry["text"]}</p>' in html


def test_report_is_byte_identical_across_runs(tmp_path: Path) -> None:
    first, second = tmp_path / "a.html", tmp_path / "b.html"
    for target in (first, second):
        result = run_cli("report", DOOR, "-o", str(target))
        assert result.returncode == 0 and result.stdout == "" and result.stderr == ""
    assert first.read_bytes() == second.read_bytes() == _report(DOOR).encode()


def test_report_marks_superfluous_steps() -> None:
    result = run_cli("report", PUBLISHED)
    assert result.returncode == 0
    assert "superfluous step(s)" in result.stderr  # the same warning as explain's
    page = _parse(result.stdout)
    marked = [node["data-node"] for node in page.nodes if "superfluous" in node["class"]]
    assert marked == ["0", "2"]
    assert '<section class="step superfluous" id="step-0"' in result.stdout
    assert '<section class="step" id="step-1"' in result.stdout


def test_report_to_an_unwritable_file_is_one_line(tmp_path: Path) -> None:
    result = run_cli("report", DOOR, "-o", str(tmp_path / "missing" / "door.html"))
    assert result.returncode == 74
    assert result.stderr.startswith("aspexplain: cannot write the output: ")
    assert "No such file or directory" in result.stderr
    assert len(result.stderr.splitlines()) == 1


def test_report_of_an_invalid_plan_is_the_validation_error() -> None:
    result = run_cli("report", str(EXAMPLES / "coke" / "domain.pddl"),
                     str(EXAMPLES / "coke" / "problem.pddl"), "(Serve coke)")
    assert result.returncode == 1
    assert result.stdout == ""
    assert "goal" in result.stderr


def _door() -> tuple[aspexplain.Explanation, object]:
    folder = EXAMPLES / "door"
    loaded = load(folder / "domain.pddl", folder / "problem.pddl", folder / "plan")
    explanation = explain_task(loaded.task)
    return explanation, fact_phrases(loaded.task, Lexicon())


def test_report_slots_for_summary_and_notes_stay_hidden_until_given() -> None:
    explanation, phrase = _door()
    bare = to_html(explanation, phrase, "door")
    assert '<section id="summary" hidden>' in bare
    assert bare.count('<ul class="notes" hidden></ul>') == 3
    extras = ReportExtras(
        summary="Opening & moving get the robot <into> the lab.",
        step_notes={0: ["Had the lab door already been open, moving would have sufficed."]},
        link_notes={("D", "init", "(not (labOpen))", 0): "Witness: step 1 alone."},
    )
    full = to_html(explanation, phrase, "door", extras)
    assert '<section id="summary">' in full
    assert "<p>Opening &amp; moving get the robot &lt;into&gt; the lab.</p>" in full
    assert ('<ul class="notes"><li>Had the lab door already been open, moving would have '
            "sufficed.</li></ul>") in full
    assert "lab not being open. Witness: step 1 alone.</title>" in full


def test_too_many_links_are_drawn_one_arc_per_group() -> None:
    explanation, phrase = _door()
    arcs, condensed = link_arcs(explanation, phrase, limit=len(explanation.links))
    assert not condensed and len(arcs) == len(explanation.links)
    arcs, condensed = link_arcs(explanation, phrase, limit=len(explanation.links) - 1)
    assert condensed and len(arcs) == len(explanation.link_groups)
    assert sum(arc.producers for arc in arcs) == len(explanation.links)
    for arc, group in zip(arcs, explanation.link_groups, strict=True):
        assert arc.producer == group.producers[-1]  # the nearest producer


@needs_corpus()
def test_report_of_a_1130_step_plan_is_under_10_mb(tmp_path: Path) -> None:
    folder = CORPUS / "visitall"
    target = tmp_path / "visitall.html"
    result = run_cli("report", str(folder / "domain.pddl"), str(folder / "p06.pddl"),
                     str(folder / "p06.plan"), "-o", str(target))
    assert result.returncode == 0, result.stderr
    assert target.stat().st_size < 10 * 2**20
    page = _parse(target.read_text())
    assert len(page.nodes) == 1130 + 2
    assert 'class="arcs compact"' in target.read_text()


def test_pictures_page_commands_run(tmp_path: Path) -> None:
    """docs/pictures.md's first commands, in a copy of the examples (they write files)."""
    block = PICTURES_PAGE.split("```sh\n", 1)[1].split("```", 1)[0]
    shutil.copytree(EXAMPLES, tmp_path / "examples")
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    for line in block.strip().splitlines():
        command = line.partition(" #")[0].strip()
        if "| dot " in command and shutil.which("dot") is None:
            command = command.split(" | ")[0] + " > /dev/null"
        result = subprocess.run(["bash", "-c", f"set -o pipefail; {command}"], cwd=tmp_path,
                                env=env, capture_output=True, text=True, check=False)
        assert result.returncode == 0, (command, result.stderr)
        assert result.stderr == ""
    assert (tmp_path / "door.html").read_text().startswith("<!DOCTYPE html>")


def test_report_cut_by_timeout_lists_the_undecided_with_exit_3(tmp_path: Path) -> None:
    problem = sat_reduction(random_3cnf(20, 4.26, 1), 20)
    for name, text in (("domain.pddl", problem.domain), ("problem.pddl", problem.problem),
                       ("plan", problem.plan)):
        (tmp_path / name).write_text(text)
    result = run_cli("report", str(tmp_path), "--timeout", "0.001", "-o", str(tmp_path / "r.html"))
    assert result.returncode == 3
    assert result.stderr.endswith("the time limit of 0.001 s was reached; what was not decided "
                                  "is listed as undecided in the report\n")
    html = (tmp_path / "r.html").read_text()
    assert '<pre class="undecided">Undecided (the time limit was reached):\n' in html


def test_report_has_a_goal_section_when_init_alone_fulfills_part_of_the_goal() -> None:
    domain = "(define (domain g) (:requirements :strips) (:predicates (a) (b))\n" \
        "  (:action make-b :parameters () :effect (b)))"
    problem = "(define (problem g1) (:domain g) (:init (a))\n  (:goal (and (a) (b))))"
    html = _report(domain, problem, "(make-b)")
    section = html.split('<section class="step" id="step-goal" data-node="goal">', 1)[1]
    assert '<p class="text">There being an a holds initially and fulfills the goal.</p>' in section
    assert [node["data-node"] for node in _parse(html).nodes] == ["init", "0", "goal"]


def test_plans_of_up_to_7_steps_are_labelled_longer_ones_compact() -> None:
    """As docs/pictures.md says: a plan of more than 7 steps is drawn compact."""
    from aspexplain.show.timeline import layout_of

    assert layout_of(7).labelled and not layout_of(8).labelled


def test_report_shows_the_plan_summary_of_explain_summary() -> None:
    summary = run_cli("explain", str(EXAMPLES / "coke"), "--summary")
    assert summary.returncode == 0, summary.stderr
    sentence = summary.stdout.strip().splitlines()[-1]
    assert sentence.startswith("Serving coke")
    report = run_cli("report", str(EXAMPLES / "coke"))
    assert report.returncode == 0, report.stderr
    shown = report.stdout.split('<section id="summary">', 1)[1].split("</section>", 1)[0]
    assert f"<p>{sentence}</p>" in shown


def test_report_why_lists_the_counterfactual_sentences_under_their_steps() -> None:
    why = run_cli("explain", str(EXAMPLES / "door"), "--why", "--step", "0")
    assert why.returncode == 0, why.stderr
    sentence = "Had the lab door already been open, moving from the office to the lab would " \
        "have sufficed."
    assert sentence in why.stdout
    plain = run_cli("report", str(EXAMPLES / "door")).stdout
    assert sentence not in plain  # only asked for
    page = run_cli("report", str(EXAMPLES / "door"), "--why").stdout
    step0 = page.split('id="step-0"', 1)[1].split("</section>", 1)[0]
    assert f"<li>{sentence}</li>" in step0
