%*! Root: producers, causal links, E-links and D-links, given the demanders as facts.
Run:  clingo asp/links.lp INSTANCE DEMANDERS
Shows: e_link(P,F,T), d_link(P,F,T), causal_link(P,F,T).
*%
#include "lib/input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/enablers.lp".
#include "lib/producers.lp".
#include "lib/producer_list.lp".
#include "lib/causal_links.lp".
#include "lib/links.lp".
#include "lib/formulas.lp".
#include "lib/plan_run.lp".
#include "lib/support.lp".
#defined demander/2.
#show.
#show e_link/3.
#show d_link/3.
#show causal_link/3.
