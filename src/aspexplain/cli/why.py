"""The command line's answers to "why this step?": `explain --why` and `--shortest-witness`,
`aspexplain why ... STEP` and `aspexplain minimize` (issue 10).

Kept apart from `cli.py`, which only calls in here, as `cli_words.py` keeps the wording's
options. Like run.py, nothing is imported at the top that costs start-up time.
"""

from __future__ import annotations

import sys

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    import argparse
    from collections.abc import Callable, Mapping, Sequence

    from aspexplain.decide.witness import Witnesses
    from aspexplain.explanation import Explanation, StepExplanation
    from aspexplain.task.sources import Loaded
    from aspexplain.words.lexicon import Lexicon


def add_options(subparsers: Mapping[str, argparse.ArgumentParser],
                limit: Callable[[str, str], Callable[[str], float]], timeout_exit: int) -> None:
    """--why and --shortest-witness for explain; the options of why and minimize."""
    if "explain" in subparsers:  # build_parser builds only the command run, when it can
        explain = subparsers["explain"]
        explain.add_argument("--why", action="store_true",
                             help="give each demander a witness (in JSON: \"witness\" in each "
                             "demander and D-link) and say what would have happened otherwise")
        explain.add_argument("--shortest-witness", action="store_true",
                             help="as --why, with witnesses of the fewest steps (an ASP "
                             "optimisation per demander)")
    if "why" in subparsers:
        why = subparsers["why"]
        why.add_argument("--format", choices=("text", "json"), default="text",
                         help="text (default) or json")
        why.add_argument("--lexicon", metavar="FILE",
                         help="TOML lexicon for the wording (default: lexicon.toml beside the "
                         "domain, if there is one; --no-lexicon: none)")
        from aspexplain.cli import usage as cli_usage

        cli_usage.add_no_lexicon(why)
        why.add_argument("--shortest-witness", action="store_true",
                         help="witnesses of the fewest steps (an ASP optimisation per demander)")
    if "minimize" in subparsers:
        minimize = subparsers["minimize"]
        minimize.add_argument("--format", choices=("text", "json"), default="text",
                              help="the IPC plan file (default), or json: the plan, the minimized "
                              "plan, the kept and removed steps, and whether it is proven shortest")
        minimize.add_argument("--timeout", type=limit("--timeout", "seconds"), metavar="SECONDS",
                              help="stop the optimisation after this long and print the shortest "
                              f"found so far; the exit code is then {timeout_exit}")


def take_step(arguments: argparse.Namespace) -> None:
    """`why`'s last argument is STEP: take it from the inputs, or refuse the count."""
    if arguments.command != "why":
        return
    inputs = arguments.inputs
    if len(inputs) not in (2, 3, 4):
        arguments.command_parser.error("expected DOMAIN PROBLEM PLAN STEP, DOMAIN PROBLEM STEP "
                                       f"or FOLDER STEP, given {len(inputs)} arguments")
    arguments.step_text = inputs.pop()


def _dump(data: object) -> str:
    from aspexplain.show import jsontext

    return jsontext.dumps(data)


def why(arguments: argparse.Namespace, loaded: Loaded, write: Callable[[str], None],
        say: Callable[[str], None]) -> None:
    """`aspexplain why`: everything about one step, as text or JSON."""
    from aspexplain.api import explain_task
    from aspexplain.cli import usage as cli_usage
    from aspexplain.cli.usage import jobs
    from aspexplain.show.render import superfluous_warnings
    from aspexplain.words.why import answer, answer_text, demander_witnesses, step_number

    step = step_number(loaded.task, arguments.step_text)
    lexicon = cli_usage.lexicon(arguments, loaded)
    progress = arguments.progress
    explanation = explain_task(loaded.task, lexicon=lexicon, progress=progress,
                               phase=progress.phase, jobs=jobs(arguments),
                               scheduler=arguments.scheduler)
    for warning in superfluous_warnings(explanation):
        say(warning)
    with progress.phase("witnesses"):
        found = demander_witnesses(loaded.task, explanation, arguments.shortest_witness,
                                   step=step)
    with progress.phase("words"):
        result = answer(explanation, loaded.task, lexicon, step, found)
        text = (_dump(result.to_json()) if arguments.format == "json"
                else answer_text(result, explanation.plan))
    with progress.writing(sys.stdout):
        write(text)


def minimize(arguments: argparse.Namespace, loaded: Loaded, write: Callable[[str], None],
             say: Callable[[str], None]) -> bool:
    """`aspexplain minimize`; False when --timeout stopped it before the proof."""
    from aspexplain.decide.minimize import minimize_task

    minimized = minimize_task(loaded.task, arguments.timeout)
    with arguments.progress.writing(sys.stdout):
        write(_dump(minimized.to_json()) if arguments.format == "json"
              else minimized.plan_file())
    say(minimized.removed_line())
    if not minimized.optimal:
        say(f"the time limit of {arguments.timeout:g} s was reached before the subsequence was "
            "proven shortest")
    return minimized.optimal


def with_why(arguments: argparse.Namespace, loaded: Loaded, explanation: Explanation,
             lexicon: Lexicon) -> tuple[Explanation, Witnesses | None]:
    """With --why or --shortest-witness: the witnesses, and the explanation whose paragraphs
    end with the counterfactual sentences; else the explanation as it is, and None."""
    if not (arguments.why or arguments.shortest_witness):
        return explanation, None
    from aspexplain.words.why import counterfactuals, demander_witnesses, with_counterfactuals

    found = demander_witnesses(loaded.task, explanation, arguments.shortest_witness)
    sentences = counterfactuals(explanation, loaded.task, lexicon, found)
    return with_counterfactuals(explanation, sentences), found


def write_witness_json(explanation: Explanation, entries: Sequence[StepExplanation],
                       summary: StepExplanation | None, loaded: Loaded, found: Witnesses,
                       write: Callable[[str], None]) -> None:
    """`--format json` with a witness in each demander and D-link, handed to `write` in
    pieces as it is made (render.write_json)."""
    from aspexplain.show import jsontext
    from aspexplain.show.render import json_stream
    from aspexplain.words.why import with_witnesses

    jsontext.write(with_witnesses(json_stream(explanation, entries, summary), loaded.task,
                                  found), write)
