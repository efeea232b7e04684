"""A headless Chromium for the report's tests: the system's browser, driven by playwright.

No browser is downloaded: playwright drives the Chromium that Debian's package installs
(`apt-get install chromium`; `.ci/run` does it), or the one that ASPEXPLAIN_CHROMIUM names.
Each launch gets a fresh profile and no network beyond the page.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

CANDIDATES = ("chromium", "chromium-browser", "google-chrome")
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def chromium_path() -> str | None:
    """The browser to use, or None when there is none."""
    named = os.environ.get("ASPEXPLAIN_CHROMIUM")
    if named:
        return named if os.access(named, os.X_OK) else None
    for name in CANDIDATES:
        found = shutil.which(name)
        if found:
            return found
    return None


def why_no_browser() -> str | None:
    """Why no browser can be had here (None: one can)."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright package is not installed (pip install -e '.[test]')"
    if chromium_path() is None:
        return ("no Chromium found (apt-get install chromium, or set ASPEXPLAIN_CHROMIUM to a "
                "Chromium executable)")
    return None


@contextmanager
def browser_page(width: int = 1200, height: int = 800) -> Iterator[Any]:
    """A fresh page of a headless Chromium with a fresh profile; closed on exit."""
    from playwright.sync_api import sync_playwright

    executable = chromium_path()
    assert executable is not None, why_no_browser()
    with tempfile.TemporaryDirectory(prefix="aspexplain-chromium-") as profile, \
            sync_playwright() as playwright:
        context = playwright.chromium.launch_persistent_context(
            profile, executable_path=executable, headless=True, args=FLAGS,
            viewport={"width": width, "height": height})
        try:
            yield context.new_page()
        finally:
            context.close()
