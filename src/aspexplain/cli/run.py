"""The command line: `aspexplain explain|validate|facts|report|minimize (DOMAIN PROBLEM PLAN |
FOLDER)`, `aspexplain why (DOMAIN PROBLEM PLAN | FOLDER) STEP` (the options of why, minimize
and explain --why: why.py), and `aspexplain lexicon DOMAIN [PROBLEM]` (its options and those
of the wording: words.py). The parser, its help and exit codes: parser.py; the usage refused
before anything is read: usage.py.

Start-up is guarded: at the top this module imports only what costs nothing, and `main`
installs its Ctrl-C handling before it imports argparse, clingo and the rest, so an interrupt
at any moment ends with one line and exit 130, not a traceback. The options are checked as
argparse parses them, before any input is read. Output is flushed inside `main`, so a full
disk or a closed pipe is seen there too.
"""

from __future__ import annotations

import sys

from aspexplain.cli import usage
from aspexplain.cli.output import STDIN, OutputError, write
from aspexplain.cli.parser import build_parser
from aspexplain.exitcodes import (
    EXIT_BAD_INPUT,
    EXIT_BROKEN_PIPE,
    EXIT_INTERNAL,
    EXIT_INTERRUPTED,
    EXIT_IO,
    EXIT_OK,
    EXIT_TIMEOUT,
)

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    import argparse
    from collections.abc import Sequence
    from typing import Any

    from aspexplain.deadline import Deadline
    from aspexplain.decide.witness import Witnesses
    from aspexplain.explanation import Explanation, StepExplanation
    from aspexplain.show.progress import Progress
    from aspexplain.task.sources import Loaded
    from aspexplain.words.lexicon import Lexicon

__all__ = ["EXIT_INTERNAL", "build_parser", "main"]


def _check_usage(arguments: argparse.Namespace) -> None:
    """Refuse what the options cannot mean together, before any input is read: the wording
    commands' and `why`'s own checks first, then those of every command that reads a plan."""
    from aspexplain.cli import plan as cli_plan
    from aspexplain.cli import why as cli_why
    from aspexplain.cli import words as cli_words

    if cli_plan.check_usage(arguments):
        return
    if cli_words.check_usage(arguments):
        usage.refuse_blank(arguments, ("DOMAIN", "PROBLEM"))
        return
    usage.scheduler(arguments)
    if arguments.command == "batch":
        from aspexplain.cli import batch

        batch.check_usage(arguments)
        return
    cli_why.take_step(arguments)
    usage.check_usage(arguments)


def _load(inputs: list[str], max_mb: float, deadline: Deadline, progress: Progress) -> Loaded:
    from pathlib import Path

    from aspexplain.errors import InputError, Location
    from aspexplain.task.sources import STDIN_NAME, folder_triple, load, read_stream

    if len(inputs) == 1:
        return load(*folder_triple(Path(inputs[0])), max_mb, deadline, progress.phase)
    if STDIN in inputs and sys.stdin is None:  # started with standard input closed (<&-)
        raise InputError("is closed, so '-' has nothing to read", Location(STDIN_NAME))
    domain, problem, plan = [read_stream(sys.stdin.buffer, max_mb) if name == STDIN else name
                             for name in inputs]
    return load(domain, problem, plan, max_mb, deadline, progress.phase)


def _run(arguments: argparse.Namespace) -> int:
    """Run the command with the run's progress line (drawn only on a terminal), which the
    commands find in `arguments.progress`."""
    from aspexplain.show.progress import Progress

    with Progress() as progress:
        arguments.progress = progress
        return _run_command(arguments, progress)


def _run_command(arguments: argparse.Namespace, progress: Progress) -> int:
    from aspexplain.cli import words as cli_words
    from aspexplain.deadline import Deadline
    from aspexplain.task.validate import validate

    # --timeout counts from here, before any input is read: grounding polls it too
    deadline = Deadline(getattr(arguments, "timeout", None))
    command = arguments.command_parser
    if arguments.command == cli_words.COMMAND:
        lexicon, warnings = cli_words.starter(arguments, sys.stdin)
        for warning in warnings:
            _say(f"warning: {warning}")
        write(lexicon)
        return EXIT_OK
    if arguments.command == "batch":
        from aspexplain.cli import batch
        from aspexplain.cli.usage import jobs

        return batch.run(arguments, write, jobs(arguments))
    from aspexplain.cli import plan as cli_plan

    if arguments.command == "plan" or cli_plan.plans_first(arguments):
        from aspexplain.task.sources import read_stream

        loaded = cli_plan.load_without_plan(
            arguments.inputs, arguments.max_input_mb, deadline,
            lambda: read_stream(sys.stdin.buffer, arguments.max_input_mb))
        for warning in loaded.warnings:
            _say(f"warning: {warning}")
        cli_plan.say_other_metric(loaded, _say)
        if arguments.command == "plan":
            return cli_plan.plan(arguments, loaded, deadline, write, _say)
        loaded = cli_plan.planned(arguments, loaded, deadline, _say)
    else:
        loaded = _load(arguments.inputs, arguments.max_input_mb, deadline, progress)
        for warning in loaded.warnings:
            _say(f"warning: {warning}")
        cli_plan.refuse_temporal(arguments, loaded)
        if arguments.command == "whynot":
            cli_plan.say_other_metric(loaded, _say)
    steps = len(loaded.task.steps)
    if getattr(arguments, "step", None) is not None and arguments.step >= steps:
        command.error(f"--step {arguments.step}: the plan's steps are 0 to {steps - 1}"
                      if steps else f"--step {arguments.step}: the plan has no steps")
    cli_words.check_focus(arguments, loaded)
    if arguments.epsilon is not None and not loaded.task.temporal:
        # never silently ignored: a sequential plan has no snaps to keep apart
        command.error("--epsilon: the plan is sequential (no durative actions), so it has no "
                      "snaps to keep apart")
    if loaded.task.temporal and getattr(arguments, "format", None) == "plan-explainer":
        from aspexplain.errors import UsageError

        raise UsageError("--format plan-explainer: that format has no time, so it cannot hold "
                         "a temporal plan's links between snaps; use --format json")
    with progress.phase("validating"):
        if arguments.epsilon is None:
            validate(loaded.task, loaded.plan_name)
        else:
            validate(loaded.task, loaded.plan_name, arguments.epsilon)
    if arguments.command == "validate":
        write("valid\n")
        return EXIT_OK
    if arguments.command == "facts":
        from aspexplain.solve.instance import instance_facts

        write(instance_facts(loaded.task))
        return EXIT_OK
    if arguments.command == "whynot":
        return cli_plan.whynot(arguments, loaded, deadline, write)
    if arguments.command == "why":
        from aspexplain.cli import why as cli_why

        cli_why.why(arguments, loaded, write, _say)
        return EXIT_OK
    if arguments.command == "minimize":
        from aspexplain.cli import why as cli_why

        with progress.phase("minimizing"):
            optimal = cli_why.minimize(arguments, loaded, write, _say)
        return EXIT_OK if optimal else EXIT_TIMEOUT
    if arguments.command == "report":
        return _report(arguments, loaded, deadline)
    return _explain(arguments, loaded, deadline)


def _explain(arguments: argparse.Namespace, loaded: Loaded, deadline: Deadline) -> int:
    from aspexplain.api import explain_task
    from aspexplain.cli import usage as cli_usage
    from aspexplain.cli.usage import jobs
    from aspexplain.cli.words import chosen_words
    from aspexplain.show.render import superfluous_warnings

    lexicon = cli_usage.lexicon(arguments, loaded)
    progress = arguments.progress
    explanation = explain_task(loaded.task, lexicon=lexicon, timeout=arguments.timeout,
                               progress=progress, causal_only=arguments.links == "causal",
                               causal_words=arguments.links == "causal", deadline=deadline,
                               phase=progress.phase, jobs=jobs(arguments),
                               scheduler=arguments.scheduler)
    for warning in superfluous_warnings(explanation):
        _say(warning)
    from aspexplain.cli import why as cli_why
    from aspexplain.cli import words as cli_words

    with progress.phase("words"):
        explanation = cli_words.ordered(arguments, explanation, loaded, lexicon)
    with progress.phase("witnesses" if arguments.why or arguments.shortest_witness else "words"):
        explanation, found = cli_why.with_why(arguments, loaded, explanation, lexicon)
    with progress.phase("words"):
        entries = (explanation.causal_explanations if arguments.links == "causal"
                   else explanation.explanations)
        entries, summary = chosen_words(arguments, explanation, loaded, lexicon, entries)
    with progress.writing(sys.stdout):
        _write_explanation(arguments, explanation, entries, summary, loaded, lexicon, found)
    if not explanation.complete:
        _say(f"the time limit of {arguments.timeout:g} s was reached; what was not decided "
             "is listed as undecided")
        return EXIT_TIMEOUT
    return EXIT_OK


def _write_explanation(arguments: argparse.Namespace, explanation: Explanation,
                       entries: Sequence[StepExplanation], summary: StepExplanation | None,
                       loaded: Loaded, lexicon: Lexicon, found: Witnesses | None) -> None:
    """The explanation in the chosen format, written as it is made."""
    from aspexplain.cli import why as cli_why
    from aspexplain.show.render import to_text, undecided_text, write_json, write_plan_explainer

    output = ""  # JSON is written as it is made: its links can be quadratic in the plan
    if arguments.format == "json" and found is not None:
        cli_why.write_witness_json(explanation, entries, summary, loaded, found, write)
    elif arguments.format == "json":
        write_json(explanation, entries, summary, write)
    elif arguments.format == "plan-explainer":
        write_plan_explainer(explanation, entries, write)
    elif arguments.format == "dot":
        from aspexplain.show.dot import to_dot
        from aspexplain.show.pictures import fact_phrases

        output = to_dot(explanation, fact_phrases(loaded.task, lexicon),
                        causal=arguments.links == "causal")
    elif summary is not None:
        output = to_text([summary]) + undecided_text(explanation)
    else:
        output = to_text(entries) + undecided_text(explanation)
    write(output)


def _report(arguments: argparse.Namespace, loaded: Loaded, deadline: Deadline) -> int:
    """The HTML report, to standard output or to the file of -o."""
    from pathlib import Path

    from aspexplain.api import explain_task
    from aspexplain.cli import usage as cli_usage
    from aspexplain.cli.usage import jobs
    from aspexplain.show.pictures import fact_phrases
    from aspexplain.show.render import superfluous_warnings
    from aspexplain.show.report import ReportExtras, to_html
    from aspexplain.words.summary import summarize

    lexicon = cli_usage.lexicon(arguments, loaded)
    progress = arguments.progress
    explanation = explain_task(loaded.task, lexicon=lexicon, timeout=arguments.timeout,
                               progress=progress, deadline=deadline, phase=progress.phase,
                               jobs=jobs(arguments), scheduler=arguments.scheduler)
    for warning in superfluous_warnings(explanation):
        _say(warning)
    title = f"{loaded.domain.name} \N{EM DASH} {loaded.problem.name} ({loaded.plan_name})"
    notes: dict[int, list[str]] = {}
    if arguments.why:
        from aspexplain.words.why import counterfactuals, demander_witnesses

        with progress.phase("witnesses"):
            found = demander_witnesses(loaded.task, explanation)
            notes = {step: [sentence.text for sentence in sentences] for step, sentences in
                     counterfactuals(explanation, loaded.task, lexicon, found).items()}
    with progress.phase("words"):
        extras = ReportExtras(summary=summarize(explanation, loaded.task, lexicon).text,
                              step_notes=notes)
    with progress.writing(sys.stdout if arguments.output == STDIN else None):
        page = to_html(explanation, fact_phrases(loaded.task, lexicon), title, extras)
        if arguments.output == STDIN:
            write(page)
        else:
            try:
                Path(arguments.output).write_text(page, encoding="utf-8")
            except OSError as error:
                raise OutputError(f"{arguments.output}: {error.strerror or error}",
                                  error) from None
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

    from aspexplain.errors import brief

    line = f"aspexplain: {brief(message)}\n"
    if sys.stderr is None:  # started with stderr closed (2>&-)
        return
    progress = sys.modules.get("aspexplain.show.progress")  # not imported for this alone
    if progress is not None:
        progress.clear_line()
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
                write("")
            argv = sys.argv[1:] if argv is None else list(argv)
            arguments = build_parser(argv).parse_args(argv)
            _check_usage(arguments)
        except SystemExit as stop:  # --help, --version, or a usage error already printed
            write("")  # --help's text is still buffered: flush it here
            return stop.code if isinstance(stop.code, int) else EXIT_BAD_INPUT
        return _run(arguments)
    except SystemExit as stop:  # a usage error found once the input was read (--step)
        return stop.code if isinstance(stop.code, int) else EXIT_BAD_INPUT
    except AspexplainError as error:
        _say(str(error))
        return error.exit_code
    except OutputError as error:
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
        if _wraps_an_interrupt(error):
            raise KeyboardInterrupt from None
        _say(f"internal error ({type(error).__name__}: {error}); please report it")
        return EXIT_INTERNAL


def _wraps_an_interrupt(error: BaseException) -> bool:
    """Whether `error` was caused by a Ctrl-C. Python 3.11 turns an exception raised while a
    class is made into a RuntimeError caused by it ("Error calling __set_name__"), and an
    Enum's members are made so: a Ctrl-C while an import defines an Enum (clingo's, the signal
    module's) arrives as that RuntimeError, and was reported as an internal error (exit 70)."""
    seen: set[int] = set()
    cause: BaseException | None = error
    while cause is not None and id(cause) not in seen:
        if isinstance(cause, KeyboardInterrupt):
            return True
        seen.add(id(cause))
        cause = cause.__cause__
    return False


def on_interrupt(signum: int, frame: object) -> None:
    """The first Ctrl-C stops the run; any more while it stops are ignored, so the
    one-line message and exit 130 cannot be cut short by a second traceback."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # solver.interrupt is there once clingo is (and solver.py is not half imported)
    interrupt = getattr(sys.modules.get("aspexplain.solve.solver"), "interrupt", None)
    if interrupt is not None and interrupt():
        return  # clingo cannot take an exception now: the solve stops and raises it
    raise KeyboardInterrupt


def on_unraisable(unraisable: object) -> None:
    """sys.unraisablehook for the program: a Ctrl-C that lands in code Python cannot raise
    from (an import lock's weakref callback, a __del__) would be printed as "Exception
    ignored" with a traceback, and the run would go on. End it as on_interrupt meant to."""
    import os

    if isinstance(getattr(unraisable, "exc_value", None), KeyboardInterrupt):
        _say("interrupted")
        os._exit(EXIT_INTERRUPTED)
    sys.__unraisablehook__(unraisable)  # type: ignore[arg-type]


def _end(code: int) -> int:
    """End the program now, with `code`. Python's own exit frees every object one at a time
    and unloads clingo: 9 ms of `explain examples/coke`'s 65, 50 ms after visitall p06, more
    after a large plan. The output is flushed and the atexit functions run first, so nothing
    is lost. Under a tracer or a profiler (coverage, cProfile), which report as Python exits,
    the program exits as usual: `code` is returned."""
    if sys.gettrace() is not None or sys.getprofile() is not None:
        return code
    import atexit
    import contextlib
    import os

    for stream in (sys.stdout, sys.stderr):
        if stream is not None:  # started with it closed
            with contextlib.suppress(OSError, ValueError):  # its reader went away: said before
                stream.flush()
    atexit._run_exitfuncs()
    os._exit(code)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return its exit code.

    With `argv` None this is the program itself (the console script, `python -m aspexplain`):
    Ctrl-C stays handled until the process ends. With `argv` given (a caller in the same
    process), the caller's SIGINT handler is put back on return.
    """
    signals: Any = None  # the signal module, once imported
    previous: Any = None
    try:
        import signal

        signals = signal
        if argv is None:  # the program itself: an in-process caller keeps its own hook
            sys.unraisablehook = on_unraisable
        previous = signal.signal(signal.SIGINT, on_interrupt)
        code = _commands(argv)
        if argv is None:
            signal.signal(signal.SIGINT, signal.SIG_IGN)  # the run is over: exit with its code
            return _end(code)
        return code
    except KeyboardInterrupt:
        if signals is not None:
            signals.signal(signals.SIGINT, signals.SIG_IGN)
        _say("interrupted")
        return EXIT_INTERRUPTED
    finally:
        if argv is not None and signals is not None and previous is not None:
            signals.signal(signals.SIGINT, previous)
