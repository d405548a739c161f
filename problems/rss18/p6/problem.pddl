; RSS'18 problem 6, hook for a hook: the red ball is out of reach even of the long hook, which
; itself lies out of reach; the short hook can bring the long one closer. Goal: red ball held.
(define (problem p6-hook-for-hook)
  (:domain physical)
  (:objects gripperR gripperL table redBall stick stickTip stick2 stickTip2)
  (:init (gripper gripperR) (gripper gripperL) (table table)
         (object redBall) (object stick) (object stickTip) (object stick2) (object stickTip2)
         (pusher stickTip) (pusher stickTip2)
         (partOf stickTip stick) (partOf stickTip2 stick2)
         (on redBall table) (on stick table) (on stick2 table))
  (:goal (held redBall)))
