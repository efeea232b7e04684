; Only goal-destination is declared; the goal names `goal`, as the domain's effect does.
(define (problem ProxemicsProblem)
  (:domain Proxemics)
  (:objects goal-destination)
  (:init (noViolation))
  (:goal (and (at goal) (noViolation))))
