(define (problem p1)
  (:domain base)
  (:objects a b - block
            a - block)
  (:init (clear a))
  (:goal (on a b)))
