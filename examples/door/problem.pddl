; The robot is in the office, the lab door is closed; get into the lab and keep the
; office sound-protected.
(define (problem office-to-lab)
  (:domain door)
  (:init (inOffice) (soundProtected))
  (:goal (and (inLab) (soundProtected))))
