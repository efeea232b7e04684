; Goal: the chair is out of the office. Now the chair being in the office demands the step.
(define (problem chair-out-of-office)
  (:domain chair)
  (:init (chairInOffice))
  (:goal (not (chairInOffice))))
