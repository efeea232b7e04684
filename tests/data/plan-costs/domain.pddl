; Roads of different lengths: the direct road to the depot is one step but long, the way
; round by the market and the harbour is three steps and shorter. Unloading costs 1.
(define (domain roads)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?from ?to - place) (loaded) (delivered ?p - place))
  (:functions (total-cost) - number
              (road-length ?from ?to - place) - number)

  (:action drive
    :parameters (?from ?to - place)
    :precondition (and (at ?from) (road ?from ?to))
    :effect (and (not (at ?from)) (at ?to)
                 (increase (total-cost) (road-length ?from ?to))))

  (:action unload
    :parameters (?p - place)
    :precondition (and (at ?p) (loaded))
    :effect (and (not (loaded)) (delivered ?p) (increase (total-cost) 1))))
