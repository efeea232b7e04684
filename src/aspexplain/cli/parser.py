"""The command line's parser: the commands, their options, help, examples and exit codes.

Split from cli.py, which runs what this parses. Like it, nothing costly is imported at the top:
argparse and textwrap come in when the parser is built, so Ctrl-C during start-up stays one line.
"""

from __future__ import annotations

from aspexplain.cli.output import STDIN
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
    from decimal import Decimal
    from typing import NoReturn


# what each exit code means, for the subcommands' --help (docs/cli.md's table says the same)
EXIT_MEANINGS = {
    EXIT_OK: "done: explained, valid, or facts written",
    EXIT_INVALID_PLAN: "the plan is invalid: a step is not applicable, or the goal is not reached",
    EXIT_BAD_INPUT: "unreadable or unsupported input, or bad usage",
    EXIT_TIMEOUT: "--timeout was reached: the output lists what is undecided",
    EXIT_INTERNAL: "an internal error of aspexplain (please report it)",
    EXIT_IO: "the output cannot be written (a full disk, ...)",
    EXIT_INTERRUPTED: "interrupted (Ctrl-C)",
    EXIT_BROKEN_PIPE: "the output's reader went away (as in '| head'); nothing is said",
}

# what a code means for one command, where it differs from the above: minimize has nothing
# undecided; its time limit cuts the proof that the plan printed is shortest
_COMMAND_MEANINGS = {
    "minimize": {EXIT_TIMEOUT: "--timeout was reached: the plan printed is the shortest found "
                 "in time"},
    "plan": {EXIT_INVALID_PLAN: "no plan of at most --max-steps steps exists (or none at all)",
             EXIT_TIMEOUT: "--timeout was reached before a plan was found"},
    "whynot": {EXIT_TIMEOUT: "--timeout was reached before the question was answered"},
    "batch": {EXIT_OK: "done: every triple explained in full",
              EXIT_BAD_INPUT: "bad usage or unreadable INPUT, or a triple failed (its row in "
              "the summary says why; the batch went on)",
              EXIT_TIMEOUT: "--timeout cut a triple short (its row says complete: no)"},
}

_INPUTS_HELP = (
    "DOMAIN PROBLEM PLAN, or one FOLDER holding domain.pddl, one problem and one plan (plan, "
    "plan.txt, plan.ipc, sas_plan, sas_plan.N or *.plan). A name that exists is a file. "
    "Otherwise PLAN may be the plan itself, such as '(a x);(b y)', and DOMAIN or PROBLEM the "
    "PDDL text. Any one of DOMAIN, PROBLEM and PLAN (at most one) may be '-' for standard input."
)

_BATCH_INPUTS_HELP = (
    "folder trees laid out as DOMAIN/domain.pddl beside pNN.pddl and pNN.plan (a folder with "
    "domain.pddl and no such pairs is one FOLDER triple), INDEX.tsv files (or folders holding "
    "one), or lists of triples (a text file: DOMAIN PROBLEM PLAN or one FOLDER a line)"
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
    "plan": (
        "find a shortest plan (ASP), printed as an IPC plan file",
        "Find a plan with the fewest steps for DOMAIN PROBLEM (or a FOLDER's domain.pddl and "
        "problem; a plan there is not read), by the ASP encoding asp/plan.lp solved over a "
        "growing horizon, check it with the validator, and print it as an IPC plan file with "
        "Fast Downward's closing '; cost = N' line.",
        ["aspexplain plan examples/coke/domain.pddl examples/coke/problem.pddl",
         "aspexplain plan domain.pddl problem.pddl --max-steps 30 --timeout 60 > sas_plan"],
        "planned (the plan printed has the fewest steps)",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT, EXIT_TIMEOUT),
    ),
    "whynot": (
        "answer 'why not B instead?' about a valid plan",
        "Answer a contrastive question about a valid plan: with --instead '(B ARGS)' and STEP "
        "last, keep the steps before STEP, do B there and plan the rest: B cannot be done "
        "(its unsatisfied preconditions and what made them so), or no plan reaches the goal "
        "within --max-steps, or the contrast plan with what B would have been for in it; "
        "with --without '(B ARGS)', the shortest plan that never does B; with --skip STEP, "
        "the plan without that step.",
        ["aspexplain whynot examples/door 0 --instead '(MoveOfficeLab)'",
         "aspexplain whynot examples/door --without '(AskHumanToOpenLabDoor)' --format json",
         "aspexplain whynot examples/door --skip 2"],
        "answered",
        (EXIT_INVALID_PLAN, EXIT_BAD_INPUT, EXIT_TIMEOUT),
    ),
    "batch": (
        "explain many triples: a corpus, an index, a list",
        "Explain every triple of the INPUTs, --jobs at a time, each in a process of its own: "
        "its JSON into --out DIR (NAME.json, NAME its path such as termes/p04), and its row "
        "into DIR/summary.csv and DIR/summary.jsonl as it is done (steps, links, D-links, "
        "E-links, causal links, superfluous steps, complete, CPU seconds, peak MB, error). A "
        "triple that fails is a row with its error; the batch goes on.",
        ["aspexplain batch ../shared/corpus --out results",
         "aspexplain batch ../shared/corpus --out results --resume --timeout 60",
         "aspexplain batch INDEX.tsv --out results --report --jobs 4"],
        "every triple explained in full",
        (EXIT_BAD_INPUT, EXIT_TIMEOUT),
    ),
}
_ALWAYS = (EXIT_INTERNAL, EXIT_IO, EXIT_INTERRUPTED, EXIT_BROKEN_PIPE)


def _epilog(examples: Sequence[str], done: str, codes: Sequence[int],
            meanings: dict[int, str] | None = None) -> str:
    """The examples and exit codes of a command's --help; `meanings` overrides what a code
    means for this command (one line each, as the others)."""
    meanings = {**EXIT_MEANINGS, **(meanings or {})}
    lines = ["examples:", *(f"  {example}" for example in examples), "", "exit codes:",
             f"  {EXIT_OK:<4} {done}"]
    lines += [f"  {code:<4} {meanings[code]}" for code in (*codes, *_ALWAYS)]
    return "\n".join(lines)


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The command line's parser. Given the arguments to parse, it builds only the command
    they run when they start with one (`explain ...`): building all ten commands' options
    took 7.6 ms of a 150 ms start-up, and explain's alone takes 2.5 (issue 24's start-up
    figure). Otherwise (`--help`, a mistyped command, None) it builds them all."""
    import argparse
    import textwrap

    from aspexplain.pddl.limits import DEFAULT_MAX_INPUT_MB

    class Version(argparse.Action):
        """--version, reading the installed version only when asked: importlib.metadata
        costs more start-up time than the rest of the command line together."""

        def __init__(self, option_strings: Sequence[str], dest: str, **_: object) -> None:
            super().__init__(option_strings, dest, nargs=0,
                             help="show the version number and exit")

        def __call__(self, parser: argparse.ArgumentParser, *_: object) -> None:
            from aspexplain.cli.output import write
            from aspexplain.version import installed_version

            write(f"aspexplain {installed_version()}\n")
            parser.exit()

    class Parser(argparse.ArgumentParser):
        def error(self, message: str) -> NoReturn:
            """One line instead of argparse's usage block, pointing to this command's help
            (`aspexplain explain --help` for an error in explain's options)."""
            from aspexplain.errors import brief  # an argument a megabyte long: cut

            self.exit(EXIT_BAD_INPUT,
                      f"aspexplain: error: {brief(message)} (see {self.prog} --help)\n")

    parser = Parser(
        prog="aspexplain", formatter_class=_lazy_width(argparse.HelpFormatter),
        description="Explain a task plan step by step: E-links (enables) and D-links (demands), "
        "computed with counterfactual reasoning in ASP.",
        epilog="'aspexplain COMMAND --help' shows each command's inputs, examples and exit codes.",
    )
    parser.add_argument("--version", action=Version)
    # prog given as argparse would make it ("aspexplain"): it would write a usage line for it
    # with a formatter, and writing help imports shutil (see _lazy_width)
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                     parser_class=Parser, prog="aspexplain")
    subparsers: dict[str, argparse.ArgumentParser] = {}
    raw = _lazy_width(argparse.RawDescriptionHelpFormatter)
    from aspexplain.cli import words as cli_words

    run = argv[0] if argv else None
    every = (*_COMMANDS, cli_words.COMMAND)
    built = {run} if run in every else set(every)
    for name, (summary, description, examples, done, codes) in _COMMANDS.items():
        if name not in built:
            continue
        sub = commands.add_parser(name, help=summary, description=textwrap.fill(description, 78),
                                  epilog=_epilog(examples, done, codes,
                                                 _COMMAND_MEANINGS.get(name)),
                                  formatter_class=raw)
        sub.add_argument("inputs", nargs="+", metavar="INPUT",
                         help=_BATCH_INPUTS_HELP if name == "batch" else _INPUTS_HELP)
        sub.add_argument("--max-input-mb", type=_limit("--max-input-mb", "MB"),
                         default=DEFAULT_MAX_INPUT_MB, metavar="MB",
                         help="refuse an input (a file, the lexicon or standard input) larger "
                         f"than this (default: {DEFAULT_MAX_INPUT_MB})")
        if name in ("plan", "whynot"):  # taken as by every command, and refused
            sub.add_argument("--epsilon", type=_epsilon, default=None, metavar="TIME",
                             help=f"temporal plans only, and {name} plans sequentially (a "
                             "domain with durative actions is refused), so it is refused: its "
                             "plans have no snaps to keep apart")
        else:
            sub.add_argument("--epsilon", type=_epsilon, default=None, metavar="TIME",
                             help="temporal plans: interfering snaps must be at least this "
                             "far apart (default 0.001, as VAL's -t 0.001 and the separation "
                             "POPF and OPTIC print; 0: only snaps at the same time)")
        sub.set_defaults(command_parser=sub)
        subparsers[name] = sub
    if "explain" in subparsers:
        _add_explain_options(subparsers["explain"])
    from aspexplain.cli import why as cli_why

    cli_why.add_options(subparsers, _limit, EXIT_TIMEOUT)
    from aspexplain.cli import plan as cli_plan

    cli_plan.add_options(subparsers, _limit)
    if "report" in subparsers:
        _add_report_options(subparsers["report"])
    for name in ("explain", "report", "why"):
        if name in subparsers:
            subparsers[name].add_argument(
                "--jobs", type=_jobs, metavar="N",
                help="decide the demanders in N worker processes (default: the CPUs this "
                "process may use; a small plan is decided in one); the output is the same for "
                "every N")
    for name in ("explain", "report", "why", "batch"):
        if name in subparsers:
            subparsers[name].add_argument(
                "--scheduler", metavar="ADDRESS",
                help="decide on the workers of a Dask cluster, such as tcp://HOST:8786 (needs "
                "pip install 'aspexplain[dask]'); the output is the same")
    if "batch" in subparsers:
        _add_batch_options(subparsers["batch"])
    if "explain" in subparsers:
        cli_words.add_word_options(subparsers["explain"], _step_number)
    if cli_words.COMMAND in built:
        cli_words.add_lexicon_command(
            commands,
            _epilog(cli_words.LEXICON_EXAMPLES, "the lexicon is written", (EXIT_BAD_INPUT,)),
            _limit("--max-input-mb", "MB"), raw)
    return parser


def _add_explain_options(explain: argparse.ArgumentParser) -> None:
    """explain's own options; those it shares are added by build_parser and its helpers."""
    explain.add_argument("--format", choices=("text", "json", "plan-explainer", "dot"),
                         default="text",
                         help="text (default), json, the JSON of the paper's plan-explainer "
                         "(not with --links causal: it holds D- and E-links), or a Graphviz "
                         "graph of the links (dot; render it with 'dot -Tsvg'; it draws the "
                         "whole plan's links, so not with --step, --steps, --object, --order, "
                         "--summary, --why or --shortest-witness)")
    explain.add_argument("--links", choices=("ed", "causal"), default="ed",
                         help="word the E- and D-links (default), or the causal links as the "
                         "standard approach reads them, for contrast (causal computes no "
                         "demanders, so not with --why, --shortest-witness, --order, --summary "
                         "or --timeout)")
    explain.add_argument("--step", type=_step_number, metavar="N",
                         help="explain only step N (from 0); with --format json or "
                         "plan-explainer only the explanations are filtered, the links, "
                         "demanders and superfluous steps are always those of the whole plan")
    explain.add_argument("--timeout", type=_limit("--timeout", "seconds"), metavar="SECONDS",
                         help="stop deciding demanders after this long, counted from the start; "
                         "what is left undecided is listed, and the exit code is "
                         f"{EXIT_TIMEOUT} (reached while still reading or grounding: one line, "
                         "no output)")
    explain.add_argument("--lexicon", metavar="FILE",
                         help="TOML lexicon for the wording (default: lexicon.toml beside the "
                         "domain, if there is one; --no-lexicon: none)")
    from aspexplain.cli import usage as cli_usage

    cli_usage.add_no_lexicon(explain)


def _add_report_options(report: argparse.ArgumentParser) -> None:
    from aspexplain.cli import usage as cli_usage

    report.add_argument("-o", "--output", default=STDIN, metavar="FILE",
                        help="the HTML file to write (default: '-', standard output); not one "
                        "of the inputs, which it would replace")
    report.add_argument("--timeout", type=_limit("--timeout", "seconds"), metavar="SECONDS",
                        help="stop deciding demanders after this long, as explain --timeout")
    report.add_argument("--lexicon", metavar="FILE", help="TOML lexicon, as explain --lexicon")
    cli_usage.add_no_lexicon(report)
    report.add_argument("--why", action="store_true",
                        help="under each step, what would have happened had a demander not "
                        "held (the counterfactual sentences of explain --why; on long plans "
                        "the witnesses cost more than the rest of the report)")


def _add_batch_options(batch: argparse.ArgumentParser) -> None:
    batch.add_argument("--out", metavar="DIR",
                       help="the folder for each triple's JSON (and report) and the summary "
                       "(required)")
    batch.add_argument("--jobs", type=_jobs, metavar="N",
                       help="explain N triples at a time (default: the CPUs this process may "
                       "use)")
    batch.add_argument("--resume", action="store_true",
                       help="skip the triples that DIR's summary has a row for already")
    batch.add_argument("--timeout", type=_limit("--timeout", "seconds"), metavar="SECONDS",
                       help="each triple's time limit, as explain --timeout")
    batch.add_argument("--report", action="store_true",
                       help="also write each triple's HTML report, DIR/NAME.html")


def _lazy_width(base: type[argparse.HelpFormatter]) -> type[argparse.HelpFormatter]:
    """`base`, asking the terminal's width only when it writes help. argparse makes a
    formatter for every option it adds, and the first one imports shutil for the width, which
    costs milliseconds of every start-up; the width matters only to format_help."""

    class Formatter(base):  # type: ignore[valid-type,misc]  # a class made at run time
        def __init__(self, prog: str) -> None:
            super().__init__(prog, width=80)  # a stand-in, until format_help

        def format_help(self) -> str:
            import shutil

            # argparse's own defaults (HelpFormatter.__init__ with width=None), set late
            self._width = shutil.get_terminal_size().columns - 2
            self._max_help_position = min(24, max(self._width - 20, 2 * 2))
            return str(super().format_help())

    return Formatter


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


def _jobs(text: str) -> int:
    """An argparse type: a number of worker processes, 1 or more."""
    import argparse

    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number of processes (1, 2, ...)"
                                         ) from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number of processes: at least 1")
    return value


def _epsilon(text: str) -> Decimal:
    """An argparse type: a time of 0 or more, as an exact decimal."""
    import argparse
    from decimal import Decimal, InvalidOperation

    try:
        value = Decimal(text)
    except InvalidOperation:
        raise argparse.ArgumentTypeError(f"'{text}' is not a time of 0 or more") from None
    if not value.is_finite() or value < 0:
        raise argparse.ArgumentTypeError(f"'{text}' is not a finite time of 0 or more")
    return value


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
