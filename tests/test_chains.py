"""Goal facts served through chains of E-links (chains.py)."""

from pathlib import Path

from aspexplain import api
from aspexplain.words.chains import goal_facts_served

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _served(name: str) -> dict[int, frozenset[str]]:
    folder = EXAMPLES / name
    return goal_facts_served(api.explain(folder / "domain.pddl", folder / "problem.pddl",
                                         folder / "plan"))


def test_coke_serving_does_not_serve_the_refill():
    # the paper's false transitive link (10): serving coke does not achieve coke in the fridge
    assert _served("coke") == {0: {"(served coke)"}, 1: {"(inFridge coke)"}}


def test_door_chain_reaches_through_the_move():
    # opening the door enables the move, which results in being in the lab
    assert _served("door") == {0: {"(inLab)"}, 1: {"(inLab)"}, 2: {"(soundProtected)"}}
