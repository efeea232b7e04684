"""Lexicons: read like the PDDL inputs, phrases that cannot reach format machinery, objects of
other problems ignored. The one-line error cases are in tests/bad/lexicon-*; these need files
made at run time or check the wording itself.
"""

from __future__ import annotations

import codecs
from pathlib import Path

import pytest

import aspexplain
from aspexplain.words.lexicon import LexiconError, fill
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


# A phrase that is not one line of plain text, and where its first bad character is written:
# escapes at their backslash, in each kind of TOML string, after a CRLF or a U+2028 in a comment.
NOT_TEXT = [
    ('[actions]\nServe = "serving\\n{0}"\n', "2:17", "a line break (U+000A)"),
    ("[actions]\nServe = 'serving\t{0}'\n", "2:17", "a control character (U+0009, tab)"),
    ('[actions]\nServe = """\nserving \\\n   {0}\\u0007"""\n', "4:7",
     "a control character (U+0007, bell)"),
    ('[actions]\r\nServe = """serving {0}\r\nmore"""\r\n', "2:23", "a line break (U+000A)"),
    ('[actions]\nServe = "serving {0}\\r"\n', "2:21", "a line break (U+000D)"),
    ("[actions]\nServe = '''serving {0}\n\n''''\n", "2:23", "a line break (U+000A)"),
    ('# see\u2028below\n[actions]\nServe = "x\u2028{0}"\n', "3:11",
     "a line break (U+2028)"),
    ('[objects]\n"a\\u202eb" = "x"\ncoke = "a\\u202Eb"\n', "3:10",
     "an invisible formatting character (U+202E, right-to-left override)"),
    ('[predicates.served]\ntrue = "{0} served"\nfalse = "not \u2067{0}\u2069"\n', "3:14",
     "an invisible formatting character (U+2067, right-to-left isolate)"),
    ('[actions]\nServe = "serving\\U0000FEFF {0}"\n', "2:17",
     "an invisible formatting character (U+FEFF, zero width no-break space)"),
    ('[actions]\nServe = "serving \\u0085{0}"\n', "2:18", "a line break (U+0085)"),
    ('[actions]\nServe = "serving \\u009b{0}"\n', "2:18", "a control character (U+009B)"),
    ('[actions]\nServe = "serving \x1b{0}"\n', "2:18", None),  # raw: tomllib refuses it
]


@pytest.mark.parametrize(("text", "where", "what"), NOT_TEXT)
def test_a_phrase_is_one_line_of_plain_text(tmp_path: Path, text: str, where: str,
                                            what: str | None) -> None:
    lexicon = tmp_path / "words.toml"
    lexicon.write_bytes(text.encode())
    with pytest.raises(LexiconError) as raised:
        _coke(lexicon)
    message = str(raised.value)
    assert "\n" not in message and "\x1b" not in message
    assert message.startswith(f"{lexicon}:{where}: "), message
    if what is not None:
        assert message.endswith(f" has {what}; a phrase is one line of plain text"), message


def test_joiners_and_wide_spaces_are_text(tmp_path: Path) -> None:
    lexicon = tmp_path / "words.toml"
    lexicon.write_text('[actions]\nServe = "serving\u00a0{0} to the \U0001f469\u200d\U0001f373,'
                       ' ba\u200cd"\n')
    text = _coke(lexicon).explanations[1].text
    assert "Serving\u00a0coke to the \U0001f469\u200d\U0001f373, ba\u200cd results in" in text


def test_an_unknown_section_is_located_by_its_dotted_header_or_key(tmp_path: Path) -> None:
    lexicon = tmp_path / "words.toml"
    for text, where in [
        ('[objects]\ncoke = "x"\n\n[wording . "actions"]\nServe = "y"\n', "4:1"),
        ('[objects]\ncoke = "x"\n[[wording.list]]\n', "3:1"),
        ('wording.actions.Serve = "y"\n', "1:1"),
    ]:
        lexicon.write_text(text)
        with pytest.raises(LexiconError) as raised:
            _coke(lexicon)
        assert str(raised.value).startswith(f"{lexicon}:{where}: unknown section 'wording'")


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
