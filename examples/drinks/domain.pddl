; The drinks robot of Lindner & Olz (RO-MAN 2022), Sect. IV-B.2 (overdetermination).
; Serving coffee and serving water each serve a drink, so both produce servedDrink.
(define (domain drinks)
  (:requirements :strips)
  (:predicates
    (servedDrink)
    (servedCoffee)
    (servedWater))

  (:action ServeCoffee
    :parameters ()
    :effect (and (servedDrink) (servedCoffee)))

  (:action ServeWater
    :parameters ()
    :effect (and (servedDrink) (servedWater))))
