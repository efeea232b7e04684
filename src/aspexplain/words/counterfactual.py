"""Counterfactual sentences: what the plan would have needed had a demander not held.

A D-link says that fact e made step t necessary; its witness (src/aspexplain/witness.py) says
what would have happened otherwise. Two templates, beside the paper's six of design.md
section 5, word it, with e' the negation of e:

- empty witness:   "Had e', no further step would have been needed."
- witness W:       "Had e', W would have sufficed."

"Had e'" is made from the lexicon's phrase for e' (the negated phrase of e), a gerund phrase
such as "there being coke in the fridge": "X being Y" becomes "had X already been Y", and
"X not being Y" becomes "had X not been Y". "Already" says that e' would have held from the
start (e came from Init), "still" that it would have held on (a step made e): "Had there
still been coke in the fridge". A phrase without a subject, "being in the lab", is the
robot's: "had the robot already been in the lab"; "that X is Y" reads "had X already been Y",
and "having served coffee" "had the robot already served coffee", "the robot holding the
cup" "had the robot already been holding the cup".
Any other phrase (the default wording from names) reads "had coke in fridge already held".

W names its steps by their gerund phrases ("moving from the office to the lab"), with step
numbers where two of them, or one of them and step t, read alike; a witness of more than
three steps is named by its step numbers ("steps 4-9 and 12").
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from aspexplain.task.model import Fact, Task
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import join_phrases, steps_phrase

NO_STEP = "Had {condition}, no further step would have been needed."
SUFFICED = "Had {condition}, {steps} would have sufficed."
ROBOT = "the robot"  # the subject of a phrase that has none ("being in the lab")
MOST_NAMED = 3  # a longer witness is named by its step numbers

# the subject is tried last (`??`), so that "not being X" is a negation without a subject
_BEING = re.compile(r"(?:(?P<subject>.+?) )??(?P<negative>not )?being (?P<rest>.+)")
_HAVING = re.compile(r"(?:(?P<subject>.+?) )??(?P<negative>not )?having (?P<rest>.+)")
_THAT = re.compile(r"that (?P<subject>.+?) (?:is|are) (?P<negative>not )?(?P<rest>.+)")
# "the robot holding the cup": a subject, then a verb in -ing (six letters or more, so that
# "ring" or "thing" are no verb) and what follows it
_GERUND = re.compile(r"(?P<subject>.+?) (?P<negative>not )?(?P<rest>[a-z]{3,}ing(?: .+)?)")


def condition(phrase: str, from_init: bool) -> str:
    """The counterfactual condition for a fact's phrase, to follow "Had": "there still been
    coke in the fridge"."""
    adverb = "already" if from_init else "still"
    having = _HAVING.fullmatch(phrase)
    if having is not None:  # "having served coffee": "the robot already served coffee"
        subject = having["subject"] or ROBOT
        return f"{subject} {'not' if having['negative'] else adverb} {having['rest']}"
    match = (_BEING.fullmatch(phrase) or _THAT.fullmatch(phrase)
             or _GERUND.fullmatch(phrase))  # "the robot already been holding the cup"
    if match is None:
        if phrase.startswith("not "):
            return f"{phrase} held"
        return f"{phrase} {adverb} held"
    subject = match["subject"] or ROBOT
    if match["negative"]:
        return f"{subject} not been {match['rest']}"
    return f"{subject} {adverb} been {match['rest']}"


def witness_phrase(task: Task, lexicon: Lexicon, step: int, witness: Sequence[int]) -> str:
    """The steps of a witness, for "... would have sufficed"."""
    if len(witness) > MOST_NAMED:
        return steps_phrase(witness)
    wordings = [lexicon.action(task.steps[j]) for j in witness]
    taken = lexicon.action(task.steps[step])
    named = [f"{wording} (step {j})" if wordings.count(wording) > 1 or wording == taken
             else wording for j, wording in zip(witness, wordings, strict=True)]
    return join_phrases(named)


def counterfactual(task: Task, lexicon: Lexicon, fact: Fact, step: int,
                   witness: Sequence[int], from_init: bool) -> str:
    """The sentence for DEMANDER(fact, step) with this witness; `from_init`: Init produced
    the fact (else only earlier steps did)."""
    negated = condition(lexicon.fact(fact.negated()), from_init)
    if witness:
        return SUFFICED.format(condition=negated,
                               steps=witness_phrase(task, lexicon, step, witness))
    return NO_STEP.format(condition=negated)
