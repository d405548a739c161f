; One token, spent by each use: a task whose goal is reachable in the delete relaxation
; but not in fact, so only a search can prove it unsolvable.
(define (domain tokens)
  (:requirements :strips)
  (:predicates (token) (done ?x))
  (:action use
    :parameters (?x)
    :precondition (token)
    :effect (and (done ?x) (not (token)))))
