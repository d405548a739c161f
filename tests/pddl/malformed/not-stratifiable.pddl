(define (domain d)
  (:predicates (p) (q) (r))
  (:derived (q) (and (r) (not (q))))
  (:action a :parameters () :effect (r)))
