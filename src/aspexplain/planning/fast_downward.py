"""`aspexplain plan --planner fast-downward`: Fast Downward's optimal search (seq-opt-lmcut),
for problems too large for the ASP planner, from the `aspexplain[planners]` extra
(up-fast-downward, which ships the Fast Downward binary).

The binary's driver is called directly, in a temporary folder: importing unified-planning
costs seconds. Only the package's location is looked up (importlib.util.find_spec), so
nothing of it is imported. The plan it writes (`sas_plan`) is returned as steps, for the
caller to check with the validator as it checks the ASP planner's, with the cost its last line
gives (`; cost = 12 (general cost)`): with `(:metric minimize (total-cost))` Fast Downward's
search is cost-optimal (an action without a cost effect costs 0), else every action costs 1.
With costs, its cheapest plan may be longer than --max-steps while a dearer one is not: then
no plan is returned, and the line says that a plan within the bound may exist.
"""

from __future__ import annotations

import importlib.util
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
from decimal import Decimal
from pathlib import Path

from aspexplain.deadline import Deadline
from aspexplain.errors import InputError, Location, UnsupportedError, UsageError
from aspexplain.planning.planner import FOUND, NO_PLAN, TIMEOUT, Planned

EXTRA = "aspexplain[planners]"
# Fast Downward's exit codes (its driver's documentation): a plan found (0; 1-3: found, then
# out of memory or time), the translator or the search proving that there is none, and no
# plan within the limits (12: an incomplete search ended; 20-24: out of memory or time);
# 30-39 are the input, or a feature the search does not support
_FOUND_CODES = (0, 1, 2, 3)
_UNSOLVABLE_CODES = (10, 11)
_TIMEOUT_CODES = (12, 20, 21, 22, 23, 24)
# the last line of Fast Downward's plan file (its driver's plan_manager.py reads it so)
_COST_LINE = re.compile(r"^; cost = (\d+) \((unit cost|general cost)\)$", re.MULTILINE)


def driver() -> Path | None:
    """fast-downward.py of an installed up-fast-downward, if there is one."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or spec.origin is None:
        return None
    found = Path(spec.origin).parent / "downward" / "fast-downward.py"
    return found if found.is_file() else None


def plan_fast_downward(domain: str, problem: str, max_steps: int,
                       deadline: Deadline | None = None) -> Planned:
    """Fast Downward's optimal plan (seq-opt-lmcut) for the files `domain` and `problem`; a
    plan longer than `max_steps` is NO_PLAN within the bound, as for the ASP planner."""
    deadline = deadline or Deadline(None)
    script = driver()
    if script is None:
        raise UsageError(f"--planner fast-downward needs the {EXTRA} extra (up-fast-downward, "
                         f"which ships Fast Downward): pip install '{EXTRA}'")
    for name in (domain, problem):
        if not os.path.isfile(name):
            raise InputError("is not a file: --planner fast-downward reads DOMAIN and PROBLEM "
                             "from files", Location(name))
    left = deadline.left()
    if left is not None and left <= 0:
        return Planned((), TIMEOUT, max_steps, planner="fast-downward")
    with tempfile.TemporaryDirectory(prefix="aspexplain-fd-") as folder:
        # the driver runs the search binary as its child: a limit of its own stops both, and
        # the whole process group is killed should it not stop
        limit = [] if left is None else ["--overall-time-limit", f"{max(1, math.ceil(left))}s"]
        command = [sys.executable, str(script), *limit, "--alias", "seq-opt-lmcut",
                   os.path.abspath(domain), os.path.abspath(problem)]
        process = subprocess.Popen(command, cwd=folder, stdout=subprocess.PIPE,
                                   stderr=subprocess.PIPE, text=True, start_new_session=True)
        try:
            stdout, stderr = process.communicate(timeout=None if left is None else left + 5)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate()
            return Planned((), TIMEOUT, max_steps, planner="fast-downward")
        except BaseException:  # Ctrl-C: the search must not go on without us
            os.killpg(process.pid, signal.SIGKILL)
            raise
        result = subprocess.CompletedProcess(command, process.returncode, stdout, stderr)
        plan = Path(folder) / "sas_plan"
        if result.returncode in _FOUND_CODES and plan.is_file():
            text = plan.read_text()
            steps = tuple(line.strip() for line in text.splitlines()
                          if line.strip().startswith("("))
            cost = _COST_LINE.search(text)
            general = cost is not None and cost.group(2) == "general cost"
            total = Decimal(cost.group(1)) if general and cost is not None else None
            if len(steps) > max_steps:
                beyond = (f"Fast Downward's cheapest plan has {len(steps)} steps, more than "
                          f"{max_steps}; a dearer plan of at most {max_steps} steps may exist "
                          "(--planner asp finds the cheapest within the bound)")
                return Planned((), NO_PLAN, max_steps, planner="fast-downward",
                               beyond=beyond if general else "")
            return Planned(steps, FOUND, max_steps, planner="fast-downward", total=total,
                           unit=not general)
        if result.returncode in _UNSOLVABLE_CODES:
            return Planned((), NO_PLAN, max_steps, planner="fast-downward",
                           proof="Fast Downward's search proved that none reaches the goal")
        if result.returncode in _TIMEOUT_CODES:
            return Planned((), TIMEOUT, max_steps, planner="fast-downward")
        last = (result.stderr.strip() or result.stdout.strip()).splitlines()[-1:] or [""]
        if 30 <= result.returncode < 40:  # the input or a feature its search refuses
            raise UnsupportedError(f"Fast Downward (seq-opt-lmcut) refuses this task: "
                                   f"{last[0].strip()} (exit {result.returncode}); --planner asp "
                                   "plans it", Location(problem))
        raise RuntimeError(f"Fast Downward ended with exit code {result.returncode}: {last[0]}")
