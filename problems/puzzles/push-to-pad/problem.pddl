; push-to-pad (corvid): the box must come to rest on a pad beyond reach. Intended skeleton:
; (grasp gripperR stick) (push stick box table) (sit box pad).
(define (problem push-to-pad)
  (:domain physical)
  (:objects gripperR gripperL table pad box stick)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table pad)
         (object box) (object stick) (pusher stick)
         (on box table) (on stick table))
  (:goal (on box pad)))
