(define (domain d)
  (:types block table)
  (:constants t0 - table)
  (:predicates (clear ?b - block))
  (:action a
    :parameters ()
    :precondition (clear t0)
    :effect (not (clear t0))))
