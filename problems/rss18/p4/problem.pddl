; RSS'18 problem 4, hit a ball with a stick: the blue ball must get onto the bucket (the green
; area), which no gripper reaches. Goal: the blue ball rests on the bucket.
(define (problem p4-hit-ball)
  (:domain physical)
  (:objects gripperR gripperL table bucket blueBall stick)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table bucket)
         (object blueBall) (object stick)
         (on blueBall table) (on stick table))
  (:goal (on blueBall bucket)))
