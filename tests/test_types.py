"""src/ type-checks clean under mypy: the types are part of the interfaces between stages."""

from __future__ import annotations

from mypy import api

from conftest import REPO


def test_src_type_checks_clean() -> None:
    stdout, stderr, status = api.run(["--config-file", str(REPO / "pyproject.toml"),
                                      str(REPO / "src")])
    assert status == 0, stdout + stderr
