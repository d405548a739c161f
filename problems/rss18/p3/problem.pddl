; RSS'18 problem 3, wall: the red ball lies out of reach; a stick can push it or strike it to
; slide along the wall, which (with its ledge) is also a support. Goal: the red ball is held.
(define (problem p3-wall)
  (:domain physical)
  (:objects gripperR gripperL table redBall stick1 wall1 wall1ledge)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table wall1) (table wall1ledge)
         (object redBall) (object stick1) (pusher stick1)
         (on redBall table) (on stick1 table))
  (:goal (held redBall)))
