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
% A brave enumeration keeps a point of its own for every negation (lib/run.lp): the plain
% search took 33.7 s so on gripper p07, and over 100 s with the negation applied to the point
% before it, which the witness search (witness.lp) is faster with.
own_point(A) :- atom(A).
#defined candidate/2.
#show.
#show negate/2.
