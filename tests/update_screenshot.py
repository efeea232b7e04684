"""Regenerate docs/door-report.png, the picture of the report in the README and docs/pictures.md:
run deliberately.

    python tests/update_screenshot.py

It writes the door example's report, opens it in headless Chromium (tests/browser.py), clicks
step 2 and saves the page. Pixels differ between Chromium versions, so no test compares it.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from browser import browser_page, why_no_browser
from conftest import REPO, run_cli

SCREENSHOT = REPO / "docs" / "door-report.png"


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
    return 0


if __name__ == "__main__":
    sys.exit(main())
