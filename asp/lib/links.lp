%*! E-links and D-links (design 3), one atom per producer.
Reads:   producer/3, enabler/2, demander/2.
Defines: e_link(P,F,T)  P produced F, which enables consumer T.
         d_link(P,F,T)  P produced F, which demands step T (F need not be a precondition).
*%
e_link(P,F,T) :- producer(P,F,T), enabler(F,T).
d_link(P,F,T) :- producer(P,F,T), demander(F,T).
