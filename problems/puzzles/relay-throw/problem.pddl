; relay-throw (corvid): the ball is within reach of the left arm only, the bucket of neither.
; Intended skeleton: (grasp gripperL blueBall) (handover gripperL blueBall gripperR)
; (throw gripperR blueBall) (sit blueBall bucket).
(define (problem relay-throw)
  (:domain physical)
  (:objects gripperR gripperL table bucket blueBall)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table bucket)
         (object blueBall) (on blueBall table))
  (:goal (on blueBall bucket)))
