"""Plans that repeat a step: links grouped per fact and consumer, text linear in the plan.

A fact that n steps re-produce for n consumers has n*n links. They are computed as windows
(asp/link_windows.lp) and worded one sentence per (fact, consumer), so the words stay short.
"""

from __future__ import annotations

import sys
from pathlib import Path

import aspexplain
from aspexplain.task.sources import load
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import explanations, steps_phrase
from conftest import REPO, run_cli

sys.path.insert(0, str(REPO / "benchmarks"))
import families


def toggles(n: int) -> str:
    return families.toggles(n).plan


DOMAIN, PROBLEM = families.toggles(0).domain, families.toggles(0).problem


def _write(folder: Path, n: int) -> Path:
    (folder / "domain.pddl").write_text(DOMAIN)
    (folder / "problem.pddl").write_text(PROBLEM)
    (folder / "plan").write_text(toggles(n))
    return folder


def test_every_producer_is_a_link_but_one_sentence_per_fact_and_consumer() -> None:
    explanation = aspexplain.explain(DOMAIN, PROBLEM, toggles(6))
    # on demands toggle t (t = 1..4: toggle 5 is the last before finish) from each earlier one
    d_on = {(link.producer, link.consumer) for link in explanation.d_links
            if link.fact == "(on)"}
    assert d_on == {(j, t) for t in range(1, 5) for j in range(t)}
    e_on = {link.producer for link in explanation.e_links if link.fact == "(on)"}
    assert e_on == set(range(6))
    # every toggle produces on for finish (overdetermination): one sentence names them all;
    # the default detail says first that toggle 4 is superfluous, in place of its D-links
    assert 4 in explanation.superfluous_steps
    assert explanation.explanations[4].text == (
        "Toggling is not needed: the plan reaches the goal without it. Toggling (steps 0–5) "
        "results in it being on, which enables finishing.")
    task = load(DOMAIN, PROBLEM, toggles(6)).task
    full = explanations(explanation, task, Lexicon(), detail="full")
    assert full[4].text == ("It not being done holds initially and requires toggling. Toggling "
                            "(steps 0–3) results in it being on, which requires toggling (step "
                            "4). Toggling (steps 0–5) results in it being on, which enables "
                            "finishing.")


def test_no_sentence_repeats_within_a_paragraph() -> None:
    for entry in aspexplain.explain(DOMAIN, PROBLEM, toggles(30)).explanations:
        sentences = [s for s in entry.text.split(". ") if s]
        assert len(sentences) == len(set(sentences)), entry.text


def test_text_grows_linearly_with_the_plan(tmp_path: Path) -> None:
    sizes = {}
    for n in (100, 400):
        result = run_cli("explain", str(_write(tmp_path, n)))
        assert result.returncode == 0, result.stderr
        sizes[n] = len(result.stdout)
    assert sizes[400] < 4.5 * sizes[100]  # quadratic text would be 16 times as long


def test_superfluous_warning_compresses_ranges(tmp_path: Path) -> None:
    result = run_cli("explain", str(_write(tmp_path, 50)))
    assert result.stderr == ("aspexplain: warning: 50 superfluous step(s), each left out by some "
                             "valid subsequence of the plan, so their links may not read as "
                             "intended: 0–49 (toggle)\n")


def test_steps_phrase() -> None:
    assert steps_phrase([4]) == "step 4"
    assert steps_phrase([0, 1, 2]) == "steps 0–2"
    assert steps_phrase([0, 1, 2, 3, 5, 7, 8, 9]) == "steps 0–3, 5 and 7–9"


def test_links_lp_for_the_command_line_spells_out_the_same_links() -> None:
    import clingo

    from aspexplain.solve.encodings import encoding
    from aspexplain.solve.instance import fact_term, instance_facts
    from aspexplain.task.sources import load

    loaded = load(DOMAIN, PROBLEM, toggles(5))
    explanation = aspexplain.explain(DOMAIN, PROBLEM, toggles(5))
    instance = instance_facts(loaded.task)
    facts = {str(f): f for s in loaded.task.steps for f in s.effects()}
    facts.update({str(f.negated()): f.negated() for f in facts.values()})
    demanders = "".join(f"demander({fact_term(facts[d.fact])},{d.step}).\n"
                        for d in explanation.demanders)
    control = clingo.Control()
    control.load(str(encoding("links.lp")))
    control.add("base", [], instance + demanders)
    control.ground([("base", [])])
    shown: set[str] = set()
    control.solve(on_model=lambda m: shown.update(str(s) for s in m.symbols(shown=True)))
    goal = len(loaded.task.steps)
    want = set()
    for link in explanation.links:
        fact = facts[link.fact]
        consumer = goal if link.consumer == aspexplain.GOAL else link.consumer
        want.add(f"{link.kind.lower()}_link({link.producer},{fact_term(fact)},{consumer})")
    assert {s for s in shown if not s.startswith("causal")} == want
    assert len(want) > 10
