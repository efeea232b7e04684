; The human orders coffee with water: something to drink, coffee and water.
(define (problem coffee-with-water)
  (:domain drinks)
  (:init)
  (:goal (and (servedDrink) (servedCoffee) (servedWater))))
