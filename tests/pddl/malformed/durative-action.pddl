(define (domain d)
  (:predicates (p))
  (:durative-action a
    :parameters ()
    :duration (= ?duration 1)
    :condition (at start (p))
    :effect (at end (not (p)))))
