"""Deciding: which facts demand which steps, which steps are superfluous, and their witnesses.

Takes a `Task`, its instance facts and a deadline. Gives `Decisions` (decided.py: demanders,
superfluous steps, what the deadline left undecided, and which path settled each question).
demanders.decide_all asks the sound tests of the task's runs (task/runs) first and the ASP
search (solve/) for the rest, reusing the witnesses it finds (reuse.py); superfluous.py
decides the superfluous steps. witness.py finds a witness for every demander (`why`),
minimize.py a shortest valid subsequence (`minimize`).

Public surface: demanders.decide_all, decided.Decisions, decided.PATHS, witness.witnesses,
minimize.minimize_task.
"""
