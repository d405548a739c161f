(define (domain d)
  (:types block)
  (:predicates (p ?x - block))
  (:action a
    :parameters (?x - blok)
    :effect (p ?x)))
