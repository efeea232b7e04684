"""The HTML report in a real browser: headless Chromium loads it, a click highlights exactly
the links of that step, and the filter hides a kind of link.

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
        causal = page.locator("#timeline .link.C")
        assert causal.first.is_hidden()  # causal links are off until asked for
        page.check('#filter input[value="C"]')
        assert causal.first.is_visible()
        assert errors == []


@needs_corpus()
def test_visitall_report_stays_usable(tmp_path: Path) -> None:
    """1,130 steps: the page loads without an error, scrolls sideways, and a click works."""
    folder = CORPUS / "visitall"
    report, data = _report(tmp_path, str(folder / "domain.pddl"), str(folder / "p06.pddl"),
                           str(folder / "p06.plan"))
    with browser_page() as page:
        errors = _errors(page)
        page.goto(report.as_uri())
        timeline = page.locator("#timeline")
        assert timeline.evaluate("t => t.scrollWidth > t.clientWidth")
        assert timeline.evaluate("t => t.scrollLeft") == 0
        page.click("#step-700 .pick")  # picked below: the timeline scrolls to the step
        assert _highlighted(page) == _links_of(data, "700")
        assert timeline.evaluate("t => t.scrollLeft") > 0
        page.click('#timeline .node[data-node="701"]')
        assert _highlighted(page) == _links_of(data, "701")
        assert errors == []
