"""The Python API's entry points: how inputs are read, what they return, what they refuse."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import pytest

import aspexplain
from aspexplain.explanation import Demander
from aspexplain.show.render import to_plan_explainer
from conftest import EXAMPLES

COKE = EXAMPLES / "coke"
FILES = tuple(COKE / name for name in ("domain.pddl", "problem.pddl", "plan"))


@pytest.fixture()
def parenthesised(tmp_path: Path) -> tuple[Path, Path, Path]:
    folder = tmp_path / "p (2)"
    folder.mkdir()
    for source, name in zip(FILES, ("domain (1).pddl", "problem (1).pddl", "plan (1).txt"),
                            strict=True):
        shutil.copy(source, folder / name)
    return folder / "domain (1).pddl", folder / "problem (1).pddl", folder / "plan (1).txt"


def test_a_str_naming_an_existing_file_is_that_file(parenthesised: tuple[Path, ...]) -> None:
    as_str = [str(path) for path in parenthesised]
    assert aspexplain.validate_plan(*as_str) == 2
    assert aspexplain.validate_plan(*parenthesised) == 2
    explanation = aspexplain.explain(*as_str, lexicon=str(COKE / "lexicon.toml"))
    assert explanation == aspexplain.explain(*FILES)


def test_a_path_is_always_a_file(tmp_path: Path) -> None:
    with pytest.raises(aspexplain.AspexplainError, match="no such file"):
        aspexplain.validate_plan(Path("(define (domain d))"), FILES[1], FILES[2])


def test_a_str_that_is_no_file_is_text_or_missing(tmp_path: Path) -> None:
    texts = [path.read_text() for path in FILES]
    assert aspexplain.validate_plan(*texts) == 2
    assert aspexplain.validate_plan(FILES[0], FILES[1], "(Serve coke);(RefillFridge coke)") == 2
    missing = str(tmp_path / "plan (1).txt")
    with pytest.raises(aspexplain.AspexplainError) as error:
        aspexplain.validate_plan(FILES[0], FILES[1], missing)
    assert str(error.value) == f"{missing}: no such file"
    with pytest.raises(aspexplain.AspexplainError) as error:
        aspexplain.validate_plan(str(tmp_path / "domain.pddl"), FILES[1], FILES[2])
    assert str(error.value) == f"{tmp_path / 'domain.pddl'}: no such file"


@pytest.mark.parametrize("timeout", [-1, 0, math.nan, math.inf, -math.inf, "5", True])
def test_a_timeout_that_means_nothing_is_refused(timeout: object) -> None:
    with pytest.raises(aspexplain.AspexplainError) as error:
        aspexplain.explain(*FILES, timeout=timeout)  # type: ignore[arg-type]
    assert error.value.exit_code == 2
    assert "\n" not in str(error.value)
    assert str(error.value).startswith(f"timeout={timeout!r}: ")


def test_a_positive_timeout_is_taken() -> None:
    assert aspexplain.explain(*FILES, timeout=60).complete
    assert aspexplain.explain(*FILES, timeout=1e300).complete


def test_validate_plan_returns_the_number_of_steps_or_raises() -> None:
    assert aspexplain.validate_plan(*FILES) == 2
    with pytest.raises(aspexplain.InvalidPlanError):
        aspexplain.validate_plan(FILES[0], FILES[1], "(Serve coke)")


def test_to_json_is_a_dict_that_dumps_to_the_cli_json() -> None:
    data = aspexplain.explain(*FILES).to_json()
    assert isinstance(data, dict)
    assert json.loads((COKE / "expected.json").read_text()) == data
    assert "dict" in (aspexplain.Explanation.to_json.__doc__ or "")


def test_plan_explainer_json_lists_what_is_undecided() -> None:
    whole = aspexplain.explain(*FILES)
    assert "UNDECIDED" not in json.loads(to_plan_explainer(whole, whole.explanations))
    cut = whole._replace(undecided=(Demander("(not (served coke))", 0),), undecided_steps=(1,),
                  unexamined_steps=(1,))
    data = json.loads(to_plan_explainer(cut, cut.explanations))
    assert list(data) == ["D-LINKS", "E-LINKS", "VERBALIZATION", "UNDECIDED"]
    assert data["UNDECIDED"] == {"facts": [{"fact": "(not (served coke))", "step": 0}],
                                 "steps": [1], "superfluous": [1]}


def test_importing_the_package_does_not_import_clingo() -> None:
    import subprocess
    import sys

    code = ("import sys, aspexplain, aspexplain.cli.run; "
            "print(sorted(m for m in ('clingo', 'argparse', 'aspexplain.api') if m in sys.modules))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            check=True)
    assert result.stdout == "[]\n"
    assert aspexplain.__version__
    assert aspexplain.explain is aspexplain.api.explain
