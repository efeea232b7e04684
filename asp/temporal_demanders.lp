%*! Root, temporal plans: every demander (design-temporal.md 4), as the brave consequences of
the counterfactual search over every fact before every step's start.
Run:  clingo asp/temporal_demanders.lp INSTANCE --enum-mode=brave
Shows: demander(F,J).
*%
#include "lib/input.lp".
#include "lib/temporal_input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/temporal_states.lp".
#include "lib/temporal_candidates.lp".
#include "lib/run.lp".
#include "lib/invariants.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/temporal_counterfactual.lp".
own_point(A) :- atom(A).
#show.
#show demander/2.
