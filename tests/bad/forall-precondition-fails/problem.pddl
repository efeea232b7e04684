; Two drinks: once one is served and out of the fridge, Serve's forall fails for it.
(define (problem serve-two)
  (:domain coke)
  (:objects coke pepsi - drink)
  (:init (inFridge coke) (inFridge pepsi))
  (:goal (and (served coke) (served pepsi))))
