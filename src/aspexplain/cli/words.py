"""The command line's options for what is said: `--summary`, `--object`, `--steps`, `--order`,
`--detail`, `--static`, and the `aspexplain lexicon DOMAIN [PROBLEM]` command.

Kept apart from `cli.py`, which only calls in here, so the options of the wording stay in one
place. Like run.py, nothing is imported at the top that costs start-up time.
"""

from __future__ import annotations

from aspexplain.cli.output import STDIN

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    import argparse
    from collections.abc import Callable, Sequence
    from typing import Any, TextIO

    from aspexplain.explanation import Explanation, StepExplanation
    from aspexplain.task.sources import Loaded
    from aspexplain.words.lexicon import Lexicon

COMMAND = "lexicon"  # the command this module adds: it takes no plan, and no --epsilon


def add_word_options(explain: argparse.ArgumentParser,
                     step_number: Callable[[str], int]) -> None:
    """What `explain` says (a summary, or only some sentences) and in which order."""
    import argparse

    def step_range(text: str) -> tuple[int, int]:
        """`A..B`, two step numbers with A <= B (checked against the plan once it is read)."""
        first, dots, last = text.partition("..")
        if not dots:
            raise argparse.ArgumentTypeError(
                f"'{text}' is not a range of steps A..B, such as 0..3")
        start, stop = step_number(first.strip()), step_number(last.strip())
        if start > stop:
            raise argparse.ArgumentTypeError(f"'{text}': the first step is after the last")
        return start, stop

    explain.add_argument("--summary", action="store_true",
                         help="a short account of the whole plan instead of every link: the "
                         "steps that serve each goal fact through E-links, then the repairs "
                         "(D-links); JSON adds it as \"summary\" (in text it is alone, so not "
                         "with --step, --steps, --order, --why or --shortest-witness)")
    explain.add_argument("--object", metavar="NAME", dest="focus_object",
                         help="keep only the sentences whose fact or steps mention object NAME")
    explain.add_argument("--steps", type=step_range, metavar="A..B",
                         help="keep only the paragraphs of steps A to B (from 0); like --step, "
                         "JSON filters only its explanations")
    explain.add_argument("--order", choices=("d-first", "e-first"),  # None: d-first, see cli_usage
                         help="per step, why it is required (D-links) before what it makes "
                         "possible (E-links), as the paper's demonstrator did (default), or "
                         "the other way round")
    explain.add_argument("--detail", choices=("brief", "normal", "full"),  # None: normal
                         help="how much is said: brief, one sentence per step (why it is "
                         "needed, what it leads to); normal (default), one sentence per fact "
                         "and its producers, naming every consumer; full, one sentence per "
                         "fact and consumer, with every fact; the summary is bounded unless "
                         "full")
    explain.add_argument("--static", action="store_true",
                         help="also say the facts no step of the plan can change (types, "
                         "connections), which are otherwise counted in one closing sentence "
                         "(--detail full says them always)")


def add_lexicon_command(commands: argparse._SubParsersAction[Any],
                        epilog: str, max_input: Callable[[str], float],
                        formatter: type[argparse.HelpFormatter]) -> None:
    """`aspexplain lexicon DOMAIN [PROBLEM]`; `epilog` lists its examples and exit codes;
    `formatter` writes its help as the other commands' (cli_parser)."""
    import textwrap

    from aspexplain.pddl.limits import DEFAULT_MAX_INPUT_MB

    sub = commands.add_parser(
        COMMAND, help="print a starter lexicon.toml of the default wording",
        description=textwrap.fill(
            "Print a starter lexicon.toml: the default phrase for every predicate (true and "
            "false) and action of DOMAIN and, with PROBLEM, every object, commented. Loaded "
            "unchanged it words explanations exactly as no lexicon does; edit what reads "
            "badly.", 78),
        epilog=epilog, formatter_class=formatter)
    sub.add_argument("inputs", nargs="+", metavar="INPUT",
                     help="DOMAIN, or DOMAIN PROBLEM (files, or '-' for one on standard input)")
    sub.add_argument("--max-input-mb", type=max_input, default=DEFAULT_MAX_INPUT_MB,
                     metavar="MB",
                     help=f"refuse an input larger than this (default: {DEFAULT_MAX_INPUT_MB})")
    sub.set_defaults(command_parser=sub)


LEXICON_EXAMPLES = ["aspexplain lexicon examples/coke/domain.pddl > lexicon.toml",
                    "aspexplain lexicon domain.pddl problem.pddl"]


def check_usage(arguments: argparse.Namespace) -> bool:
    """Refuse what these options cannot mean together; True when the command is `lexicon`
    (whose inputs are checked here, not as DOMAIN PROBLEM PLAN)."""
    command = arguments.command_parser
    if arguments.command == COMMAND:
        if len(arguments.inputs) > 2:
            command.error(f"expected DOMAIN or DOMAIN PROBLEM, given {len(arguments.inputs)} "
                          "inputs")
        if arguments.inputs.count(STDIN) > 1:
            command.error("at most one of DOMAIN and PROBLEM can be '-' (standard input)")
        return True
    if arguments.command == "explain":
        if arguments.step is not None and arguments.steps:
            command.error("--step N and --steps A..B choose steps both: give one of them")
        if arguments.summary and arguments.links == "causal":
            command.error("--summary is made from E- and D-links, which --links causal does "
                          "not compute")
        if arguments.summary and arguments.format == "plan-explainer":
            command.error("--format plan-explainer has no place for a summary: use --format "
                          "text or json with --summary")
    return False


def check_focus(arguments: argparse.Namespace, loaded: Loaded) -> None:
    """--object names an object of the problem, --steps steps of the plan."""
    if arguments.command != "explain":
        return
    command = arguments.command_parser
    focus = arguments.focus_object
    if focus is not None:
        objects = {**loaded.domain.constants, **loaded.problem.objects}
        if focus.lower() not in objects:
            known = sorted(entry.name.text for entry in objects.values())
            names = ", ".join(known[:10]) + (f" and {len(known) - 10} more"
                                             if len(known) > 10 else "") or "none"
            command.error(f"--object {focus}: the problem has no such object (its objects: "
                          f"{names})")
    steps = len(loaded.task.steps)
    if arguments.steps and arguments.steps[1] >= steps:
        start, stop = arguments.steps
        command.error(f"--steps {start}..{stop}: the plan's steps are 0 to {steps - 1}"
                      if steps else f"--steps {start}..{stop}: the plan has no steps")


def starter(arguments: argparse.Namespace, stdin: TextIO | None) -> tuple[str, list[str]]:
    """The starter lexicon of `aspexplain lexicon`, and the warnings reading the input gave.
    `stdin` is `sys.stdin`, read for an input '-' (None when it was closed)."""
    from aspexplain.errors import InputError, Location
    from aspexplain.pddl.domain import parse_domain, parse_problem
    from aspexplain.task.sources import STDIN_NAME, read_pddl, read_stream
    from aspexplain.words.scaffold import starter_lexicon

    max_mb = arguments.max_input_mb
    if STDIN in arguments.inputs and stdin is None:
        raise InputError("is closed, so '-' has nothing to read", Location(STDIN_NAME))
    texts = [read_stream(stdin.buffer, max_mb) if name == STDIN and stdin is not None
             else read_pddl(name, kind, max_mb)
             for name, kind in zip(arguments.inputs, ("domain", "problem"), strict=False)]
    domain, warnings = parse_domain(texts[0].text, texts[0].name)
    problem = None
    if len(texts) == 2:
        problem, more = parse_problem(texts[1].text, texts[1].name, domain)
        warnings += more
    return starter_lexicon(domain, problem), warnings


def ordered(arguments: argparse.Namespace, explanation: Explanation, loaded: Loaded,
            lexicon: Lexicon) -> Explanation:
    """The explanation with its paragraphs in --order, --detail and --static (before --why
    adds to them); a temporal plan's paragraphs say every fact, so --static is refused."""
    if arguments.links == "causal":
        return explanation
    if loaded.task.temporal and arguments.static:
        arguments.command_parser.error("--static: a temporal plan's paragraphs say every fact "
                                       "(drop the option)")
    if arguments.order == "d-first" and arguments.detail == "normal" and not arguments.static:
        return explanation
    from aspexplain.words.paragraphs import step_explanations

    return explanation._replace(explanations=tuple(
        step_explanations(explanation, loaded.task, lexicon, arguments.order, arguments.detail,
                          arguments.static)))


def chosen_words(arguments: argparse.Namespace, explanation: Explanation, loaded: Loaded,
                 lexicon: Lexicon, entries: Sequence[StepExplanation]
                 ) -> tuple[tuple[StepExplanation, ...], StepExplanation | None]:
    """The paragraphs to print (cut down by --step, --steps and --object) and the
    summary, when --summary asks for it (cut down by --object too)."""
    from aspexplain.words.verbalize import focus_on

    kept = tuple(entries)
    if arguments.step is not None:
        kept = tuple(e for e in kept if e.step == arguments.step and e.action != "goal")
    if arguments.steps:
        start, stop = arguments.steps
        kept = tuple(e for e in kept if start <= e.step <= stop and e.action != "goal")
    if arguments.focus_object is not None:
        kept = focus_on(kept, arguments.focus_object)
    if not arguments.summary:
        return kept, None
    from aspexplain.explanation import StepExplanation
    from aspexplain.words.summary import summarize

    summary = summarize(explanation, loaded.task, lexicon, arguments.detail)
    if arguments.focus_object is not None:  # the summary's sentences are focused alike
        focused = focus_on((summary,), arguments.focus_object)
        summary = focused[0] if focused else StepExplanation(
            summary.step, summary.action,
            f"Nothing in the summary mentions {arguments.focus_object}.")
    return kept, summary
