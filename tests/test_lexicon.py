"""Lexicons: read like the PDDL inputs, phrases that cannot reach format machinery, objects of
other problems ignored. The one-line error cases are in tests/bad/lexicon-*; these need files
made at run time or check the wording itself.
"""

from __future__ import annotations

import codecs
from pathlib import Path

import aspexplain
from conftest import EXAMPLES, run_cli

COKE = EXAMPLES / "coke"


def _coke(lexicon: Path) -> aspexplain.Explanation:
    return aspexplain.explain(COKE / "domain.pddl", COKE / "problem.pddl", COKE / "plan",
                              lexicon=lexicon)


def test_a_byte_order_mark_is_skipped(tmp_path: Path) -> None:
    lexicon = tmp_path / "words.toml"
    lexicon.write_bytes(codecs.BOM_UTF8 + b'[actions]\nServe = "handing over {0}"\n')
    assert _coke(lexicon).explanations[1].text.startswith("Handing over coke results in")


def test_a_symlink_loop_is_one_line_without_errno(tmp_path: Path) -> None:
    loop = tmp_path / "words.toml"
    loop.symlink_to(loop)
    result = run_cli("explain", str(COKE), "--lexicon", str(loop))
    assert result.returncode == 2
    assert result.stderr == f"aspexplain: {loop}: cannot be read: Too many levels of symbolic links\n"
