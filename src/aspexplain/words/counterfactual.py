"""Counterfactual sentences: what the plan would have needed had a demander not held.

A D-link says that fact e made step t necessary; its witness (src/aspexplain/witness.py) says
what would have happened otherwise. Two templates, beside the paper's six of design.md
section 5, word it, with e' the negation of e:

- empty witness:   "Had e', no further step would have been needed."
- witness W:       "Had e', W would have sufficed."
- in a temporal plan, with steps R running when t starts: "Had e', finishing R (and W)
  would have sufficed."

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
numbers where two of them, or one of them and step t, read alike; of a witness of more than
three steps, the first three are named and the others counted ("and 5 more steps"). A phrase
without a subject from the default wording ("carrying ball2 right", "has block") is the
robot's, and "X having image Y" reads "had X already had image Y". Facts that no step can
change get no counterfactual (why.py): nothing in the plan could have made them otherwise.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from aspexplain.task.model import Fact, Task
from aspexplain.task.timeline import Timeline
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import counted, join_phrases

NO_STEP = "Had {condition}, no further step would have been needed."
SUFFICED = "Had {condition}, {steps} would have sufficed."
# a temporal plan (design-temporal.md): the steps running when the step starts always end
RUNNING = "Had {condition}, finishing {running} would have sufficed."
RUNNING_AND = "Had {condition}, finishing {running} and {steps} would have sufficed."
ROBOT = "the robot"  # the subject of a phrase that has none ("being in the lab")
MOST_NAMED = 3  # the steps of a witness named; the others are counted

# the subject is tried last (`??`), so that "not being X" is a negation without a subject
_BEING = re.compile(r"(?:(?P<subject>.+?) )??(?P<negative>not )?being (?P<rest>.+)")
_HAVING = re.compile(r"(?:(?P<subject>.+?) )??(?P<negative>not )?having (?P<rest>.+)")
_THAT = re.compile(r"that (?P<subject>.+?) (?:is|are) (?P<negative>not )?(?P<rest>.+)")
# "the robot holding the cup": a subject, then a verb in -ing (six letters or more, so that
# "ring" or "thing" are no verb) and what follows it
_GERUND = re.compile(r"(?P<subject>.+?) (?P<negative>not )?(?P<rest>[a-z]{3,}ing(?: .+)?)")
# the default wording's phrases without a subject, the robot's: "carrying ball2 right", "not
# lifting hoist0 crate1", "has block" (a predicate named has-block)
_GERUND_ONLY = re.compile(r"(?P<negative>not )?(?P<rest>[a-z]{3,}ing(?: .+)?)")
_HAS = re.compile(r"(?P<negative>not )?has (?P<rest>.+)")
# "having served coffee" keeps its participle; "having image x" needs "had" before its noun
_PARTICIPLE = re.compile(r"[a-z]+(?:ed|en|wn)|been|done|made|set|put|got|held|left|sent|"
                         r"kept|found|built|brought|bought|caught|taught|thought|met|lost|won")


def _had(subject: str, negative: bool, adverb: str, rest: str) -> str:
    """"the robot already served coffee" (a participle follows), "Phenomenon4 already had
    image thermograph0" (a noun follows: had is the verb)."""
    first = rest.split(" ", 1)[0]
    verb = "" if _PARTICIPLE.fullmatch(first) else "had "
    return f"{subject} {'not' if negative else adverb} {verb}{rest}"


def condition(phrase: str, from_init: bool) -> str:
    """The counterfactual condition for a fact's phrase, to follow "Had": "there still been
    coke in the fridge"."""
    adverb = "already" if from_init else "still"
    having = _HAVING.fullmatch(phrase)
    if having is not None:  # "having served coffee": "the robot already served coffee"
        return _had(having["subject"] or ROBOT, bool(having["negative"]), adverb,
                    having["rest"])
    has = _HAS.fullmatch(phrase)
    if has is not None:  # "has block": "the robot already had block"
        return _had(ROBOT, bool(has["negative"]), adverb, has["rest"])
    match = (_BEING.fullmatch(phrase) or _THAT.fullmatch(phrase)
             or _GERUND_ONLY.fullmatch(phrase)  # "the robot already been carrying ball2"
             or _GERUND.fullmatch(phrase))  # "the robot already been holding the cup"
    if match is None:
        if phrase.startswith("not "):
            return f"{phrase} held"
        return f"{phrase} {adverb} held"
    subject = match.groupdict().get("subject") or ROBOT
    if match["negative"]:
        return f"{subject} not been {match['rest']}"
    return f"{subject} {adverb} been {match['rest']}"


def witness_phrase(task: Task, lexicon: Lexicon, step: int, witness: Sequence[int]) -> str:
    """The steps of a witness, for "... would have sufficed": by their actions, at most
    MOST_NAMED of them, the others counted ("and 5 more steps")."""
    shown = witness[:MOST_NAMED]
    wordings = [lexicon.action(task.steps[j]) for j in shown]
    taken = lexicon.action(task.steps[step])
    named = [f"{wording} (step {j})" if wordings.count(wording) > 1 or wording == taken
             else wording for j, wording in zip(shown, wordings, strict=True)]
    rest = len(witness) - len(shown)
    if rest:
        named.append(counted(rest, "more step"))
    return join_phrases(named)


def counterfactual(task: Task, lexicon: Lexicon, fact: Fact, step: int,
                   witness: Sequence[int], from_init: bool) -> str:
    """The sentence for DEMANDER(fact, step) with this witness; `from_init`: Init produced
    the fact (else only earlier steps did)."""
    negated = condition(lexicon.fact(fact.negated()), from_init)
    running = _running(task, step)
    if running:
        named = join_phrases([lexicon.action(task.steps[j]) for j in running])
        if witness:
            return RUNNING_AND.format(condition=negated, running=named,
                                      steps=witness_phrase(task, lexicon, step, witness))
        return RUNNING.format(condition=negated, running=named)
    if witness:
        return SUFFICED.format(condition=negated,
                               steps=witness_phrase(task, lexicon, step, witness))
    return NO_STEP.format(condition=negated)


def _running(task: Task, step: int) -> list[int]:
    """The steps of a temporal plan running when `step` starts (their ends always run)."""
    if not task.temporal:
        return []
    timeline = Timeline(task)
    return timeline.running_at(timeline.start_at[step])
