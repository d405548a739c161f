(define (domain d)
  (:predicates (p) (q))
  (:action a :parameters () :effect (and (p) (q))))
  (:action b :parameters () :effect (and (q)
