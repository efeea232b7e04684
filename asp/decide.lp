%*! Root for the front-end: decide the candidates given as candidate/2 facts, one solve each
with negate(F,T) assumed. Nothing here is dense in atoms times steps.
Shows: negate(F,T).
*%
#include "lib/input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/run.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/counterfactual.lp".
#defined candidate/2.
#show.
#show negate/2.
