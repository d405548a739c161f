; RSS'18 problem 2, paper strip: the red ball lies out of reach; a stick can push it, and a
; paper strip on the table is both an object and a support. Goal: the red ball is held.
(define (problem p2-paper-strip)
  (:domain physical)
  (:objects gripperR gripperL table redBall stick paper)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table paper)
         (object redBall) (object stick) (object paper) (pusher stick)
         (on redBall table) (on stick table) (on paper table))
  (:goal (held redBall)))
