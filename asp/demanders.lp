%*! Root: every demander, as the brave consequences of the counterfactual search.
Run:  clingo asp/demanders.lp INSTANCE --enum-mode=brave
Shows: demander(F,T).
*%
#include "lib/input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/states.lp".
#include "lib/candidates.lp".
#include "lib/run.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/counterfactual.lp".
#show.
#show demander/2.
