"""The wheel carries the encodings, so an installed aspexplain finds them without the repo."""

from __future__ import annotations

import subprocess
import sys
import zipfile
from pathlib import Path

from conftest import REPO


def test_wheel_ships_the_encodings(tmp_path: Path) -> None:
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "--quiet", "--wheel-dir", str(tmp_path), str(REPO)], check=True,
                   capture_output=True)
    (wheel,) = tmp_path.glob("aspexplain-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    encodings = {str(p.relative_to(REPO)) for p in (REPO / "asp").rglob("*.lp")}
    assert {f"aspexplain/{name}" for name in encodings} <= names
    assert "aspexplain/py.typed" in names
    assert "aspexplain/asp/decide.lp" in names
    templates = {f"aspexplain/show/templates/{name}"
                 for name in ("report.html", "step.html", "report.css", "report.js")}
    assert templates <= names  # the report's page, style and script
