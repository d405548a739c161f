(define (problem np) (:domain d) (:objects o) (:init) (:goal (r)))
