; Reach the goal pose and leave no violation uncompensated.
(define (problem pass-by)
  (:domain proxemics)
  (:init)
  (:goal (and (atGoalPose) (not (violation)))))
