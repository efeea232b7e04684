"""The command line's planning (issue 25): `aspexplain plan DOMAIN PROBLEM` (or FOLDER), the
commands that explain without a plan (`explain`, `report` and `why` given DOMAIN PROBLEM, or a
FOLDER without a plan file), and `aspexplain whynot`.

Kept apart from run.py, which only calls in here, as why.py keeps why's options. Like run.py,
nothing is imported at the top that costs start-up time.
"""

from __future__ import annotations

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    import argparse
    from collections.abc import Callable, Mapping

    from aspexplain.deadline import Deadline
    from aspexplain.planning.planner import Planned
    from aspexplain.task.sources import Loaded, Text

DEFAULT_MAX_STEPS = 100  # as planning/planner.py's, which imports clingo's side: not imported
# the commands that explain a plan, and plan one when none is given
PLANS_FIRST = ("explain", "report", "why")


def _max_steps(text: str) -> int:
    import argparse

    if not text.isdigit():
        raise argparse.ArgumentTypeError(f"'{text}' is not a number of steps (0, 1, ...)")
    return int(text)


def add_options(subparsers: Mapping[str, argparse.ArgumentParser],
                limit: Callable[[str, str], Callable[[str], float]]) -> None:
    """The options of plan and whynot."""
    from aspexplain.cli import usage as cli_usage

    if "plan" in subparsers:  # build_parser builds only the command run, when it can
        plan = subparsers["plan"]
        plan.add_argument("--format", choices=("text", "json", "facts"), default="text",
                          help="the IPC plan file (default), json (the plan, whether it is "
                          "proven shortest or, with action costs, cheapest, the bound), or facts: "
                          "the planning instance that asp/plan.lp reads (the reachable ground "
                          "actions, with their costs)")
        plan.add_argument("--planner", choices=("asp", "fast-downward"), default="asp",
                          help="asp (default): asp/plan.lp; fast-downward: Fast Downward's "
                          "optimal search (seq-opt-lmcut), for problems too large for the ASP "
                          "planner, from the aspexplain[planners] extra (up-fast-downward)")
    if "whynot" in subparsers:
        whynot = subparsers["whynot"]
        whynot.add_argument("--format", choices=("text", "json"), default="text",
                            help="text (default) or json")
        question = whynot.add_mutually_exclusive_group(required=True)
        question.add_argument("--instead", metavar="'(B ARGS)'",
                              help="keep the steps before STEP, do B there, and plan the rest")
        question.add_argument("--without", metavar="'(B ARGS)'",
                              help="the shortest plan (with action costs, the cheapest) that "
                              "never does B")
        question.add_argument("--skip", metavar="STEP",
                              help="the plan without step STEP (a number, or the step's text)")
    for command in (subparsers[name] for name in ("plan", "whynot") if name in subparsers):
        command.add_argument("--max-steps", type=_max_steps,
                             metavar="N", help="plans have at most N steps in all (default: "
                             f"{DEFAULT_MAX_STEPS}); none found within: exit 1, the bound said")
        command.add_argument("--timeout", type=limit("--timeout", "seconds"),
                             metavar="SECONDS", help="stop planning after this long, counted "
                             "from the start (exit 3)")
    if "whynot" in subparsers:
        whynot = subparsers["whynot"]
        whynot.add_argument("--lexicon", metavar="FILE", help="TOML lexicon, as explain --lexicon")
        cli_usage.add_no_lexicon(whynot)


def check_usage(arguments: argparse.Namespace) -> bool:
    """plan's and whynot's input counts (whynot --instead takes STEP last); True for them,
    whose other checks are done, False for the other commands."""
    from aspexplain.cli import usage

    command = arguments.command_parser
    inputs = arguments.inputs
    if arguments.command == "plan":
        if arguments.epsilon is not None:  # never silently ignored
            command.error("--epsilon: plan finds sequential plans only (no durative actions), "
                          "which have no snaps to keep apart")
        if arguments.format == "facts" and arguments.max_steps is not None:
            command.error("--format facts writes the planning instance and does not plan: it "
                          "does not go with --max-steps")
        if arguments.format == "facts" and arguments.planner != "asp":
            command.error("--format facts writes the ASP planner's instance: it does not go "
                          "with --planner fast-downward")
        if arguments.planner == "fast-downward":
            from aspexplain.planning.fast_downward import EXTRA, driver

            if driver() is None:
                command.error(f"--planner fast-downward needs the {EXTRA} extra "
                              f"(up-fast-downward, which ships Fast Downward): pip install "
                              f"'{EXTRA}'")
        if len(inputs) not in (1, 2):
            command.error(f"expected DOMAIN PROBLEM or FOLDER, given {len(inputs)} inputs")
        usage.refuse_blank(arguments, ("FOLDER",) if len(inputs) == 1 else ("DOMAIN", "PROBLEM"))
        if inputs.count(usage.STDIN) > (0 if len(inputs) == 1 else 1):
            command.error("'-' (standard input) can be one of DOMAIN and PROBLEM")
        return True
    if arguments.command != "whynot":
        return False
    if arguments.instead is not None:
        if len(inputs) not in (2, 4):
            command.error("expected DOMAIN PROBLEM PLAN STEP or FOLDER STEP with --instead, "
                          f"given {len(inputs)} arguments")
        arguments.step_text = inputs.pop()
    else:
        arguments.step_text = arguments.skip
    usage.check_usage(arguments)
    return True


def plans_first(arguments: argparse.Namespace) -> bool:
    """Whether this command line gives no plan, so that one is planned first: DOMAIN PROBLEM
    (explain, report; why with its STEP taken), or a FOLDER holding no plan file."""
    from pathlib import Path

    from aspexplain.task.sources import PLAN_NAMES

    if arguments.command not in PLANS_FIRST:
        return False
    inputs = arguments.inputs
    if len(inputs) == 2:
        return True
    if len(inputs) != 1:
        return False
    folder = Path(inputs[0])
    try:
        if not folder.is_dir():
            return False
        return not any((folder / name).is_file() for name in PLAN_NAMES) and not any(
            folder.glob("sas_plan.*")) and not any(p.is_file() for p in folder.glob("*.plan"))
    except OSError:  # a name too long, a folder that cannot be listed: reading it says so
        return False


def _pair(inputs: list[str]) -> tuple[str, str]:
    """DOMAIN and PROBLEM, or those of a FOLDER (its plan, if any, is not read)."""
    from pathlib import Path

    from aspexplain.task.sources import folder_pair

    if len(inputs) == 2:
        return inputs[0], inputs[1]
    domain, problem = folder_pair(Path(inputs[0]))
    return str(domain), str(problem)


def load_without_plan(inputs: list[str], max_mb: float, deadline: Deadline,
                      read_stdin: Callable[[], Text]) -> Loaded:
    """The domain and problem, read with the empty plan."""
    from aspexplain.cli.output import STDIN
    from aspexplain.task.sources import load

    domain, problem = _pair(inputs)
    return load(read_stdin() if domain == STDIN else domain,
                read_stdin() if problem == STDIN else problem, "", max_mb, deadline)


def refuse_temporal(arguments: argparse.Namespace, loaded: Loaded) -> None:
    """plan and whynot plan sequentially only: a temporal domain is refused in one line (exit
    2) before anything else, its plan not even checked; explain, report and why without a plan
    are refused by planned_loaded."""
    if arguments.command not in ("plan", "whynot"):
        return  # and the planning stage is not imported: explain's start-up stays as it was
    from aspexplain.planning.reachable import WHYNOT_SEQUENTIAL
    from aspexplain.planning.reachable import refuse_temporal as refuse

    if arguments.command == "plan":
        refuse(loaded.domain)
    else:
        refuse(loaded.domain, WHYNOT_SEQUENTIAL)


def say_other_metric(loaded: Loaded, say: Callable[[str], None]) -> None:
    """One stderr line when the problem's metric is not the one the planner optimizes: never
    silently planned for something else."""
    if loaded.problem.other_metric:
        say(f"warning: {loaded.problem.other_metric}: only (:metric minimize (total-cost)) is "
            "planned for; this plans for the fewest steps")


def planned(arguments: argparse.Namespace, loaded: Loaded, deadline: Deadline,
            say: Callable[[str], None]) -> Loaded:
    """`loaded` with a shortest plan in place of the empty one, said in one stderr line. A
    temporal domain is refused (planned_loaded), and then --epsilon, before planning: the plan
    found is sequential, with no snaps to keep apart."""
    from aspexplain.api import planned_loaded
    from aspexplain.planning.reachable import GIVE_A_PLAN
    from aspexplain.planning.reachable import refuse_temporal as refuse

    refuse(loaded.domain, GIVE_A_PLAN)
    if arguments.epsilon is not None:
        arguments.command_parser.error("--epsilon: without a plan, one is planned, and the "
                                       "planner's plans are sequential (no durative actions), "
                                       "with no snaps to keep apart")
    from aspexplain.planning.planner import UNPROVEN, shown_cost

    loaded, found = planned_loaded(loaded, deadline=deadline)
    best = "the fewest"
    if found.costed:
        best = (f"cost {shown_cost(found.cost)}, the cheapest" if found.status != UNPROVEN else
                f"cost {shown_cost(found.cost)}, the cheapest of at most {found.max_steps} "
                "steps (not proven optimal)")
    say(f"no plan given: planned one of {len(found.steps)} step(s), {best} (asp/plan.lp), "
        "and explaining it")
    return loaded


def plan(arguments: argparse.Namespace, loaded: Loaded, deadline: Deadline,
         write: Callable[[str], None], say: Callable[[str], None]) -> int:
    """`aspexplain plan`: the plan file, its JSON, or the planning instance; the exit code."""
    from aspexplain.exitcodes import EXIT_OK
    from aspexplain.planning.planner import plan_actions
    from aspexplain.planning.reachable import reachable_actions
    from aspexplain.solve.instance import instance_facts

    refuse_temporal(arguments, loaded)  # Fast Downward's too: it is run for sequential plans
    bound = DEFAULT_MAX_STEPS if arguments.max_steps is None else arguments.max_steps
    if arguments.planner == "fast-downward":
        from aspexplain.planning.fast_downward import plan_fast_downward

        domain, problem = _pair(arguments.inputs)
        return _planned(arguments, loaded, plan_fast_downward(domain, problem, bound, deadline),
                        write, say)
    actions = reachable_actions(loaded.domain, loaded.problem, deadline=deadline)
    if arguments.format == "facts":
        write("% aspexplain plan --format facts: the ground actions reachable from the initial "
              "state, each as a step/2 (read by asp/plan.lp)\n"
              + instance_facts(actions, costs=True))
        return EXIT_OK
    return _planned(arguments, loaded, plan_actions(actions, bound, deadline), write, say)


def _planned(arguments: argparse.Namespace, loaded: Loaded, found: Planned,
             write: Callable[[str], None], say: Callable[[str], None]) -> int:
    """Print what a planner found, checked by the validator first; the exit code."""
    from aspexplain.exitcodes import EXIT_INVALID_PLAN, EXIT_OK, EXIT_TIMEOUT
    from aspexplain.planning.planner import TIMEOUT, UNPROVEN, shown_cost
    from aspexplain.show import jsontext

    if found.has_plan:
        from aspexplain.planning.planner import checked

        # the validator sees it first; the steps are then spelled as the files declare them
        task = checked(loaded.domain, loaded.problem, found.steps)
        found = found._replace(steps=tuple(str(step) for step in task.steps))
        if found.planner == "fast-downward" and loaded.problem.metric:
            from aspexplain.task.model import plan_cost

            # the cost as aspexplain reads it (Fast Downward's comment rounds to integers)
            found = found._replace(total=plan_cost(task.steps))
    if arguments.format == "json":
        write(jsontext.dumps(found.to_json()))
    elif found.has_plan:
        write(found.plan_file())
    ground = f" ({found.actions} ground actions)" if found.planner == "asp" else ""
    cost = f", cost {shown_cost(found.cost)}" if found.costed else ""
    if found.found:
        say(f"a plan of {len(found.steps)} step(s){cost}, "
            + ("the cheapest: no plan costs less" if found.costed
               else "the fewest: no plan is shorter") + ground)
        return EXIT_OK
    if found.status == UNPROVEN:
        say(f"a plan of {len(found.steps)} step(s){cost}, the cheapest of at most "
            f"{found.max_steps} steps; not proven optimal: a longer plan might cost less "
            "(--max-steps raises the bound; with actions that cost 0, no bound proves it)"
            + ground)
        return EXIT_TIMEOUT
    if found.status == TIMEOUT:
        if found.has_plan:
            say(f"the time limit of {arguments.timeout:g} s was reached: the best plan found, "
                f"of {len(found.steps)} step(s){cost}, is not proven optimal")
        else:
            say(f"the time limit of {arguments.timeout:g} s was reached before a plan was "
                "found")
        return EXIT_TIMEOUT
    say(found.why_none())
    return EXIT_INVALID_PLAN


def whynot(arguments: argparse.Namespace, loaded: Loaded, deadline: Deadline,
           write: Callable[[str], None]) -> int:
    """`aspexplain whynot`: the contrastive answer as text or JSON; the exit code."""
    from aspexplain.api import whynot_loaded
    from aspexplain.cli import usage as cli_usage
    from aspexplain.exitcodes import EXIT_OK, EXIT_TIMEOUT
    from aspexplain.planning.planner import TIMEOUT
    from aspexplain.show import jsontext
    from aspexplain.words.why import step_number

    step = (None if arguments.step_text is None
            else step_number(loaded.task, arguments.step_text))
    answer = whynot_loaded(loaded, cli_usage.lexicon(arguments, loaded), step,
                           instead=arguments.instead, without=arguments.without,
                           skip=arguments.skip is not None, max_steps=arguments.max_steps,
                           deadline=deadline)
    write(jsontext.dumps(answer.to_json()) if arguments.format == "json"
          else answer.to_text())
    return EXIT_TIMEOUT if answer.verdict == TIMEOUT else EXIT_OK
