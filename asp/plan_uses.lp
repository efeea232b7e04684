%*! Root, beyond STRIPS: the plan's own run, solved apart from the links so that
link_windows.lp gets it as facts and stays a program gringo evaluates whole. The front-end
computes the same facts in Python (src/aspexplain/plan_uses.py; tests/test_plan_uses.py holds
the two equal).
Run:  clingo asp/plan_uses.lp INSTANCE
Shows: fired(E,T), uses(F,T).
*%
#include "lib/input.lp".
#include "lib/formulas.lp".
#include "lib/plan_run.lp".
#include "lib/support.lp".
#show.
#show fired/2.
#show uses/2.
