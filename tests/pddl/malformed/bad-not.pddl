(define (domain d)
  (:predicates (p) (q))
  (:action a
    :parameters ()
    :precondition (not (p) (q))
    :effect (p)))
