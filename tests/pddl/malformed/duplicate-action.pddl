(define (domain d)
  (:predicates (p))
  (:action a :parameters () :effect (p))
  (:action A :parameters () :effect (not (p))))
