(define (domain d)
  (:predicates (p ?x))
  (:action a
    :parameters (?x)
    :precondition (and (p ?x) (holding ?x))
    :effect (not (p ?x))))
