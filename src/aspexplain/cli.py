"""The command line: `aspexplain explain|validate|facts|report|minimize (DOMAIN PROBLEM PLAN |
FOLDER)`, `aspexplain why (DOMAIN PROBLEM PLAN | FOLDER) STEP` (the options of why, minimize
and explain --why: `cli_why.py`), and `aspexplain lexicon DOMAIN [PROBLEM]` (its options and
those of the wording: `cli_words.py`).

Start-up is guarded: at the top this module imports only what costs nothing, and `main`
installs its Ctrl-C handling before it imports argparse, clingo and the rest, so an interrupt
at any moment ends with one line and exit 130, not a traceback. The options are checked as
argparse parses them, before any input is read. Output is flushed inside `main`, so a full
disk or a closed pipe is seen there too.
"""

from __future__ import annotations

import sys

from aspexplain.exitcodes import (
    EXIT_BAD_INPUT,
    EXIT_BROKEN_PIPE,
    EXIT_INTERNAL,
    EXIT_INTERRUPTED,
    EXIT_INVALID_PLAN,
    EXIT_IO,
    EXIT_OK,
    EXIT_TIMEOUT,
)

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    import argparse
    from collections.abc import Callable, Sequence
    from typing import NoReturn

    from aspexplain.sources import Loaded

__all__ = ["EXIT_INTERNAL", "build_parser", "main"]

STDIN = "-"

# what each exit code means, for the subcommands' --help (README.md's table says the same)
_EXIT_MEANINGS = {
    EXIT_OK: "done: explained, valid, or facts written",
    EXIT_INVALID_PLAN: "the plan is invalid: a step is not applicable, or the goal is not reached",
    EXIT_BAD_INPUT: "unreadable or unsupported input, or bad usage",
    EXIT_TIMEOUT: "--timeout was reached: the output lists what is undecided",
    EXIT_INTERNAL: "an internal error of aspexplain (please report it)",
    EXIT_IO: "the output cannot be written (a full disk, ...)",
    EXIT_INTERRUPTED: "interrupted (Ctrl-C)",
    EXIT_BROKEN_PIPE: "the output's reader went away (as in '| head'); nothing is said",
}

_INPUTS_HELP = (
    "DOMAIN PROBLEM PLAN, or one FOLDER holding domain.pddl, one problem and one plan (plan, "
    "plan.txt, plan.ipc, sas_plan, sas_plan.N or *.plan). A name that exists is a file. "
    "Otherwise PLAN may be the plan itself, such as '(a x);(b y)', and DOMAIN or PROBLEM the "
    "PDDL text. Any one of DOMAIN, PROBLEM and PLAN (at most one) may be '-' for standard input."
)

_COMMANDS = {
    "explain": (
        "explain each step of a valid plan",
        "Explain each step of a valid plan, one paragraph per step: first why the step is "
        "required (the D-links it consumes), then what it makes possible (the E-links it "
        "produces, and the E-links from Init it consumes).",
        ["aspexplain explain examples/coke",
         "aspexplain explain examples/door --step 2 --format json",
         "aspexplain explain domain.pddl problem.pddl sas_plan --timeout 30"],
        "explained",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT, EXIT_TIMEOUT),
    ),
    "validate": (
        "check that a plan is valid",
        "Check that the plan is applicable and reaches the goal, as VAL does: print 'valid', "
        "or name the first step that is not applicable or the goal facts left unmet.",
        ["aspexplain validate examples/coke",
         "aspexplain validate domain.pddl problem.pddl - < sas_plan"],
        "the plan is valid ('valid' is printed)",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT),
    ),
    "facts": (
        "print the plan as ASP instance facts",
        "Print a valid plan as the ASP instance the encodings in asp/ read (the format is in "
        "asp/README.md), to run clingo on it by hand.",
        ["aspexplain facts examples/coke > coke.lp"],
        "the facts are written",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT),
    ),
    "why": (
        "answer 'why this step?' for one step of a valid plan",
        "Say everything about one step, the last argument STEP (a number from 0, or the "
        "step's text such as '(RefillFridge coke)' when it names exactly one step): its D-links "
        "with a witness and what would have happened otherwise, its E-links in and out, "
        "whether it is superfluous (and then a valid plan without it), what fails when it "
        "alone is removed, and the goal facts it serves through chains of E-links.",
        ["aspexplain why examples/coke 1",
         "aspexplain why examples/door '(MoveOfficeLab)' --format json",
         "aspexplain why domain.pddl problem.pddl sas_plan 12"],
        "answered",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT),
    ),
    "minimize": (
        "print a shortest valid subsequence of a valid plan",
        "Print a shortest valid subsequence of the plan as an IPC plan file on stdout (an ASP "
        "optimisation), and the steps it removes on stderr. The plan it prints has no "
        "superfluous step.",
        ["aspexplain minimize examples/coke",
         "aspexplain minimize domain.pddl problem.pddl sas_plan > sas_plan.min",
         "aspexplain minimize domain.pddl problem.pddl sas_plan --timeout 30"],
        "minimized (the plan printed is proven shortest)",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT, EXIT_TIMEOUT),
    ),
    "report": (
        "write a self-contained HTML report of the plan's links",
        "Write one HTML file to open in a browser, which loads nothing from anywhere: the plan "
        "as a timeline (E-links as arcs above the steps, D-links below, causal links on "
        "demand), each step's explanation below it; click or hover a step to highlight its "
        "links and read its paragraph.",
        ["aspexplain report examples/door -o door.html",
         "aspexplain report domain.pddl problem.pddl sas_plan -o plan.html --timeout 30"],
        "the report is written",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT, EXIT_TIMEOUT),
    ),
}
_ALWAYS = (EXIT_INTERNAL, EXIT_IO, EXIT_INTERRUPTED, EXIT_BROKEN_PIPE)


def _epilog(examples: Sequence[str], done: str, codes: Sequence[int]) -> str:
    lines = ["examples:", *(f"  {example}" for example in examples), "", "exit codes:",
             f"  {EXIT_OK:<4} {done}"]
    lines += [f"  {code:<4} {_EXIT_MEANINGS[code]}" for code in (*codes, *_ALWAYS)]
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    import argparse
    import textwrap

    from aspexplain.limits import DEFAULT_MAX_INPUT_MB

    class Version(argparse.Action):
        """--version, reading the installed version only when asked: importlib.metadata
        costs more start-up time than the rest of the command line together."""

        def __init__(self, option_strings: Sequence[str], dest: str, **_: object) -> None:
            super().__init__(option_strings, dest, nargs=0,
                             help="show the version number and exit")

        def __call__(self, parser: argparse.ArgumentParser, *_: object) -> None:
            from aspexplain import __version__

            _write(f"aspexplain {__version__}\n")
            parser.exit()

    class Parser(argparse.ArgumentParser):
        def error(self, message: str) -> NoReturn:
            """One line instead of argparse's usage block, pointing to this command's help
            (`aspexplain explain --help` for an error in explain's options)."""
            self.exit(EXIT_BAD_INPUT,
                      f"aspexplain: error: {message} (see {self.prog} --help)\n")

    parser = Parser(
        prog="aspexplain",
        description="Explain a task plan step by step: E-links (enables) and D-links (demands), "
        "computed with counterfactual reasoning in ASP.",
        epilog="'aspexplain COMMAND --help' shows each command's inputs, examples and exit codes.",
    )
    parser.add_argument("--version", action=Version)
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                     parser_class=Parser)
    subparsers = {}
    for name, (summary, description, examples, done, codes) in _COMMANDS.items():
        sub = commands.add_parser(name, help=summary, description=textwrap.fill(description, 78),
                                  epilog=_epilog(examples, done, codes),
                                  formatter_class=argparse.RawDescriptionHelpFormatter)
        sub.add_argument("inputs", nargs="+", metavar="INPUT", help=_INPUTS_HELP)
        sub.add_argument("--max-input-mb", type=_limit("--max-input-mb", "MB"),
                         default=DEFAULT_MAX_INPUT_MB, metavar="MB",
                         help="refuse an input (a file or standard input) larger than this "
                         f"(default: {DEFAULT_MAX_INPUT_MB})")
        sub.set_defaults(command_parser=sub)
        subparsers[name] = sub
    explain = subparsers["explain"]
    explain.add_argument("--format", choices=("text", "json", "plan-explainer", "dot"),
                         default="text",
                         help="text (default), json, the JSON of the paper's plan-explainer "
                         "(not with --links causal: it holds D- and E-links), or a Graphviz "
                         "graph of the links (dot; render it with 'dot -Tsvg')")
    explain.add_argument("--links", choices=("ed", "causal"), default="ed",
                         help="word the E- and D-links (default), or the causal links as the "
                         "standard approach reads them, for contrast")
    explain.add_argument("--step", type=_step_number, metavar="N",
                         help="explain only step N (from 0); with --format json or "
                         "plan-explainer only the explanations are filtered, the links, "
                         "demanders and superfluous steps are always those of the whole plan")
    explain.add_argument("--timeout", type=_limit("--timeout", "seconds"), metavar="SECONDS",
                         help="stop deciding demanders after this long; what is left undecided "
                         f"is listed, and the exit code is {EXIT_TIMEOUT}")
    explain.add_argument("--lexicon", metavar="FILE",
                         help="TOML lexicon for the wording (default: lexicon.toml beside the "
                         "domain, if there is one)")
    from aspexplain import cli_why

    cli_why.add_options(subparsers, _limit, EXIT_TIMEOUT)
    report = subparsers["report"]
    report.add_argument("-o", "--output", default=STDIN, metavar="FILE",
                        help="the HTML file to write (default: '-', standard output)")
    report.add_argument("--timeout", type=_limit("--timeout", "seconds"), metavar="SECONDS",
                        help="stop deciding demanders after this long, as explain --timeout")
    report.add_argument("--lexicon", metavar="FILE", help="TOML lexicon, as explain --lexicon")

    from aspexplain import cli_words

    cli_words.add_word_options(explain, _step_number)
    cli_words.add_lexicon_command(
        commands, _epilog(cli_words.LEXICON_EXAMPLES, "the lexicon is written", (EXIT_BAD_INPUT,)),
        _limit("--max-input-mb", "MB"))
    return parser


def _limit(name: str, unit: str) -> Callable[[str], float]:
    """An argparse type: a finite number above 0, refused while parsing (before any input)."""
    import argparse

    from aspexplain.errors import UsageError, positive_limit

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"'{text}' is not a number of {unit} above 0") from None
        try:
            return positive_limit(value, name, unit)
        except UsageError:
            raise argparse.ArgumentTypeError(
                f"'{text}' is not a finite number of {unit} above 0") from None

    return parse


def _step_number(text: str) -> int:
    """An argparse type: a step index, 0 or more (whether the plan has it is known later)."""
    import argparse

    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a step number (0, 1, ...)") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"'{text}' is not a step number: steps are counted "
                                         "from 0")
    return value


def _check_usage(arguments: argparse.Namespace) -> None:
    """Refuse what the options cannot mean together, before any input is read."""
    from aspexplain import cli_why, cli_words

    if cli_words.check_usage(arguments):
        return
    command = arguments.command_parser
    inputs = arguments.inputs
    cli_why.take_step(arguments)
    if len(inputs) not in (1, 3):
        command.error(f"expected DOMAIN PROBLEM PLAN or FOLDER, given {len(inputs)} inputs")
    if inputs.count(STDIN) > 1:
        command.error("at most one of DOMAIN, PROBLEM and PLAN can be '-' (standard input)")
    if inputs == [STDIN]:
        command.error("'-' (standard input) can be DOMAIN, PROBLEM or PLAN, not a FOLDER")
    if getattr(arguments, "format", None) == "plan-explainer" and arguments.links == "causal":
        command.error("--format plan-explainer holds D- and E-links, which --links causal does "
                      "not compute: use --format json or text with --links causal")
    if getattr(arguments, "format", None) == "dot" and arguments.step is not None:
        command.error("--format dot draws the whole plan: it does not go with --step")


def _load(inputs: list[str], max_mb: float) -> Loaded:
    from pathlib import Path

    from aspexplain.errors import InputError, Location
    from aspexplain.sources import STDIN_NAME, Text, folder_triple, load, read_stream

    if len(inputs) == 1:
        return load(*folder_triple(Path(inputs[0])), max_mb)
    if STDIN in inputs and sys.stdin is None:  # started with standard input closed (<&-)
        raise InputError("is closed, so '-' has nothing to read", Location(STDIN_NAME))
    sources: list[str | Text] = [read_stream(sys.stdin.buffer, max_mb) if name == STDIN else name
                                 for name in inputs]
    return load(*sources, max_mb)


def _write(text: str) -> None:
    """Write to stdout and flush now, so a write error is seen here, not at exit."""
    if sys.stdout is None:  # started with standard output closed (>&-)
        raise _OutputError("standard output is closed", ValueError("closed"))
    try:
        sys.stdout.write(text)
        sys.stdout.flush()
    except OSError as error:
        raise _OutputError(error.strerror or str(error), error) from None
    except UnicodeEncodeError as error:
        raise _OutputError(f"standard output's encoding ({error.encoding}) cannot encode "
                           f"{error.object[error.start:error.end]!r}; set PYTHONIOENCODING=utf-8",
                           error) from None


class _OutputError(Exception):
    """Standard output cannot be written (a full disk, a closed pipe): the user's environment."""

    def __init__(self, message: str, error: Exception) -> None:
        super().__init__(message)
        self.error = error


def _run(arguments: argparse.Namespace) -> int:
    from aspexplain import cli_words
    from aspexplain.validate import validate

    command = arguments.command_parser
    if arguments.command == "lexicon":
        lexicon, warnings = cli_words.starter(arguments, sys.stdin)
        for warning in warnings:
            _say(f"warning: {warning}")
        _write(lexicon)
        return EXIT_OK
    loaded = _load(arguments.inputs, arguments.max_input_mb)
    for warning in loaded.warnings:
        _say(f"warning: {warning}")
    steps = len(loaded.task.steps)
    if getattr(arguments, "step", None) is not None and arguments.step >= steps:
        command.error(f"--step {arguments.step}: the plan's steps are 0 to {steps - 1}"
                      if steps else f"--step {arguments.step}: the plan has no steps")
    cli_words.check_focus(arguments, loaded)
    validate(loaded.task, loaded.plan_name)
    if arguments.command == "validate":
        _write("valid\n")
        return EXIT_OK
    if arguments.command == "facts":
        from aspexplain.instance import instance_facts

        _write(instance_facts(loaded.task))
        return EXIT_OK
    if arguments.command == "why":
        from aspexplain import cli_why

        cli_why.why(arguments, loaded, _write, _say)
        return EXIT_OK
    if arguments.command == "minimize":
        from aspexplain import cli_why

        return EXIT_OK if cli_why.minimize(arguments, loaded, _write, _say) else EXIT_TIMEOUT
    if arguments.command == "report":
        return _report(arguments, loaded)
    return _explain(arguments, loaded)


def _explain(arguments: argparse.Namespace, loaded: Loaded) -> int:
    from aspexplain.api import explain_task, find_lexicon
    from aspexplain.cli_words import chosen_words
    from aspexplain.progress import ProgressBar
    from aspexplain.render import (
        superfluous_warnings,
        to_json,
        to_plan_explainer,
        to_text,
        undecided_text,
    )

    lexicon = find_lexicon(loaded, arguments.lexicon)
    with ProgressBar() as progress:
        explanation = explain_task(loaded.task, lexicon=lexicon, timeout=arguments.timeout,
                                   progress=progress, causal_only=arguments.links == "causal")
    for warning in superfluous_warnings(explanation):
        _say(warning)
    from aspexplain import cli_why

    explanation, found = cli_why.with_why(arguments, loaded, explanation, lexicon)
    entries = (explanation.causal_explanations if arguments.links == "causal"
               else explanation.explanations)
    entries, summary = chosen_words(arguments, explanation, loaded, lexicon, entries)
    if arguments.format == "json" and found is not None:
        output = cli_why.witness_json(explanation, entries, summary, loaded, found)
    elif arguments.format == "json":
        output = to_json(explanation, entries, summary)
    elif arguments.format == "plan-explainer":
        output = to_plan_explainer(explanation, entries)
    elif arguments.format == "dot":
        from aspexplain.dot import to_dot
        from aspexplain.pictures import fact_phrases

        output = to_dot(explanation, fact_phrases(loaded.task, lexicon),
                        causal=arguments.links == "causal")
    elif summary is not None:
        output = to_text([summary]) + undecided_text(explanation)
    else:
        output = to_text(entries) + undecided_text(explanation)
    _write(output)
    if not explanation.complete:
        _say(f"the time limit of {arguments.timeout:g} s was reached; what was not decided "
             "is listed as undecided")
        return EXIT_TIMEOUT
    return EXIT_OK


def _report(arguments: argparse.Namespace, loaded: Loaded) -> int:
    """The HTML report, to standard output or to the file of -o."""
    from pathlib import Path

    from aspexplain.api import explain_task, find_lexicon
    from aspexplain.pictures import fact_phrases
    from aspexplain.progress import ProgressBar
    from aspexplain.render import superfluous_warnings
    from aspexplain.report import ReportExtras, to_html
    from aspexplain.summary import summarize

    lexicon = find_lexicon(loaded, arguments.lexicon)
    with ProgressBar() as progress:
        explanation = explain_task(loaded.task, lexicon=lexicon, timeout=arguments.timeout,
                                   progress=progress)
    for warning in superfluous_warnings(explanation):
        _say(warning)
    title = f"{loaded.domain.name} \N{EM DASH} {loaded.problem.name} ({loaded.plan_name})"
    extras = ReportExtras(summary=summarize(explanation, loaded.task, lexicon).text)
    page = to_html(explanation, fact_phrases(loaded.task, lexicon), title, extras)
    if arguments.output == STDIN:
        _write(page)
    else:
        try:
            Path(arguments.output).write_text(page, encoding="utf-8")
        except OSError as error:
            raise _OutputError(f"{arguments.output}: {error.strerror or error}", error) from None
    if not explanation.complete:
        _say(f"the time limit of {arguments.timeout:g} s was reached; what was not decided "
             "is listed as undecided in the report")
        return EXIT_TIMEOUT
    return EXIT_OK


def _silence_stdout() -> None:
    """After a write error, send what is still buffered to /dev/null, so the interpreter's own
    flush at exit does not fail again and print 'Exception ignored' (Python's signal docs)."""
    import os

    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # not a real file (in-process callers)
        pass


def _say(message: str) -> None:
    """One line on stderr, whatever its encoding; if stderr is gone, the exit code is all
    that is left."""
    import contextlib

    line = f"aspexplain: {message}\n"
    if sys.stderr is None:  # started with stderr closed (2>&-)
        return
    with contextlib.suppress(OSError):
        try:
            sys.stderr.write(line)
        except UnicodeEncodeError:
            sys.stderr.write(line.encode("ascii", "backslashreplace").decode("ascii"))
        sys.stderr.flush()


def _commands(argv: Sequence[str] | None) -> int:
    """Parse, check and run; every error the user or the environment can cause is one line."""
    from aspexplain.errors import AspexplainError

    try:
        try:
            if sys.stdout is None:  # every command writes to stdout: say so before any work
                _write("")
            arguments = build_parser().parse_args(argv)
            _check_usage(arguments)
        except SystemExit as stop:  # --help, --version, or a usage error already printed
            _write("")  # --help's text is still buffered: flush it here
            return stop.code if isinstance(stop.code, int) else EXIT_BAD_INPUT
        return _run(arguments)
    except SystemExit as stop:  # a usage error found once the input was read (--step)
        return stop.code if isinstance(stop.code, int) else EXIT_BAD_INPUT
    except AspexplainError as error:
        _say(str(error))
        return error.exit_code
    except _OutputError as error:
        _silence_stdout()
        if isinstance(error.error, BrokenPipeError):
            return EXIT_BROKEN_PIPE  # quietly, as a tool killed by SIGPIPE
        _say(f"cannot write the output: {error}")
        return EXIT_IO
    except OSError as error:  # an input's environment, not our bug: one line, no errno
        where = f"{error.filename}: " if error.filename else ""
        _say(f"{where}{error.strerror or error}")
        return EXIT_IO
    except Exception as error:
        _say(f"internal error ({type(error).__name__}: {error}); please report it")
        return EXIT_INTERNAL


def _interrupt(signum: int, frame: object) -> None:
    """The first Ctrl-C stops the run; any more while it stops are ignored, so the
    one-line message and exit 130 cannot be cut short by a second traceback."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    raise KeyboardInterrupt


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return its exit code.

    With `argv` None this is the program itself (the console script, `python -m aspexplain`):
    Ctrl-C stays handled until the process ends. With `argv` given (a caller in the same
    process), the caller's SIGINT handler is put back on return.
    """
    signal = previous = None
    try:
        import signal

        previous = signal.signal(signal.SIGINT, _interrupt)
        code = _commands(argv)
        if argv is None:
            signal.signal(signal.SIGINT, signal.SIG_IGN)  # the run is over: exit with its code
        return code
    except KeyboardInterrupt:
        if signal is not None:
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        _say("interrupted")
        return EXIT_INTERRUPTED
    finally:
        if argv is not None and signal is not None and previous is not None:
            signal.signal(signal.SIGINT, previous)
