; RSS'18 problem 1, hook pull: the red ball lies out of reach; a hook (stick with a pusher
; tip) can pull or strike it closer. Goal: a gripper holds the red ball.
(define (problem p1-hook-pull)
  (:domain physical)
  (:objects gripperR gripperL table redBall stick stickTip)
  (:init (gripper gripperR) (gripper gripperL) (table table)
         (object redBall) (object stick) (object stickTip) (pusher stickTip)
         (partOf stickTip stick)
         (on redBall table) (on stick table))
  (:goal (held redBall)))
