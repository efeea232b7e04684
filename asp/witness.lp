%*! Root: a witness for each question given as a candidate/2 fact (the front-end, or a fact
piped in by hand): the kept steps that, run from s_T with F negated, reach the goal.
Run:  clingo asp/witness.lp INSTANCE QUESTIONS --project
      (one answer set per question that is a demander, `negate(F,T)` with its `kept(J)`s)
Shows: negate(F,T), kept(J).
With --heuristic=Domain (as the front-end's search runs it) clasp tries keeping a step, and
negating a candidate, before the opposite: a witness that keeps the plan's steps is found
with fewer conflicts (termes p04 explained in 12 % less CPU time, the median ratio of 5 runs
of each). It changes only the order of the search, never its answer sets: without the
option (--why's witnesses, the commands above) it is not read.
*%
#include "lib/input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/run.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/counterfactual.lp".
#defined candidate/2.
#project negate/2.
#show.
#show negate/2.
#show kept/1.
#heuristic kept(J). [1,true]
#heuristic negate(F,T). [1,true]
