"""Regenerate docs/door-report.png, the picture of the report in the README and docs/pictures.md,
docs/match-cellar-report.png, a temporal plan's Gantt chart (docs/temporal.md), and
docs/visitall-report.png, the report of a 1,130-step plan (docs/pictures.md): run
deliberately.

    python tests/update_screenshot.py

It writes the door example's report, opens it in headless Chromium (tests/browser.py), clicks
step 2 and saves the page; then the same for match-cellar p02 of ../shared/corpus-temporal
(skipped without it), clicking step 4; then visitall p06 of ../shared/corpus (skipped without
it), step 700 found with the search box. Pixels differ between Chromium versions, so no test
compares them.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from browser import browser_page, why_no_browser
from conftest import REPO, run_cli

SCREENSHOT = REPO / "docs" / "door-report.png"
GANTT = REPO / "docs" / "match-cellar-report.png"
MATCH_CELLAR = REPO.parent / "shared" / "corpus-temporal" / "match-cellar"
LONG = REPO / "docs" / "visitall-report.png"
VISITALL = REPO.parent / "shared" / "corpus" / "visitall"


def main() -> int:
    reason = why_no_browser()
    if reason:
        print(f"no browser: {reason}", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as folder:
        report = Path(folder) / "door.html"
        result = run_cli("report", "examples/door", "-o", str(report))  # as a user types it
        if result.returncode != 0:
            print(result.stderr, file=sys.stderr)
            return 1
        with browser_page(width=1100, height=760) as page:
            page.goto(report.as_uri())
            page.click('#timeline .node[data-node="2"]')
            page.mouse.move(1, 1)
            page.screenshot(path=str(SCREENSHOT))
    print(f"wrote {SCREENSHOT.relative_to(REPO)}")
    if not MATCH_CELLAR.is_dir():
        print(f"skipped {GANTT.relative_to(REPO)}: no {MATCH_CELLAR}", file=sys.stderr)
        return 0
    with tempfile.TemporaryDirectory() as folder:
        report = Path(folder) / "match-cellar.html"
        result = run_cli("report", str(MATCH_CELLAR / "domain.pddl"),
                         str(MATCH_CELLAR / "p02.pddl"), str(MATCH_CELLAR / "p02.plan"),
                         "-o", str(report))
        if result.returncode != 0:
            print(result.stderr, file=sys.stderr)
            return 1
        with browser_page(width=1280, height=900) as page:
            page.goto(report.as_uri())
            page.click('#timeline .node[data-node="4"]')
            page.mouse.move(1, 1)
            page.screenshot(path=str(GANTT))
    print(f"wrote {GANTT.relative_to(REPO)}")
    return _long_plan()


def _long_plan() -> int:
    if not VISITALL.is_dir():
        print(f"skipped {LONG.relative_to(REPO)}: no {VISITALL}", file=sys.stderr)
        return 0
    with tempfile.TemporaryDirectory() as folder:
        report = Path(folder) / "visitall.html"
        result = run_cli("report", str(VISITALL / "domain.pddl"), str(VISITALL / "p06.pddl"),
                         str(VISITALL / "p06.plan"), "-o", str(report))
        if result.returncode != 0:
            print(result.stderr, file=sys.stderr)
            return 1
        with browser_page(width=1280, height=900) as page:
            page.goto(report.as_uri())
            page.fill("#find", "700")
            page.mouse.move(1, 1)
            page.wait_for_timeout(500)  # the paragraphs are put in after the page is shown
            page.screenshot(path=str(LONG))
    print(f"wrote {LONG.relative_to(REPO)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
