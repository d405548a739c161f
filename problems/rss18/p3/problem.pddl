; RSS'18 problem 3, wall: the red ball lies out of reach; a stick can push it or strike it to
; slide along the wall, which is also a support. Goal: the red ball is held.
(define (problem p3-wall)
  (:domain physical)
  (:objects gripperR gripperL table redBall stick wall1)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table wall1)
         (object redBall) (object stick) (pusher stick)
         (on redBall table) (on stick table))
  (:goal (held redBall)))
