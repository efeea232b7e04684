; Serve the coke, and make sure there is always coke in the fridge.
(define (problem serve-coke)
  (:domain coke)
  (:objects coke - drink)
  (:init (inFridge coke))
  (:goal (and (served coke) (inFridge coke))))
