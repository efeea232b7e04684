"""The package's layers, held by a test rather than by memory.

Each module belongs to a stage, and a stage imports only from the stages below it:

    cli -> interop -> api -> show -> words -> planning -> decide -> solve -> task -> pddl -> foundation

(the foundation: errors, exitcodes, deadline, explanation and version, which every stage may
use; the package's own __init__ and __main__ stand above all). Every import counts, those
inside functions and under TYPE_CHECKING too. The test fails on an import that runs upward, on any
import cycle between modules, and on a module that takes a `_private` name of another module
(`from m import _x`, or `m._x` of a module it imported).
"""

from __future__ import annotations

import ast
import shutil
from dataclasses import dataclass
from pathlib import Path

import pytest

from conftest import REPO

PACKAGE = REPO / "src" / "aspexplain"
# planning (the planner and the contrast questions) grounds tasks and solves them, as decide
# does, and is worded by words: it sits between the two
# interop (unified-planning) calls the API and is called by no stage: it sits above it
STAGES = ("foundation", "pddl", "task", "solve", "decide", "planning", "words", "show", "api",
          "interop", "cli", "root")
FOUNDATION = {"errors", "exitcodes", "deadline", "explanation", "version"}


def stage_of(module: str) -> str:
    """The stage of a module given by its dotted name (aspexplain.task.runs.adl)."""
    parts = module.split(".")[1:]
    if not parts or parts[0] in ("__init__", "__main__"):
        return "root"
    if parts[0] in FOUNDATION:
        return "foundation"
    if parts[0] not in STAGES:
        raise AssertionError(f"{module}: in no stage (add it to test_layers.STAGES)")
    return parts[0]


@dataclass(frozen=True)
class Import:
    source: str  # the importing module, dotted
    target: str  # the imported module, dotted
    line: int
    private: str | None  # the _private name taken from the target, if any


def modules(root: Path) -> dict[str, Path]:
    """Every module of the package under `root`, by dotted name (a package by its __init__)."""
    found = {}
    for path in sorted(root.rglob("*.py")):
        parts = list(path.relative_to(root.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        found[".".join(parts)] = path
    return found


def imports(root: Path) -> list[Import]:
    """Every import of the package's own modules, with the private names each takes."""
    known = modules(root)
    found: list[Import] = []
    for name, path in known.items():
        tree = ast.parse(path.read_text(), str(path))
        aliases: dict[str, str] = {}  # a local name bound to one of the package's modules
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.startswith("aspexplain"):
                        found.append(Import(name, alias.name, node.lineno, None))
                        if alias.asname:
                            aliases[alias.asname] = alias.name
            elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("aspexplain"):
                assert node.level == 0, f"{path}:{node.lineno}: a relative import"
                for alias in node.names:
                    dotted = f"{node.module}.{alias.name}"
                    if dotted in known:  # `from aspexplain.solve import solver`: a module
                        found.append(Import(name, dotted, node.lineno, None))
                        aliases[alias.asname or alias.name] = dotted
                    else:
                        private = alias.name if _private(alias.name) else None
                        found.append(Import(name, node.module, node.lineno, private))
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in aliases and _private(node.attr)):
                found.append(Import(name, aliases[node.value.id], node.lineno, node.attr))
    return found


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def violations(root: Path) -> list[str]:
    """What breaks the layers in the package at `root`, one line each (none: it holds)."""
    found = imports(root)
    rank = {stage: i for i, stage in enumerate(STAGES)}
    wrong = []
    for edge in found:
        if edge.source == edge.target:
            continue
        up, down = stage_of(edge.source), stage_of(edge.target)
        if rank[down] > rank[up]:
            wrong.append(f"{edge.source}:{edge.line}: {up} imports {edge.target} of {down}, "
                         "a stage above it")
        if edge.private and not edge.target.startswith(edge.source + "."):
            wrong.append(f"{edge.source}:{edge.line}: takes {edge.private}, private to "
                         f"{edge.target}")
    graph: dict[str, set[str]] = {}
    for edge in found:
        if edge.source != edge.target:
            graph.setdefault(edge.source, set()).add(edge.target)
    wrong += [f"an import cycle among {', '.join(part)}" for part in _cycles(graph)]
    return wrong


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The modules of each strongly connected part of more than one module (Tarjan's): each
    imports each, through the others."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    parts: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for other in sorted(graph.get(node, ())):
            if other not in index:
                visit(other)
                low[node] = min(low[node], low[other])
            elif other in on_stack:
                low[node] = min(low[node], index[other])
        if low[node] == index[node]:
            part = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                part.append(member)
                if member == node:
                    break
            if len(part) > 1:
                parts.append(sorted(part))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return parts


def test_the_package_keeps_its_layers() -> None:
    assert violations(PACKAGE) == []


def test_every_module_is_in_a_stage() -> None:
    for module in modules(PACKAGE):
        stage_of(module)


@pytest.fixture
def copy(tmp_path: Path) -> Path:
    """A copy of the package, to break."""
    root = tmp_path / "aspexplain"
    shutil.copytree(PACKAGE, root, ignore=shutil.ignore_patterns("__pycache__", "templates"))
    return root


def _append(path: Path, line: str) -> None:
    path.write_text(path.read_text() + line + "\n")


def test_an_import_that_runs_upward_fails(copy: Path) -> None:
    _append(copy / "pddl" / "sexpr.py", "from aspexplain.api import explain")
    assert any("aspexplain.pddl.sexpr" in v and "pddl imports aspexplain.api of api" in v
               for v in violations(copy))


def test_an_import_cycle_fails(copy: Path) -> None:
    _append(copy / "decide" / "decided.py", "from aspexplain.decide.demanders import decide_all")
    assert any(v.startswith("an import cycle among") and "aspexplain.decide.decided" in v
               for v in violations(copy))


def test_a_private_name_of_another_module_fails(copy: Path) -> None:
    _append(copy / "decide" / "reuse.py", "from aspexplain.solve.solver import _chunks")
    _append(copy / "words" / "why.py", "from aspexplain.solve import solver\nsolver._control")
    found = violations(copy)
    assert any("reuse" in v and "takes _chunks" in v for v in found)
    assert any("words.why" in v and "takes _control" in v for v in found)
