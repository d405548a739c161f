(define (domain d)
  (:predicates (p) (q))
  (:action a
    :parameters ()
    :precondition (p)
    :effect (q)
  (:action b
    :parameters ()
    :effect (p)))
