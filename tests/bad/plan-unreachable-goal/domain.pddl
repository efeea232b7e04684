; nothing serves a drink that is not chilled, and nothing chills one
(define (domain coke)
  (:requirements :strips :typing)
  (:types drink)
  (:predicates (chilled ?d - drink) (served ?d - drink))
  (:action Serve
    :parameters (?d - drink)
    :precondition (chilled ?d)
    :effect (served ?d)))
