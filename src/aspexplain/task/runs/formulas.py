"""ADL formulas compiled to tests of a state's bits (adl.AdlRuns): one Python expression each."""

from __future__ import annotations

from collections.abc import Callable

# a formula node: (is_and, mask of its literal parts, its node parts)
Tree = tuple[bool, int, tuple["Tree", ...]]
# a formula compiled to a test of a state or set of literals (as bits)
Node = Callable[[int], bool]
# what compiling costs per node and part of a formula (a forall of 64,000 two-literal ors,
# 260,000 parts: 0.85 s)
SECONDS_PER_COMPILED_PART = 4e-6


def compile_tree(tree: Tree) -> Node:
    """One Python expression for the whole tree: runs test thousands of formulas per
    question, and a walk over the tree costs several times more."""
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
    test: Node = eval(f"lambda b: bool({expression(tree)})",
                       {"__builtins__": {"bool": bool}, **masks})
    return test
