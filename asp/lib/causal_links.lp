%*! Causal links, the standard approach (design 3): the nearest producer of each consumed fact.
Reads:   pre/2, goal/1, length/1, makes/2, window/3, from_init/2, uses/2 (what formulas
         and fired conditions use: lib/support.lp, or facts from plan_uses.lp), and
         lib/order.lp's last_before/3.
Defines: consumes(F,T)       step T has precondition F, or F is a goal fact and T = N, or
                             T uses F (design-adl.md section 3).
         causal_link(P,F,T)  P is the nearest producer of F for consumer T: the latest step
                             in the window, or init when no step produced F.
*%
consumes(F,T) :- pre(F,T).
consumes(F,N) :- goal(F), length(N).
consumes(F,T) :- uses(F,T).
#defined uses/2.
element(makes(F),J) :- makes(F,J), consumes(F,_).
query(makes(F),T) :- consumes(F,T).
% the last step before T that makes F, if it is in the window (after the last that undoes F)
causal_link(J,F,T) :- consumes(F,T), window(F,T,L), last_before(makes(F),T,J), L < J.
causal_link(init,F,T) :- consumes(F,T), window(F,T,L), last_before(makes(F),T,J), J <= L,
                         from_init(F,T).
