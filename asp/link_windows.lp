%*! Root for the front-end: the links of links.lp as producer windows, given the demanders.
A fact that many steps re-produce for many consumers costs one atom per consumer here, where
links.lp spells out one per producer.
Beyond STRIPS it reads the plan's run as facts: fired/2 and uses/2, as plan_uses.lp shows them.
Run:  clingo asp/link_windows.lp INSTANCE DEMANDERS [PLAN-USES]
Shows: e_window(F,T,L), d_window(F,T,L), from_init(F,T), causal_link(P,F,T).
*%
#include "lib/input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/enablers.lp".
#include "lib/producers.lp".
#include "lib/causal_links.lp".
#include "lib/link_windows.lp".
#defined demander/2.
#show.
#show e_window/3.
#show d_window/3.
#show from_init/2.
#show causal_link/3.
