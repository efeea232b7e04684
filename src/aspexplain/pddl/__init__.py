"""Reading: PDDL text and plan files into typed, located values; nothing is ground yet.

Takes the text of a domain, a problem and a plan. Gives a `Domain` and a `Problem` (model.py:
typed names, action schemas, formulas and effects, each with the place it was written) and the
plan's `PlanStep`s, or one located error (errors.PDDLSyntaxError, PDDLSemanticError,
UnsupportedError, PlanError).

The way: sexpr.py (s-expressions with their places) -> requirements.py (what `:requirements`
allows) -> forms.py (formulas and effects, shared by both files) -> domain.py and problem.py
(with facts.py for `:init`, adl.py for the checks beyond STRIPS); plan.py reads plan files.
limits.py holds the input size limit.

Public surface: domain.parse_domain, problem.parse_problem, plan.parse_plan_file,
plan.parse_compact, model.Domain, model.Problem, limits.DEFAULT_MAX_INPUT_MB.
"""
