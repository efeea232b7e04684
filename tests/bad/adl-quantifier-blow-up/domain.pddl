; three nested quantifiers over 100 objects: 2,000,000 ground literals in one step
(define (domain nest) (:requirements :adl :typing)
  (:types t)
  (:predicates (p ?a ?b - t) (q ?c - t) (done))
  (:action go :parameters ()
    :precondition (forall (?a - t) (forall (?b - t) (forall (?c - t) (or (p ?a ?b) (q ?c)))))
    :effect (done)))
