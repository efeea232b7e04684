"""The ASP side: a task as instance facts, the encodings, and clingo's answers read back.

Takes a `Task`. Gives its instance facts (instance.py, the format of asp/README.md), the
encodings' paths (encodings.py) and the answers of the searches as typed Python values
(solver.py, the only module that imports clingo): demander questions decided (questions.py
says what a question is), droppable and superfluous steps, witnesses, shortest
subsequences, and the E-, D- and causal-link windows (windows.py). plan_uses.py gives the
conditional effects that fire in the plan's run and the facts its formulas use, for the
links of ADL plans.

Public surface: instance.instance_facts, instance.fact_term, solver.decide, solver.omittable,
solver.link_windows, solver.witness_steps, solver.shortest_subsequence, questions.Question,
windows.Windows.
"""
