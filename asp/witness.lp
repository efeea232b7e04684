%*! Root: a witness for each question given as a candidate/2 fact (the front-end, or a fact
piped in by hand): the kept steps that, run from s_T with F negated, reach the goal.
Run:  clingo asp/witness.lp INSTANCE QUESTIONS --project
      (one answer set per question that is a demander, `negate(F,T)` with its `kept(J)`s)
Shows: negate(F,T), kept(J).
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
