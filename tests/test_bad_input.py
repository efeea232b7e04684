"""Bad input: one clear line on stderr and a documented exit code, never a traceback.

Each folder in tests/bad/ is a case: the files it holds replace those of examples/coke, and
`case.toml` gives the arguments (default: explain DOMAIN PROBLEM PLAN), the exit code and the
start of the message. `{case}`, `{domain}`, `{problem}` and `{plan}` stand for paths.
"""

from __future__ import annotations

import contextlib
import os
import re
import subprocess
import sys
import threading
import tomllib
from pathlib import Path

import pytest

from conftest import EXAMPLES, REPO, run_cli

BAD = Path(__file__).resolve().parent / "bad"
CASES = sorted(p.name for p in BAD.iterdir() if (p / "case.toml").is_file())


def documented_exit_codes() -> set[int]:
    page = (REPO / "docs" / "cli.md").read_text()
    table = page.split("\n## Exit codes", 1)[1].split("\n\n", 2)[1]
    return {int(code) for code in re.findall(r"^\| (\d+) \|", table, flags=re.MULTILINE)}


def _relative(path: Path) -> str:
    return str(path.relative_to(REPO))


def _fill(text: str, paths: dict[str, str]) -> str:
    for key, path in paths.items():
        text = text.replace(f"{{{key}}}", path)
    return text


def test_there_are_enough_cases() -> None:
    assert len(CASES) >= 40


@pytest.mark.parametrize("name", CASES)
def test_bad_input(name: str) -> None:
    folder = BAD / name
    case = tomllib.loads((folder / "case.toml").read_text())
    paths = {"case": _relative(folder)}
    for key, file in (("domain", "domain.pddl"), ("problem", "problem.pddl"), ("plan", "plan")):
        own = folder / file
        paths[key] = _relative(own if own.exists() else EXAMPLES / "coke" / file)
    args = [_fill(a, paths) for a in case.get("args", ["explain", "{domain}", "{problem}",
                                                        "{plan}"])]
    if (folder / "lexicon.toml").is_file():
        args += ["--lexicon", _relative(folder / "lexicon.toml")]
    result = run_cli(*args)
    message = _fill(case["message"], paths)
    if not message.startswith("aspexplain:"):
        message = f"aspexplain: {message}"
    assert result.returncode == case["exit"], result.stderr
    assert case["exit"] in documented_exit_codes()
    assert result.stderr.startswith(message), result.stderr
    assert result.stderr.count("\n") == 1
    assert "Traceback" not in result.stderr
    assert result.stdout == ""


def test_nesting_100000_deep_is_one_line(tmp_path: Path) -> None:
    domain = tmp_path / "domain.pddl"
    domain.write_text("(define (domain d)\n(:predicates " + "(" * 100_000 + ")" * 100_000 + "))\n")
    result = run_cli("validate", str(domain), str(EXAMPLES / "coke" / "problem.pddl"),
                     str(EXAMPLES / "coke" / "plan"))
    assert result.returncode == 2
    assert result.stderr.startswith(f"aspexplain: {domain}:2:")
    assert result.stderr.count("\n") == 1


def test_a_problem_over_the_limit_is_refused_unread(tmp_path: Path) -> None:
    problem = tmp_path / "problem.pddl"
    with problem.open("wb") as out:
        out.truncate(250 * 2**20)  # sparse: only its size is looked at
    result = run_cli("explain", str(EXAMPLES / "coke" / "domain.pddl"), str(problem),
                     str(EXAMPLES / "coke" / "plan"))
    assert result.returncode == 2
    assert result.stderr == (f"aspexplain: {problem}: is 250.0 MB, over the input limit of 200 MB "
                             "(--max-input-mb raises it)\n")


COKE = EXAMPLES / "coke"


def _one_short_line(result: subprocess.CompletedProcess[str], location: str = "") -> None:
    """Exit 2 and one line, of at most 300 characters besides `location`, where a name was cut."""
    assert result.returncode == 2, result.stderr[:500]
    assert result.stderr.startswith("aspexplain: ")
    assert result.stderr.count("\n") == 1
    assert len(result.stderr) - len(location) <= 300, result.stderr
    assert "\N{HORIZONTAL ELLIPSIS}" in result.stderr
    assert result.stdout == ""


def test_an_unknown_action_of_100k_characters_is_one_short_line(tmp_path: Path) -> None:
    plan = tmp_path / "plan"
    plan.write_text(f"(Serve coke)\n({'a' * 100_000} coke)\n")
    result = run_cli("validate", str(COKE / "domain.pddl"), str(COKE / "problem.pddl"), str(plan))
    _one_short_line(result, str(plan))
    assert result.stderr.startswith(f"aspexplain: {plan}:2:1: step 1 (aaa")
    assert "unknown action 'aaa" in result.stderr


def test_a_megabyte_name_in_the_domain_is_one_short_line(tmp_path: Path) -> None:
    name = "b" * 2**20
    domain = tmp_path / "domain.pddl"
    action = f"(:action {name} :parameters () :precondition (and) :effect (and))\n"
    domain.write_text(f"(define (domain {name}) (:requirements :strips)\n(:predicates (p))\n"
                      + action * 2 + ")\n")  # declared twice: a message naming it twice
    result = run_cli("validate", str(domain), str(COKE / "problem.pddl"), str(COKE / "plan"))
    _one_short_line(result, 2 * str(domain))  # here and where it was first declared
    assert "is declared twice (first at" in result.stderr


def test_every_run_of_a_message_is_cut_and_so_is_the_line() -> None:
    from aspexplain.errors import LINE_MAX, SHOWN_MAX, AspexplainError, Location, brief, cut

    assert cut("short") == "short"
    long = cut("x" * 10_000 + "'")
    assert len(long) == SHOWN_MAX and long.endswith("x'") and "\N{HORIZONTAL ELLIPSIS}" in long
    assert brief("a " * 100) == "a " * 100  # short runs stay whole, however many
    assert len(brief("a " * 10_000)) == LINE_MAX
    error = AspexplainError(f"unknown action '{'y' * 10**6}'", Location("z" * 10**4, 1, 2))
    assert len(str(error)) <= 2 * SHOWN_MAX + 40
    assert str(error).endswith("yyy'")


COKE_FILES = {"domain": COKE / "domain.pddl", "problem": COKE / "problem.pddl",
              "plan": COKE / "plan"}


def _run_bounded(*args: str) -> subprocess.CompletedProcess[str]:
    """run_cli with the child's memory capped at 1 GB: a reader that does not stop at the
    input limit then fails at once (MemoryError) instead of filling the machine."""
    import resource

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (2**30, 2**30))

    return subprocess.run([sys.executable, "-m", "aspexplain", *args], capture_output=True,
                          text=True, cwd=REPO, timeout=600, check=False, preexec_fn=cap)


def _feed_forever(fifo: Path) -> threading.Thread:
    """A writer that fills `fifo` until its reader goes away."""

    def write() -> None:
        with contextlib.suppress(OSError), fifo.open("wb") as out:
            while True:
                out.write(b"(Serve coke)\n" * 4096)

    writer = threading.Thread(target=write, daemon=True)
    writer.start()
    return writer


@pytest.mark.skipif(not Path("/dev/zero").exists() or not hasattr(os, "mkfifo"),
                    reason="needs /dev/zero, /dev/urandom and FIFOs")
@pytest.mark.parametrize("kind", ["domain", "problem", "plan", "lexicon"])
def test_a_non_regular_input_is_read_only_up_to_the_limit(kind: str, tmp_path: Path) -> None:
    # the domain is /dev/zero, the problem a link to /dev/urandom, the plan a FIFO that never
    # ends, the lexicon /dev/zero: none has a size up front, and none may be read past 1 MB
    files: dict[str, Path] = dict(COKE_FILES)
    writer = None
    if kind == "problem":
        files[kind] = tmp_path / "problem.pddl"
        files[kind].symlink_to("/dev/urandom")
    elif kind == "plan":
        files[kind] = tmp_path / "plan"
        os.mkfifo(files[kind])
        writer = _feed_forever(files[kind])
    else:
        files[kind] = Path("/dev/zero")
    args = ["explain", str(files["domain"]), str(files["problem"]), str(files["plan"]),
            "--max-input-mb", "1"]
    if kind == "lexicon":
        args += ["--lexicon", str(files["lexicon"])]
    result = _run_bounded(*args)
    if writer is not None:  # free a writer still waiting for a reader, were the FIFO unread
        with contextlib.suppress(OSError):
            os.close(os.open(files["plan"], os.O_RDONLY | os.O_NONBLOCK))
        writer.join()
    assert result.returncode == 2, result.stderr
    assert result.stderr == (f"aspexplain: {files[kind]}: is over the input limit of 1 MB "
                             "(--max-input-mb raises it)\n")
    assert result.stdout == ""


def test_a_lexicon_over_the_limit_is_refused_unread(tmp_path: Path) -> None:
    lexicon = tmp_path / "lexicon.toml"
    with lexicon.open("wb") as out:
        out.truncate(294 * 2**20)  # sparse: only its size is looked at
    result = run_cli("explain", str(COKE), "--lexicon", str(lexicon), "--max-input-mb", "1")
    assert result.returncode == 2
    assert result.stderr == (f"aspexplain: {lexicon}: is 294.0 MB, over the input limit of 1 MB "
                             "(--max-input-mb raises it)\n")


LONG_NAME = "n" * 5000


@pytest.mark.parametrize("args", [
    ["validate", str(COKE / "domain.pddl"), str(COKE / "problem.pddl"), LONG_NAME],
    ["explain", LONG_NAME, str(COKE / "problem.pddl"), str(COKE / "plan")],
    ["explain", LONG_NAME],
    ["lexicon", LONG_NAME],
    ["explain", str(COKE), "--lexicon", LONG_NAME],
    ["report", str(COKE), "-o", LONG_NAME],
], ids=["plan", "domain", "folder", "lexicon-command", "lexicon", "output"])
def test_a_file_name_too_long_is_one_short_line(args: list[str]) -> None:
    _one_short_line(run_cli(*args))


@pytest.mark.parametrize("as_path", [False, True], ids=["str", "Path"])
def test_the_api_refuses_a_file_name_too_long_with_an_input_error(as_path: bool) -> None:
    import aspexplain
    from aspexplain.errors import InputError

    name = Path(LONG_NAME) if as_path else LONG_NAME
    for call in (aspexplain.validate_plan, aspexplain.explain):
        with pytest.raises(InputError, match="the name is too long") as raised:
            call(COKE / "domain.pddl", COKE / "problem.pddl", name)
        assert len(str(raised.value)) <= 200
    with pytest.raises(InputError, match="the name is too long"):
        aspexplain.explain(name, COKE / "problem.pddl", COKE / "plan")
    with pytest.raises(InputError, match="the name holds a NUL character"):
        aspexplain.validate_plan(COKE / "domain.pddl", COKE / "problem.pddl", "plan\0")


def test_the_api_keeps_a_blank_plan_as_the_empty_plan() -> None:
    import aspexplain
    from aspexplain.errors import InvalidPlanError

    for blank in ("", "  "):  # as documented: the command line refuses it, the API does not
        with pytest.raises(InvalidPlanError, match=r"after 0 step\(s\)"):
            aspexplain.validate_plan(COKE / "domain.pddl", COKE / "problem.pddl", blank)

# Deep formulas (issue 26, class 8): coke's Serve with its precondition or its effect nested
# LEVELS deep in one connective. Past the limit it is refused at the first list too deep,
# before any stage recurses (700 levels were a RecursionError); at the limit, every stage runs.
NESTING = {
    "or": "(or (served ?d) {})",
    "not": "(not {})",
    "imply": "(imply (served ?d) {})",
    "exists": "(exists (?x{k} - drink) {})",
    "forall": "(forall (?x{k} - drink) {})",
    "when": "(when (inFridge ?d) {})",
}


def _nested_domain(op: str, levels: int) -> str:
    """Serve's precondition (line 5) or its effect (line 6, `when`) `levels` deep."""
    formula = "(served ?d)" if op == "when" else "(inFridge ?d)"
    if op == "not" and levels % 2:
        formula = "(served ?d)"  # an odd number of nots: Serve's precondition still holds
    count = levels - 1 if op == "when" else levels  # the effect's `and` is a level too
    for k in range(count):
        formula = NESTING[op].replace("{k}", str(k)).replace("{}", formula)
    precondition, effect = ("(inFridge ?d)", formula) if op == "when" else (formula, "(served ?d)")
    return ("(define (domain coke) (:requirements :adl)\n  (:types drink)\n"
            "  (:predicates (inFridge ?d - drink) (served ?d - drink))\n"
            "  (:action Serve :parameters (?d - drink)\n"
            f"    :precondition {precondition}\n"
            f"    :effect (and (not (inFridge ?d)) {effect}))\n"
            "  (:action RefillFridge :parameters (?d - drink)\n"
            "    :precondition (not (inFridge ?d)) :effect (inFridge ?d)))\n")


@pytest.mark.parametrize("op", sorted(NESTING))
def test_a_formula_past_the_nesting_limit_is_one_line(op: str, tmp_path: Path) -> None:
    from aspexplain.pddl.forms import MAX_NESTING

    text = _nested_domain(op, MAX_NESTING + 1)
    domain = tmp_path / "domain.pddl"
    domain.write_text(text)
    line = 6 if op == "when" else 5
    column = text.splitlines()[line - 1].rfind(f"({op} ") + 1
    result = run_cli("validate", str(domain), str(EXAMPLES / "coke" / "problem.pddl"),
                     str(EXAMPLES / "coke" / "plan"))
    assert result.returncode == 2, result.stderr
    assert result.stderr == (f"aspexplain: {domain}:{line}:{column}: '{op}' nested "
                             f"{MAX_NESTING + 1} levels deep: conditions and effects may nest "
                             f"at most {MAX_NESTING}\n")
    assert result.stdout == ""


def test_a_formula_at_the_nesting_limit_is_explained(tmp_path: Path) -> None:
    """The deepest shape: or and and alternating (nothing merges them), in the precondition,
    the goal and a when's condition, MAX_NESTING levels each, through every stage."""
    from aspexplain.pddl.forms import MAX_NESTING

    def alternating(levels: int, d: str = "?d") -> str:
        formula = f"(inFridge {d})"
        for k in range(levels):
            formula = (f"(or (served {d}) {formula})" if k % 2 == 0
                       else f"(and (inFridge {d}) {formula})")
        return formula

    (tmp_path / "domain.pddl").write_text(
        "(define (domain coke) (:requirements :adl)\n  (:types drink)\n"
        "  (:predicates (inFridge ?d - drink) (served ?d - drink))\n"
        f"  (:action Serve :parameters (?d - drink) :precondition {alternating(MAX_NESTING)}\n"
        # the effect's and and the when are two levels
        f"    :effect (and (not (inFridge ?d)) (when {alternating(MAX_NESTING - 2)} "
        "(served ?d))))\n"
        "  (:action RefillFridge :parameters (?d - drink)\n"
        "    :precondition (not (inFridge ?d)) :effect (inFridge ?d)))\n")
    # inside the goal's and: one level less (alternating's outer `or`, as MAX_NESTING is even)
    assert MAX_NESTING % 2 == 0
    (tmp_path / "problem.pddl").write_text(
        "(define (problem serve-coke) (:domain coke) (:objects coke - drink)\n"
        "  (:init (inFridge coke))\n"
        f"  (:goal (and (served coke) {alternating(MAX_NESTING - 1, 'coke')} (inFridge coke))))\n")
    (tmp_path / "plan").write_text((EXAMPLES / "coke" / "plan").read_text())
    assert run_cli("validate", str(tmp_path)).returncode == 0
    explained = run_cli("explain", str(tmp_path))
    assert explained.returncode == 0, explained.stderr
    assert explained.stdout.startswith("0 (Serve coke)\n")


def test_an_and_right_inside_an_and_adds_no_level(tmp_path: Path) -> None:
    """3,000 nested `and`s read as one, in a formula as at the top of a condition."""
    text = _nested_domain("or", 1).replace(
        "(inFridge ?d))", "(and " * 3000 + "(inFridge ?d)" + ")" * 3000 + ")", 1)
    (tmp_path / "domain.pddl").write_text(text)
    result = run_cli("validate", str(tmp_path / "domain.pddl"),
                     str(EXAMPLES / "coke" / "problem.pddl"), str(EXAMPLES / "coke" / "plan"))
    assert result.returncode == 0, result.stderr
