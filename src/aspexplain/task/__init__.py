"""The ground task: the plan's steps as ground STRIPS or ADL steps, its validation and its runs.

Takes what pddl/ read. Gives a `Task` (model.py: atoms, facts, formulas, the plan's ground
steps, the goal), made by grounding.py (with grounding_adl.py for formulas, quantifiers and
conditional effects) for the plan's steps only; validate.py checks the plan against it as VAL
would. sources.py is where a command starts: it reads the inputs (paths, text or standard
input, within the input limit) and loads them into a task. runs/ numbers the task's atoms and
runs its steps for the deciders, with one implementation per semantics.

Public surface: sources.load, sources.Loaded, sources.folder_triple, model.Task, model.Fact,
model.Atom, model.Step, validate.validate, runs.runs_for.
"""
