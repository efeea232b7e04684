"""The HTML report in a real browser: headless Chromium loads it, a click highlights exactly
the links of that step, the filter hides a kind of link (and the step's lists say so), the
search box finds a step by number or action, a long summary is collapsed, and a long plan has
an overview and draws only the links of the steps in view and of the selected one.

Skips, saying why, only where no browser can be had (see tests/browser.py).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from browser import browser_page, why_no_browser
from conftest import CORPUS, EXAMPLES, needs_corpus, run_cli

NO_BROWSER = why_no_browser()
pytestmark = pytest.mark.skipif(NO_BROWSER is not None, reason=f"no browser: {NO_BROWSER}")

Link = tuple[str, str, str, str]  # kind, from, to, fact, as the report's DOM has them


def _report(tmp_path: Path, *inputs: str) -> tuple[Path, dict[str, Any]]:
    page = tmp_path / "report.html"
    result = run_cli("report", *inputs, "-o", str(page))
    assert result.returncode == 0, result.stderr
    explained = run_cli("explain", *inputs, "--format", "json")
    assert explained.returncode == 0, explained.stderr
    return page, json.loads(explained.stdout)


def _links_of(data: dict[str, Any], node: str) -> set[Link]:
    """Every E-, D- and causal link that `node` produces or consumes, from the JSON."""
    links = {(link["type"], str(link["producer"]), str(link["consumer"]), link["fact"])
             for link in data["links"]}
    links |= {("C", str(link["producer"]), str(link["consumer"]), link["fact"])
              for link in data["causal_links"]}
    return {link for link in links if node in (link[1], link[2])}


def _highlighted(page: Any) -> set[Link]:
    rows = page.eval_on_selector_all(
        ".link.hl", "links => links.map(l => [l.dataset.kind, l.dataset.from, l.dataset.to, "
        "l.dataset.fact])")
    return {tuple(row) for row in rows}


def _errors(page: Any) -> list[str]:
    errors: list[str] = []
    page.on("console", lambda message: errors.append(message.text)
            if message.type == "error" else None)
    page.on("pageerror", lambda error: errors.append(str(error)))
    return errors


def test_door_report_click_highlights_the_step_and_the_filter_hides_e_links(
        tmp_path: Path) -> None:
    report, data = _report(tmp_path, str(EXAMPLES / "door"))
    with browser_page() as page:
        errors = _errors(page)
        page.goto(report.as_uri())
        assert page.locator("#timeline svg .node").count() == 5  # Init, 3 steps, Goal
        assert _highlighted(page) == set()

        page.click('#timeline .node[data-node="2"]')
        page.mouse.move(1, 1)  # off the timeline: the click's highlight stays
        assert _highlighted(page) == _links_of(data, "2")
        assert _links_of(data, "2") == {
            ("D", "0", "2", "(not (soundProtected))"),
            ("E", "2", "goal", "(soundProtected)"),
            ("C", "2", "goal", "(soundProtected)"),
        }
        assert page.locator('#timeline .node[data-node="2"]').get_attribute(
            "class") == "node selected"
        text = next(e["text"] for e in data["explanations"] if e["step"] == 2)
        assert page.locator("#detail .text").inner_text() == text
        assert page.locator("#step-2").get_attribute("class") == "step selected"

        page.hover('#timeline .node[data-node="0"]')  # hovering shows step 0's links
        assert _highlighted(page) == _links_of(data, "0")
        page.mouse.move(1, 1)
        assert _highlighted(page) == _links_of(data, "2")

        e_links = page.locator("#timeline .link.E")
        d_links = page.locator("#timeline .link.D")
        assert e_links.count() == 4
        assert all(e_links.nth(i).is_visible() for i in range(e_links.count()))
        page.uncheck('#filter input[value="E"]')
        assert all(e_links.nth(i).is_hidden() for i in range(e_links.count()))
        assert all(d_links.nth(i).is_visible() for i in range(d_links.count()))
        assert page.locator("#detail li.E").first.is_hidden()  # the detail pane follows
        hidden = page.locator("#detail li.hidden-note.E")  # and says what it leaves out
        assert hidden.count() == 1 and hidden.is_visible()
        assert hidden.inner_text() == "1 E-link (hidden)"
        assert page.locator("#detail li.hidden-note.D").is_hidden()  # D-links are shown
        causal = page.locator("#timeline .link.C")
        assert causal.first.is_hidden()  # causal links are off until asked for
        page.check('#filter input[value="C"]')
        assert causal.first.is_visible()

        assert page.locator("#overview").is_hidden()  # the whole plan fits: no overview
        assert page.locator("#summary .more").is_hidden()  # a short summary is shown whole
        page.fill("#find", "1")  # a step number
        assert page.locator('#timeline .node[data-node="1"]').get_attribute(
            "class") == "node selected"
        assert _highlighted(page) == _links_of(data, "1")
        page.fill("#find", "OPENlab")  # words of an action, in any case: opening the door
        assert page.locator('#timeline .node[data-node="0"]').get_attribute(
            "class") == "node selected"
        page.fill("#find", "fly")
        assert page.locator("#search .matches").inner_text() == "no step matches"
        assert errors == []


@needs_corpus()
def test_visitall_report_stays_usable(tmp_path: Path) -> None:
    """1,130 steps: the page loads without an error, scrolls sideways, and a click works; the
    summary is collapsed, the overview moves and zooms, the search finds steps, and only the
    links of the steps in view and of the selected one are in the drawing."""
    folder = CORPUS / "visitall"
    report, data = _report(tmp_path, str(folder / "domain.pddl"), str(folder / "p06.pddl"),
                           str(folder / "p06.plan"))
    every = len(data["links"]) + len(data["causal_links"])
    with browser_page() as page:
        errors = _errors(page)
        page.goto(report.as_uri())
        timeline = page.locator("#timeline")
        assert timeline.evaluate("t => t.scrollWidth > t.clientWidth")
        assert timeline.evaluate("t => t.scrollLeft") == 0
        drawn = page.locator("#timeline .link").count()
        assert 0 < drawn < every / 10  # the steps in view only

        summary = page.locator("#summary")
        # not 35,000 px: the summary is bounded (at most 150 words: words/summary.py), so
        # it is shown whole, without the collapse a longer one gets
        assert summary.bounding_box()["height"] < 200
        assert page.locator("#summary .more").is_hidden()

        page.click("#step-700 .pick")  # picked below: the timeline scrolls to the step
        assert _highlighted(page) == _links_of(data, "700")
        assert timeline.evaluate("t => t.scrollLeft") > 0
        page.click('#timeline .node[data-node="701"]')
        assert _highlighted(page) == _links_of(data, "701")
        assert page.locator("#timeline .link").count() < every / 10

        page.mouse.move(1, 1)  # off the timeline, which the search scrolls under the mouse
        page.fill("#find", "1000")
        assert _highlighted(page) == _links_of(data, "1000")
        assert page.locator("#detail h2").inner_text().startswith("1000 ")
        action = data["plan"][250]
        page.fill("#find", action.strip("()"))
        assert page.locator('#timeline .node[data-node="250"]').get_attribute(
            "class").startswith("node selected")
        assert _highlighted(page) == _links_of(data, "250")
        page.fill("#find", "move")  # every step moves: Enter goes on to the next one
        first = page.locator("#timeline .node.selected").get_attribute("data-node")
        page.press("#find", "Enter")
        second = page.locator("#timeline .node.selected").get_attribute("data-node")
        assert int(second) == int(first) + 1
        assert page.locator("#search .matches").inner_text() == f"2 of {len(data['plan'])}"

        overview = page.locator("#overview")
        assert overview.is_visible()
        width = int(page.locator("#timeline svg.arcs").get_attribute("width"))
        assert (overview.get_attribute("data-from"), overview.get_attribute("data-to")) == (
            "0", str(width))
        page.click('#overview button[data-zoom="in"]')
        shown = int(overview.get_attribute("data-to")) - int(overview.get_attribute("data-from"))
        assert shown == width // 2 or abs(shown - width / 2) < 1
        page.click('#overview button[data-zoom="all"]')
        assert overview.get_attribute("data-to") == str(width)
        canvas = page.locator("#overview canvas").bounding_box()
        page.mouse.click(canvas["x"] + canvas["width"] * 0.1, canvas["y"] + 10)
        left = timeline.evaluate("t => t.scrollLeft")
        assert abs(left + timeline.evaluate("t => t.clientWidth") / 2 - width * 0.1) < 40
        page.mouse.click(canvas["x"] + canvas["width"] * 0.9, canvas["y"] + 10)
        assert timeline.evaluate("t => t.scrollLeft") > left

        # steps 186-189 are superfluous, and each is demanded by some 2,000 facts of Init:
        # their stubs have one picture, drawn once while the step is only in view, and every
        # one of them when it is picked
        from_init = sum(1 for link in data["links"]
                        if str(link["consumer"]) == "187" and link["producer"] == "init")
        assert from_init > 1000
        page.locator('#timeline .node[data-node="187"]').scroll_into_view_if_needed()
        page.mouse.move(1, 1)
        assert page.locator("#timeline .link").count() < from_init
        page.click('#timeline .node[data-node="187"]')
        assert _highlighted(page) == _links_of(data, "187")

        page.click('#timeline .node[data-node="init"]')  # 9,644 links out of Init:
        assert page.locator("#timeline .link").count() < every / 10  # those in view drawn,
        assert page.locator("#detail li.more").inner_text().startswith("and ")  # 200 listed
        page.uncheck('#filter input[value="D"]')  # the detail of step 250 ... of the last pick
        assert page.locator("#detail li.hidden-note.D").first.is_visible()
        assert "(hidden)" in page.locator("#detail").inner_text()
        assert errors == []


def _snapped_links(page: Any) -> set[tuple[str, ...]]:
    rows = page.eval_on_selector_all(
        ".link.hl", "links => links.map(l => [l.dataset.kind, l.dataset.from, "
        "l.dataset.fromSnap, l.dataset.to, l.dataset.toSnap, l.dataset.fact])")
    return {tuple(row) for row in rows}


def test_temporal_door_report_is_a_gantt_chart_whose_links_join_snaps(tmp_path: Path) -> None:
    """design-temporal.md 6: one bar per step on a time axis, the parallel steps in rows of
    their own, the links between the bars' ends; click, hover and the filter as for the
    sequential timeline."""
    report, data = _report(tmp_path, str(EXAMPLES / "door-temporal"))
    with browser_page() as page:
        errors = _errors(page)
        page.goto(report.as_uri())
        assert page.locator("#timeline svg.gantt").count() == 1
        bars = {node: page.locator(f'#timeline .node[data-node="{node}"] rect').bounding_box()
                for node in ("0", "1", "2")}
        # moving (2.01-7.01) and closing the door (5.01-7.01) overlap: two rows
        assert bars["1"]["y"] != bars["2"]["y"]
        assert bars["0"]["x"] < bars["1"]["x"] < bars["2"]["x"]
        assert abs(bars["1"]["x"] + bars["1"]["width"] - bars["2"]["x"] - bars["2"]["width"]) < 2
        page.click('#timeline .node[data-node="2"]')
        page.mouse.move(1, 1)
        assert _highlighted(page) == _links_of(data, "2")
        snapped = {(link["type"], str(link["producer"]), link.get("producer_snap", ""),
                    str(link["consumer"]), link.get("consumer_snap", ""), link["fact"])
                   for link in data["links"] if "2" in (str(link["producer"]),
                                                        str(link["consumer"]))}
        snapped |= {("C", str(link["producer"]), link.get("producer_snap", ""),
                     str(link["consumer"]), link.get("consumer_snap", ""), link["fact"])
                    for link in data["causal_links"]
                    if "2" in (str(link["producer"]), str(link["consumer"]))}
        assert _snapped_links(page) == snapped
        assert ("D", "0", "start", "2", "start", "(not (protected))") in snapped
        assert "5.01\N{EN DASH}7.01" in page.locator("#detail h2").inner_text()
        page.hover('#timeline .node[data-node="1"]')
        assert _highlighted(page) == _links_of(data, "1")
        page.uncheck('#filter input[value="D"]')
        d_links = page.locator("#timeline .link.D")
        assert all(d_links.nth(i).is_hidden() for i in range(d_links.count()))
        page.fill("#find", "2")  # the search box works on a Gantt chart too
        assert _highlighted(page) == _links_of(data, "2")
        assert "(hidden)" in page.locator("#detail").inner_text()  # step 2 has a D-link
        assert errors == []


@pytest.mark.parametrize("example", ["door", "door-temporal"])
def test_a_lazily_drawn_report_highlights_the_same_links(example: str, tmp_path: Path,
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    """What a long plan gets (links as data, drawn for the steps in view; paragraphs put in
    after the page is shown), made here for a short one: the same links of each step, on the
    sequential timeline and on the Gantt chart."""
    from aspexplain.api import explain_task
    from aspexplain.show import report as report_module
    from aspexplain.show.pictures import fact_phrases
    from aspexplain.task.sources import load
    from aspexplain.words.lexicon import Lexicon

    folder = EXAMPLES / example
    _, data = _report(tmp_path, str(folder))
    loaded = load(folder / "domain.pddl", folder / "problem.pddl", folder / "plan")
    monkeypatch.setattr(report_module, "LAZY_LINKS", 0)
    html = report_module.to_html(explain_task(loaded.task),
                                 fact_phrases(loaded.task, Lexicon()), example)
    assert 'id="all-links"' in html and 'id="all-steps"' in html
    page_file = tmp_path / "lazy.html"
    page_file.write_text(html, encoding="utf-8")
    with browser_page() as page:
        errors = _errors(page)
        page.goto(page_file.as_uri())
        for step in ("0", "1", "2"):
            page.click(f'#timeline .node[data-node="{step}"]')
            page.mouse.move(1, 1)
            assert _highlighted(page) == _links_of(data, step)
        assert page.locator("#steps section.step").count() == len(data["plan"])
        assert page.locator("#step-2").get_attribute("class") == "step selected"
        assert errors == []
