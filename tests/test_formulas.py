"""The formulas' compiled tests (task/runs/formulas.py) against a walk over the tree, with
the compiled code shared between trees of one shape, as AdlRuns and TemporalRuns share it."""

from __future__ import annotations

from types import CodeType

from hypothesis import given, settings
from hypothesis import strategies as st

from aspexplain.task.runs.formulas import Tree, compile_tree

BITS = 8


def holds(tree: Tree, bits: int) -> bool:
    """The tree's meaning, walked: an "and" holds when its mask's literals all do and each
    child holds; an "or" when one of its mask's literals does or a child holds."""
    is_and, mask, children = tree
    if is_and:
        return bits & mask == mask and all(holds(child, bits) for child in children)
    return bool(bits & mask) or any(holds(child, bits) for child in children)


def trees(depth: int = 3) -> st.SearchStrategy[Tree]:
    leaf = st.tuples(st.booleans(), st.integers(0, (1 << BITS) - 1), st.just(()))
    if depth == 0:
        return leaf
    return st.one_of(leaf, st.tuples(st.booleans(), st.integers(0, (1 << BITS) - 1),
                                     st.lists(trees(depth - 1), max_size=3).map(tuple)))


def remasked(tree: Tree, masks: st.DataObject) -> Tree:
    """A tree of the same shape, with other masks (none where the tree has none, so that
    the shape stays)."""
    is_and, mask, children = tree
    if mask:
        mask = masks.draw(st.integers(1, (1 << BITS) - 1))
    return is_and, mask, tuple(remasked(child, masks) for child in children)


@settings(max_examples=200, deadline=None)
@given(trees(), st.data())
def test_trees_of_one_shape_share_their_code_and_keep_their_masks(tree: Tree,
                                                                   data: st.DataObject) -> None:
    codes: dict[str, CodeType] = {}
    first = compile_tree(tree, codes)
    other_tree = remasked(tree, data)
    other = compile_tree(other_tree, codes)
    assert len(codes) == 1  # one shape, compiled once
    for bits in range(1 << BITS):
        assert first(bits) == holds(tree, bits)
        assert other(bits) == holds(other_tree, bits)
    assert compile_tree(tree)(0) == holds(tree, 0)  # without a cache too
