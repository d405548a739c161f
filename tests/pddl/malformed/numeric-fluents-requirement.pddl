(define (domain d)
  (:requirements :strips :numeric-fluents)
  (:predicates (p)))
