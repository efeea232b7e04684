"""Defaults that the command line shows in its help, importable at no start-up cost (the
modules that apply them, such as sources.py, import the whole reader)."""

# Reading costs about 0.2 s and 15 MB of memory per MB of PDDL (benchmarks/run.py's `reading`);
# real domains and problems are far smaller (the largest IPC corpus problem has 159 KB), so a
# file beyond a limit that keeps memory to a few GB is a mistake, refused before it is read.
DEFAULT_MAX_INPUT_MB = 200
