%*! Root, temporal plans: a witness for each question given as a candidate/2 fact: the kept
steps that, run from the state step J's start reads with F negated, together with the ends of
the steps running then, reach the goal.
Run:  clingo asp/temporal_witness.lp INSTANCE QUESTIONS --project
Shows: negate(F,J), kept(I).
*%
#include "lib/input.lp".
#include "lib/temporal_input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/run.lp".
#include "lib/invariants.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/temporal_counterfactual.lp".
#defined candidate/2.
#project negate/2.
#show.
#show negate/2.
#show kept/1.
