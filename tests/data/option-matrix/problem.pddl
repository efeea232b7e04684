(define (problem two-balls) (:domain carry)
  (:objects a b ball1 ball2)
  (:init (robot-at a) (ball-at ball1 a) (ball-at ball2 a) (free) (door a b) (door b a))
  (:goal (and (ball-at ball1 b) (ball-at ball2 b))))
