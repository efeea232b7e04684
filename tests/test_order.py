"""asp/lib/order.lp: the last element before a key, small sets searched whole, large ones by
blocks, checked against bisection."""

from __future__ import annotations

import random
from bisect import bisect_left

import clingo
import pytest

from aspexplain.solve.encodings import encoding


def _last_before(sets: dict[str, list[int]], queries: list[tuple[str, int]],
                 length: int) -> dict[tuple[str, int], int | None]:
    program = f"length({length}).\n"
    program += "".join(f"element({s},{k}).\n" for s, keys in sets.items() for k in keys)
    program += "".join(f"query({s},{k}).\n" for s, k in queries)
    control = clingo.Control()
    control.load(str(encoding("lib/order.lp")))
    control.add("base", [], program + "#show last_before/3.\n")
    control.ground([("base", [])])
    found: dict[tuple[str, int], int | None] = {}

    def keep(model: clingo.Model) -> None:
        for symbol in model.symbols(shown=True):
            s, k, p = symbol.arguments
            found[s.name, k.number] = None if p.type == clingo.SymbolType.Infimum else p.number

    control.solve(on_model=keep)
    return found


@pytest.mark.parametrize("seed", range(6))
def test_last_before_equals_bisection(seed: int) -> None:
    generator = random.Random(seed)
    length = generator.choice([10, 300, 1500])
    top = 2 * length + 1
    sizes = {"small": 5, "edge": 64, "large": 65, "huge": min(400, top)}
    sets = {name: sorted(generator.sample(range(top + 1), min(size, top + 1)))
            for name, size in sizes.items()}
    queries = [(name, generator.randint(0, top)) for name in sets for _ in range(60)]
    queries += [(name, keys[0]) for name, keys in sets.items()]  # nothing before the first
    # the first key of every block of order.lp's (64 keys): nothing of its own block is below
    # it, so its answer is the largest element of the blocks before, empty ones among them
    queries += [(name, key) for name in ("large", "huge") for key in range(0, top + 1, 64)]
    queries += [("empty", 3)]
    want = {}
    for name, key in queries:
        keys = sets.get(name, [])
        i = bisect_left(keys, key)
        want[name, key] = keys[i - 1] if i else None
    assert _last_before(sets, queries, length) == want
