"""Where the ASP encodings are: inside the installed package, or in the repository's asp/."""

from __future__ import annotations

from pathlib import Path

_PACKAGED = Path(__file__).parents[1] / "asp"
_REPOSITORY = Path(__file__).resolve().parents[3] / "asp"


def encoding_dir() -> Path:
    """The folder holding demanders.lp, links.lp, superfluous.lp and lib/."""
    if (_PACKAGED / "demanders.lp").is_file():
        return _PACKAGED
    return _REPOSITORY


def encoding(name: str) -> Path:
    return encoding_dir() / name
