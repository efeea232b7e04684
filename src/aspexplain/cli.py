"""The command line: `aspexplain explain|validate|facts (DOMAIN PROBLEM PLAN | FOLDER)`."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import NoReturn

from aspexplain import __version__
from aspexplain.api import explain_task, find_lexicon
from aspexplain.errors import EXIT_BAD_INPUT, EXIT_OK, EXIT_TIMEOUT, AspexplainError
from aspexplain.instance import instance_facts
from aspexplain.progress import ProgressBar
from aspexplain.render import (
    superfluous_warnings,
    to_json,
    to_plan_explainer,
    to_text,
    undecided_text,
)
from aspexplain.sources import DEFAULT_MAX_INPUT_MB, Loaded, folder_triple, load
from aspexplain.validate import validate

EXIT_INTERNAL = 70


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        """One line instead of argparse's usage block."""
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="aspexplain",
        description="Explain a task plan step by step: E-links (enables) and D-links (demands), "
        "computed with counterfactual reasoning in ASP.",
    )
    parser.add_argument("--version", action="version", version=f"aspexplain {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                     parser_class=_Parser)
    limits = argparse.ArgumentParser(add_help=False)
    limits.add_argument("--max-input-mb", type=float, default=DEFAULT_MAX_INPUT_MB, metavar="MB",
                        help=f"refuse input files larger than this (default: "
                        f"{DEFAULT_MAX_INPUT_MB})")
    inputs_help = ("DOMAIN PROBLEM PLAN, or one FOLDER holding domain.pddl, one problem and one "
                   "plan (plan, plan.txt, plan.ipc, sas_plan, sas_plan.N or *.plan). A name that "
                   "exists is a file. Otherwise PLAN may be the plan itself, such as "
                   "'(a x);(b y)', and DOMAIN or PROBLEM the PDDL text.")
    explain = commands.add_parser("explain", help="explain each step of a valid plan",
                                  parents=[limits])
    explain.add_argument("inputs", nargs="+", metavar="INPUT", help=inputs_help)
    explain.add_argument("--format", choices=("text", "json", "plan-explainer"), default="text",
                         help="text (default), json, or the JSON of the paper's plan-explainer")
    explain.add_argument("--links", choices=("ed", "causal"), default="ed",
                         help="word the E- and D-links (default), or the causal links as the "
                         "standard approach reads them, for contrast")
    explain.add_argument("--step", type=int, metavar="N", help="explain only step N (from 0)")
    explain.add_argument("--timeout", type=float, metavar="SECONDS",
                         help="stop deciding demanders after this long; what is left undecided "
                         f"is listed, and the exit code is {EXIT_TIMEOUT}")
    explain.add_argument("--lexicon", metavar="FILE",
                         help="TOML lexicon for the wording (default: lexicon.toml beside the "
                         "domain, if there is one)")
    validate_cmd = commands.add_parser("validate", help="check that a plan is valid",
                                       parents=[limits])
    validate_cmd.add_argument("inputs", nargs="+", metavar="INPUT", help=inputs_help)
    facts = commands.add_parser("facts", help="print the plan as ASP instance facts",
                                parents=[limits])
    facts.add_argument("inputs", nargs="+", metavar="INPUT", help=inputs_help)
    return parser


def _load(inputs: list[str], max_mb: float, parser: argparse.ArgumentParser) -> Loaded:
    if len(inputs) == 1:
        domain, problem, plan = folder_triple(Path(inputs[0]))
        return load(domain, problem, plan, max_mb)
    if len(inputs) == 3:
        # strings, not paths: a name that exists is a file, whatever it holds (`plan (1).txt`)
        return load(inputs[0], inputs[1], inputs[2], max_mb)
    parser.error(f"expected DOMAIN PROBLEM PLAN or FOLDER, given {len(inputs)} inputs")


def _run(arguments: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    loaded = _load(arguments.inputs, arguments.max_input_mb, parser)
    for warning in loaded.warnings:
        print(f"aspexplain: warning: {warning}", file=sys.stderr)
    validate(loaded.task, loaded.plan_name)
    if arguments.command == "validate":
        print("valid")
        return EXIT_OK
    if arguments.command == "facts":
        sys.stdout.write(instance_facts(loaded.task))
        return EXIT_OK
    steps = len(loaded.task.steps)
    if arguments.step is not None and not 0 <= arguments.step < steps:
        parser.error(f"--step {arguments.step}: the plan's steps are 0 to {steps - 1}"
                     if steps else f"--step {arguments.step}: the plan has no steps")
    if arguments.timeout is not None and arguments.timeout <= 0:
        parser.error(f"--timeout {arguments.timeout:g}: give a positive number of seconds")
    lexicon = find_lexicon(loaded, arguments.lexicon)
    with ProgressBar() as progress:
        explanation = explain_task(loaded.task, lexicon=lexicon, timeout=arguments.timeout,
                                   progress=progress, causal_only=arguments.links == "causal")
    for warning in superfluous_warnings(explanation):
        print(f"aspexplain: {warning}", file=sys.stderr)
    entries = (explanation.causal_explanations if arguments.links == "causal"
               else explanation.explanations)
    if arguments.step is not None:
        entries = tuple(e for e in entries if e.step == arguments.step and e.action != "goal")
    if arguments.format == "json":
        output = to_json(explanation, entries)
    elif arguments.format == "plan-explainer":
        output = to_plan_explainer(explanation, entries)
    else:
        output = to_text(entries) + undecided_text(explanation)
    sys.stdout.write(output)
    if not explanation.complete:
        print(f"aspexplain: the time limit of {arguments.timeout:g} s was reached; "
              "what was not decided is listed as undecided", file=sys.stderr)
        return EXIT_TIMEOUT
    return EXIT_OK


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    arguments = parser.parse_args(argv)
    try:
        return _run(arguments, parser)
    except AspexplainError as error:
        print(f"aspexplain: {error}", file=sys.stderr)
        return error.exit_code
    except KeyboardInterrupt:
        return 130
    except Exception as error:
        print(f"aspexplain: internal error ({type(error).__name__}: {error}); please report it",
              file=sys.stderr)
        return EXIT_INTERNAL
