(define (domain d)
  (:predicates (p)))
(:action a)
