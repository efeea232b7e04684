"""ADL formulas compiled to tests of a state's bits (adl.AdlRuns): one Python expression each;
and to tests of many runs at once, over their states held by literal (compile_slices)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from types import CodeType

from aspexplain.task.runs.numbering import ones

# a formula node: (is_and, mask of its literal parts, its node parts)
Tree = tuple[bool, int, tuple["Tree", ...]]
# a formula compiled to a test of a state or set of literals (as bits)
Node = Callable[[int], bool]
# a formula compiled to a test of many runs' states at once: given, per literal, the bits of
# the runs that hold it, and the bits of every run, the bits of the runs where it holds
SliceNode = Callable[[Sequence[int], int], int]
# what compiling costs per node and part of a formula (a forall of 64,000 two-literal ors,
# 260,000 parts: 0.85 s)
SECONDS_PER_COMPILED_PART = 4e-6


def compile_tree(tree: Tree, codes: dict[str, CodeType] | None = None) -> Node:
    """One Python expression for the whole tree: runs test thousands of formulas per
    question, and a walk over the tree costs several times more.

    The expression names the masks (m0, m1, ...) and binds them as globals, so its text
    depends only on the tree's shape. `codes` keeps the code compiled per text: the ground
    formulas of one action have one shape or a few (miconic-fulladl p05: 231 formulas, 5
    shapes), and compiling was most of the cost (0.32 s of 0.49 s there)."""
    masks: dict[str, int] = {}

    def expression(node: Tree) -> str:
        is_and, mask, children = node
        parts = []
        if mask:
            name = f"m{len(masks)}"
            masks[name] = mask
            parts.append(f"b & {name} == {name}" if is_and else f"b & {name}")
        parts += [f"({expression(child)})" for child in children]
        if not parts:
            return "True" if is_and else "False"
        return (" and " if is_and else " or ").join(parts)

    # the text is ours: masks by name, nothing from the input but integers
    code = _code(f"lambda b: bool({expression(tree)})", codes)
    test: Node = eval(code, {"__builtins__": {"bool": bool}, **masks})
    return test


def _code(text: str, codes: dict[str, CodeType] | None) -> CodeType:
    """The text compiled, or its code from `codes`, where it is kept."""
    code = None if codes is None else codes.get(text)
    if code is None:
        code = compile(text, "<formula>", "eval")
        if codes is not None:
            codes[text] = code
    return code


def compile_slices(tree: Tree, codes: dict[str, CodeType] | None = None) -> SliceNode:
    """The tree as one expression over slices: `slices[l]` has bit q set when run q holds
    literal l, and `every` is the bits of all the runs; an "and" is the & of its literals'
    slices and its children, an "or" their |. The literals are bound as globals by name,
    so the text, and the code in `codes`, depends only on the tree's shape and the number
    of literals in each of its masks."""
    literals: dict[str, int] = {}

    def expression(node: Tree) -> str:
        is_and, mask, children = node
        parts = []
        for literal in ones(mask):
            name = f"l{len(literals)}"
            literals[name] = literal
            parts.append(f"s[{name}]")
        parts += [f"({expression(child)})" for child in children]
        if not parts:
            return "every" if is_and else "0"
        return (" & " if is_and else " | ").join(parts)

    # the text is ours: literals by name, nothing from the input but integers
    code = _code(f"lambda s, every: {expression(tree)}", codes)
    test: SliceNode = eval(code, {"__builtins__": {}, **literals})
    return test
