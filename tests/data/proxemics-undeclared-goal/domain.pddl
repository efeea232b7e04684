; Written for aspexplain's tests in the style of plan-explainer's proxemics example
; (existenzquantor/plan-explainer, pddl/proxemics_domain.pddl): untyped, no :requirements,
; and `goal` is used as a constant that neither this file nor the problem declares.
(define (domain Proxemics)
  (:predicates (at ?place) (noViolation))
  ; passing close by the person reaches the goal, but breaks the proxemic norm
  (:action PassCloseBy
    :parameters ()
    :precondition ()
    :effect (and (at goal) (not (noViolation))))
  ; an apology makes up for it
  (:action SaySorry
    :parameters ()
    :precondition ()
    :effect (noViolation)))
