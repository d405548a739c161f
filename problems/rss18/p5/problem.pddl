; RSS'18 problem 5, throw a box at a ball: the blue ball must get onto the bucket; the box can
; be thrown to strike it. Goal: the blue ball rests on the bucket.
(define (problem p5-throw-box)
  (:domain physical)
  (:objects gripperR gripperL table bucket blueBall box)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table bucket)
         (object blueBall) (object box)
         (on blueBall table) (on box table))
  (:goal (on blueBall bucket)))
