"""Lexicons: read like the PDDL inputs, phrases that cannot reach format machinery, objects of
other problems ignored. The one-line error cases are in tests/bad/lexicon-*; these need files
made at run time or check the wording itself.
"""

from __future__ import annotations

import codecs
from pathlib import Path

import aspexplain
from aspexplain.lexicon import fill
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


def test_slots_are_filled_by_hand_not_by_str_format() -> None:
    assert fill("{{0}} and {0} {1}", ["a {1} b", "c"]) == "{0} and a {1} b c"
    assert fill("{{{0}}}", ["x"]) == "{x}"
    # A phrase that bypassed the checks (a Lexicon built in Python) is left as written.
    assert fill("serving {0:x} {0!r} {5}", ["coke"]) == "serving {0:x} {0!r} {5}"


def test_braces_in_phrases_and_object_words(tmp_path: Path) -> None:
    lexicon = tmp_path / "words.toml"
    lexicon.write_text('[objects]\ncoke = "the {{cola}}"\n'
                       '[actions]\nServe = "serving {0} {{as is}}"\n')
    text = _coke(lexicon).explanations[0].text
    assert "requires serving the {cola} {as is}." in text


def test_a_slot_of_thousands_of_digits_is_out_of_range(tmp_path: Path) -> None:
    lexicon = tmp_path / "words.toml"
    lexicon.write_text('[actions]\nServe = "serving {' + "9" * 5000 + '}"\n')
    result = run_cli("explain", str(COKE), "--lexicon", str(lexicon))
    assert result.returncode == 2
    assert result.stderr.startswith(f"aspexplain: {lexicon}:2:1: action 'Serve' uses slot "
                                    "{999")
    assert result.stderr.endswith("...}, but it has 1 argument(s) (slots: {0})\n")
    assert len(result.stderr) - len(str(lexicon)) < 200


def test_the_entry_is_located_in_dotted_keys_and_subtables(tmp_path: Path) -> None:
    lexicon = tmp_path / "words.toml"
    for text, where in [
        ('actions.Serve = "x"\nactions . "RefillFridge" = "{0:x}"\n', "2:1"),
        ('[predicates.inFridge]\ntrue = "in"\n  false = "{}"\n', "3:3"),
        ('[objects]\n\'coke\' = ""\n', "2:1"),
    ]:
        lexicon.write_text(text)
        result = run_cli("explain", str(COKE), "--lexicon", str(lexicon))
        assert result.returncode == 2
        assert result.stderr.startswith(f"aspexplain: {lexicon}:{where}: "), result.stderr


def _two_problems(folder: Path) -> None:
    """The coke domain with a problem per drink and one lexicon beside it naming both."""
    folder.mkdir()
    (folder / "domain.pddl").write_text((COKE / "domain.pddl").read_text())
    for drink in ("coke", "pepsi"):
        (folder / f"{drink}.pddl").write_text(
            f"(define (problem serve-{drink}) (:domain coke) (:objects {drink} - drink)\n"
            f"  (:init (inFridge {drink})) (:goal (and (served {drink}) (inFridge {drink}))))\n")
        (folder / f"{drink}.plan").write_text(f"(Serve {drink})\n(RefillFridge {drink})\n")
    (folder / "lexicon.toml").write_text('[objects]\ncoke = "the cola"\nPepsi = "the pepsi"\n'
                                         '[actions]\nServe = "handing over {0}"\n')


def test_objects_of_other_problems_are_ignored(tmp_path: Path) -> None:
    folder = tmp_path / "drinks"
    _two_problems(folder)
    for drink, words in (("coke", "the cola"), ("pepsi", "the pepsi")):
        result = run_cli("explain", str(folder / "domain.pddl"), str(folder / f"{drink}.pddl"),
                         str(folder / f"{drink}.plan"))
        assert result.returncode == 0, result.stderr
        assert result.stderr == ""
        assert f"requires handing over {words}." in result.stdout
        other = "the pepsi" if drink == "coke" else "the cola"
        assert other not in result.stdout


def test_predicates_and_actions_are_still_checked_against_the_domain(tmp_path: Path) -> None:
    folder = tmp_path / "drinks"
    _two_problems(folder)
    lexicon = folder / "lexicon.toml"
    lexicon.write_text(lexicon.read_text() + 'Pour = "pouring {0}"\n')
    result = run_cli("explain", str(folder / "domain.pddl"), str(folder / "coke.pddl"),
                     str(folder / "coke.plan"))
    assert result.returncode == 2
    assert result.stderr == f"aspexplain: {lexicon}:6:1: unknown action 'Pour'\n"
