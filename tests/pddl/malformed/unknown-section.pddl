(define (domain d)
  (:predicates (p))
  (:axiom (p)))
