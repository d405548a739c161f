(define (domain d)
  (:requirements :strips)
  (:predicates (p))
  (:functions (fuel) - number)
  (:action a
    :parameters ()
    :precondition (p)
    :effect (decrease (fuel) 1)))
