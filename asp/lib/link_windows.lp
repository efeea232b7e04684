%*! E-links and D-links (design 3) as producer windows: one atom per (fact, consumer).
Reads:   window/3, enabler/2, demander/2.
Defines: e_window(F,T,L)  every producer in window(F,T,L) (and init, if from_init(F,T))
                          has an E-link to T: F enables consumer T.
         d_window(F,T,L)  the same producers have D-links: F demands step T.
*%
e_window(F,T,L) :- window(F,T,L), enabler(F,T).
d_window(F,T,L) :- window(F,T,L), demander(F,T).
