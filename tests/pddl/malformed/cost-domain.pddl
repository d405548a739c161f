(define (domain costs)
  (:requirements :action-costs)
  (:predicates (at ?x) (road ?x ?y))
  (:functions (total-cost) - number (len ?x ?y) - number)
  (:action go
    :parameters (?x ?y)
    :precondition (and (at ?x) (road ?x ?y))
    :effect (and (at ?y) (not (at ?x)) (increase (total-cost) (len ?x ?y)))))
