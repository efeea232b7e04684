%*! Root for the front-end, temporal plans: decide the candidate/2 questions it is given, one
solve each with negate(F,J) assumed (decide.lp over happenings, design-temporal.md 4).
Shows: negate(F,J).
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
own_point(A) :- atom(A).
#defined candidate/2.
#show.
#show negate/2.
