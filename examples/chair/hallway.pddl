; Goal: the chair is in the hallway. The chair being in the office enables the step.
(define (problem chair-to-hallway)
  (:domain chair)
  (:init (chairInOffice))
  (:goal (chairInHallway)))
