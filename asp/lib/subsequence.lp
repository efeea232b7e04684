%*! Superfluous steps: steps that some valid subsequence of the whole plan leaves out.
Reads:   init/1, atom/1, step/2, length/1, complement/2, makes/2, pre/2, goal/1.
Defines: used(T)         step T is in the subsequence (a choice).
         sub(F,T)        F holds before step T when only the used steps run from s_0.
         superfluous(T)  step T is not used: brave reasoning gives every step that some
                         valid subsequence omits.
*%
{ used(T) } :- step(T,_).
sub(pos(A),0) :- init(A).
sub(neg(A),0) :- atom(A), not init(A).
sub(F,T+1) :- used(T), makes(F,T).
sub(F,T+1) :- sub(F,T), used(T), complement(F,G), not makes(G,T).
sub(F,T+1) :- sub(F,T), step(T,_), not used(T).

:- used(T), pre(F,T), not sub(F,T).
:- goal(F), length(N), not sub(F,N).

superfluous(T) :- step(T,_), not used(T).
