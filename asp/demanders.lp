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
% A brave enumeration keeps a point of its own for every negation (lib/run.lp): the plain
% search took 33.7 s so on gripper p07, and over 100 s with the negation applied to the point
% before it, which the witness search (witness.lp) is faster with.
own_point(A) :- atom(A).
#show.
#show demander/2.
