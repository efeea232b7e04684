"""Usage the command line refuses before any input is read, across its commands (issue 26):

- an option that the format or mode asked for cannot honour (`--format dot --steps 1..2`,
  `--why --links causal`, `--step 1` with a text `--summary`): each would have been silently
  ignored, so the user believed it was applied; now it is one line naming both options;
- an output (`report -o FILE`) that names one of the inputs, the lexicon included: the
  report would have replaced the domain with HTML;
- `--no-lexicon`, the way to turn off the `lexicon.toml` found beside the domain (and
  `--lexicon ''`, which read the current directory, now points to it).

It also refuses the inputs no command can read (more than one '-', an empty or blank file
name), with the checks of each command's own options (words.check_usage, why.take_step).
Kept apart from run.py, which only calls in here, as words.py keeps the wording's options.
Like run.py, nothing is imported at the top that costs start-up time.
"""

from __future__ import annotations

from aspexplain.cli.output import STDIN

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    import argparse

    from aspexplain.task.sources import Loaded
    from aspexplain.words.lexicon import Lexicon

LEXICON_NAME = "lexicon.toml"  # as api.LEXICON_NAME, not imported: api imports clingo


def add_no_lexicon(command: argparse.ArgumentParser) -> None:
    """`--no-lexicon` for a command that has `--lexicon`."""
    command.add_argument("--no-lexicon", action="store_true",
                         help="use the default wording (from the names), even when there is "
                         f"a {LEXICON_NAME} beside the domain")


def _explain_options(arguments: argparse.Namespace) -> list[tuple[str, str]]:
    """The options of explain given on this command line that choose what is said, each as
    (its name, what it does to the paragraphs: for the messages), in `explain --help`'s
    order."""
    given = [("--step", arguments.step is not None), ("--why", arguments.why),
             ("--shortest-witness", arguments.shortest_witness),
             ("--summary", arguments.summary), ("--object", arguments.focus_object is not None),
             ("--steps", arguments.steps is not None), ("--order", arguments.order is not None),
             ("--detail", arguments.detail is not None), ("--static", arguments.static)]
    return [(name, _ACTS[name]) for name, present in given if present]


# what each of these options does to explain's paragraphs, for the messages
_ACTS = {"--step": "chooses", "--steps": "chooses", "--object": "cuts down",
         "--order": "orders", "--why": "adds to", "--shortest-witness": "adds to",
         "--summary": "replaces", "--detail": "sets how much is said in", "--static": "adds to"}


def check(arguments: argparse.Namespace) -> None:
    """Refuse, with one usage line, what these options cannot mean together (see the module's
    docstring); called by check_usage after its own checks, before any input is read."""
    error = arguments.command_parser.error
    lexicon = getattr(arguments, "lexicon", None)  # an empty one: refuse_blank
    if lexicon is not None and getattr(arguments, "no_lexicon", False):
        error("--lexicon FILE and --no-lexicon choose the wording both: give one of them")
    if arguments.command == "explain":
        _check_explain(arguments)
    _check_output(arguments)


def _check_explain(arguments: argparse.Namespace) -> None:
    """explain's options that its --format or --links cannot honour; then --order's default."""
    error = arguments.command_parser.error
    options = _explain_options(arguments)
    causal = arguments.links == "causal"
    if arguments.format == "dot":
        for name, _ in options:
            if name != "--step":  # refused before, in check_usage
                error(f"--format dot draws the whole plan's links, not paragraphs: it does not "
                      f"go with {name} (use --format text or json with {name})")
    if causal:
        for name, _ in options:
            if name in ("--why", "--shortest-witness"):
                error(f"{name} gives the demanders (of D-links) a witness, and --links causal "
                      "computes no demanders: drop one of them")
            if name in ("--order", "--detail", "--static"):
                error(f"{name} words the D-links and E-links, which --links causal does not "
                      "compute: drop one of them")
        if arguments.timeout is not None:
            error("--timeout limits deciding the demanders, which --links causal does not "
                  "compute (it does not search): drop one of them")
    if arguments.summary and arguments.format == "text":
        for name, acts in options:
            # --object cuts the summary too, and --detail sets its length
            if name not in ("--summary", "--object", "--detail"):
                error(f"--summary prints the summary alone in text, not the paragraphs "
                      f"{name} {acts}: add --format json for both, or drop one of them")
    if arguments.order is None:  # not given: explain's default
        arguments.order = "d-first"
    if arguments.detail is None:
        arguments.detail = "normal"
    if arguments.static and arguments.detail == "full":
        error("--static: --detail full says the facts no step changes already: drop one of "
              "them")


def _check_output(arguments: argparse.Namespace) -> None:
    """An output file (report's -o) must not be one of the inputs: writing it would destroy
    the input. Same file means same inode (os.path.samefile), so a symbolic or hard link, or
    another spelling of the path, is found too; an output that does not exist yet cannot be
    an input."""
    import os

    output = getattr(arguments, "output", None)
    if output is None or output == STDIN or not os.path.exists(output):
        return
    if os.path.isdir(output):  # found before the report is made, not when it is written
        arguments.command_parser.error(f"-o {output} is a folder: give the report's file name "
                                       f"(such as {os.path.join(output, 'report.html')})")
    for role, path in _input_files(arguments):
        try:
            same = os.path.samefile(output, path)
        except (OSError, ValueError):  # it cannot be read either: reading it will say so
            continue
        if same:
            arguments.command_parser.error(
                f"-o {output} is the {role}, an input: writing the report there would replace "
                "it; give another file")


def _input_files(arguments: argparse.Namespace) -> list[tuple[str, str]]:
    """The files this command line reads, as (role, path): DOMAIN PROBLEM PLAN or those of
    FOLDER, and the lexicon (given, or the one beside the domain)."""
    import os
    from pathlib import Path

    from aspexplain.errors import AspexplainError
    from aspexplain.task.sources import folder_triple

    inputs = arguments.inputs
    files: list[tuple[str, str]] = []
    if len(inputs) == 1:
        try:
            files = list(zip(("domain", "problem", "plan"), map(str, folder_triple(
                Path(inputs[0]))), strict=True))
        except AspexplainError:  # a bad folder: reading it says what is wrong
            return []
    else:
        files = [(role, name) for role, name in zip(("domain", "problem", "plan"), inputs,
                                                    strict=False) if name != STDIN]
    # an input that is PDDL or plan text rather than a file name names no file
    files = [(role, name) for role, name in files if name and os.path.lexists(name)]
    lexicon = getattr(arguments, "lexicon", None)
    if lexicon is not None:
        files.append(("lexicon", lexicon))
    elif not getattr(arguments, "no_lexicon", True) and files and files[0][0] == "domain":
        files.append(("lexicon", str(Path(files[0][1]).parent / LEXICON_NAME)))
    return files


def lexicon(arguments: argparse.Namespace, loaded: Loaded) -> Lexicon:
    """The lexicon of the wording: none with --no-lexicon, else as api.find_lexicon finds it."""
    from aspexplain.api import find_lexicon
    from aspexplain.words.lexicon import Lexicon

    if arguments.no_lexicon:
        return Lexicon()
    return find_lexicon(loaded, arguments.lexicon)


def check_usage(arguments: argparse.Namespace) -> None:
    """Refuse what the options cannot mean together, before any input is read; for the
    commands that read a plan, after their own checks (run._check_usage)."""
    command = arguments.command_parser
    inputs = arguments.inputs
    # explain, report and why plan first when given DOMAIN PROBLEM alone (cli/plan.py)
    planning = len(inputs) == 2 and arguments.command in ("explain", "report", "why")
    if len(inputs) not in (1, 3) and not planning:
        command.error(f"expected DOMAIN PROBLEM PLAN or FOLDER, given {len(inputs)} inputs")
    refuse_blank(arguments, ("FOLDER",) if len(inputs) == 1 else ("DOMAIN", "PROBLEM", "PLAN"))
    if inputs.count(STDIN) > 1:
        command.error("at most one of DOMAIN, PROBLEM and PLAN can be '-' (standard input)")
    if inputs == [STDIN]:
        command.error("'-' (standard input) can be DOMAIN, PROBLEM or PLAN, not a FOLDER")
    if getattr(arguments, "format", None) == "plan-explainer" and arguments.links == "causal":
        command.error("--format plan-explainer holds D- and E-links, which --links causal does "
                      "not compute: use --format json or text with --links causal")
    if getattr(arguments, "format", None) == "dot" and arguments.step is not None:
        command.error("--format dot draws the whole plan: it does not go with --step")
    check(arguments)


# what to give instead of an empty argument, by the argument
_BLANK_HINTS = {"PLAN": " (the empty plan is an empty file)",
                "--lexicon": " (--no-lexicon words without one)",
                "-o": " (standard output is '-', the default)"}


def refuse_blank(arguments: argparse.Namespace, roles: tuple[str, ...]) -> None:
    """An empty or blank file argument is a slip (`"$PLAN"` with PLAN unset), not the empty
    plan nor the current folder: refuse it, naming the argument (a blank name that exists is a
    file, as any name that exists is). An output name too long for any file is refused here
    too, before a report is computed for it (an input's is, as it is read)."""
    import errno
    import os

    from aspexplain.errors import cut

    named = list(zip(roles, arguments.inputs, strict=False))
    named += [(option, getattr(arguments, attribute, None))
              for option, attribute in (("--lexicon", "lexicon"), ("-o", "output"))]
    for role, name in named:
        if name is None or name == STDIN:
            continue
        try:
            os.lstat(name)
            exists = True
        except OSError as error:
            exists = False
            if role == "-o" and error.errno == errno.ENAMETOOLONG:
                arguments.command_parser.error(f"-o {cut(name, 60)}: the name is too long for "
                                               f"a file ({len(name):,} characters)")
        if not name.strip() and not exists:
            arguments.command_parser.error(
                f"{role} {name!r} is {'blank' if name else 'empty'}, so it names no file"
                + _BLANK_HINTS.get(role, ""))


def jobs(arguments: argparse.Namespace) -> int:
    """The --jobs given, else the CPUs this process may use (with --scheduler and no --jobs,
    1: the cluster's threads say how many shares, api.explain_task)."""
    if getattr(arguments, "jobs", None) is not None:
        return int(arguments.jobs)
    if getattr(arguments, "scheduler", None) is not None and arguments.command != "batch":
        return 1
    from aspexplain.decide.parallel import usable_cpus

    return usable_cpus()


def scheduler(arguments: argparse.Namespace) -> str | None:
    """--scheduler, refused when the dask extra is not installed (before any input is read)."""
    address = getattr(arguments, "scheduler", None)
    if address is None:
        return None
    import importlib.util

    if importlib.util.find_spec("distributed") is None:
        arguments.command_parser.error("--scheduler needs the dask extra: pip install "
                                       "'aspexplain[dask]'")
    if not address.strip():
        arguments.command_parser.error("--scheduler needs an address, such as "
                                       "tcp://HOST:8786")
    return str(address)
