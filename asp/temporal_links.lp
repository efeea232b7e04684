%*! Root, temporal plans: producers, causal links, E-links and D-links, given the demanders
as demander/2 facts (temporal_demanders.lp gives them). A producer is init or a happening
number (happening/3 says whose snap it is); a consumer is c(J,S) or goal.
Run:  clingo asp/temporal_links.lp INSTANCE DEMANDERS
Shows: causal_link/3, e_link/3, d_link/3.
*%
#include "lib/input.lp".
#include "lib/temporal_input.lp".
#include "lib/basics.lp".
#include "lib/temporal_links.lp".
#show.
#show causal_link/3.
#show e_link/3.
#show d_link/3.
