(define (problem rnd-adl-p) (:domain rnd-adl)
  (:objects a1 - ta b1 b2 - tb)
  (:init (p3))
  (:goal (and (exists (?g2 - ta) (not (p1 ?g2))) (or (not (p2)) (p0)) (p1 ka2))))
