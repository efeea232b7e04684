(define (problem read-by-lamplight)
  (:domain lamp)
  (:init)
  (:goal (read-done)))
