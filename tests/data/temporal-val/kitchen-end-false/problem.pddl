(define (problem kitchen-1)
  (:domain kitchen)
  (:init (have-match) (have-pan))
  (:goal (cooked)))
