; The box onto the tray, in the two-arm grasp-and-place scene of the path-optimisation tests
; (tests/pathopt/scenes/two_arm_grasp_place.yaml): a small physical task for skeleton-stream
; solves through `corvid solve --planner ...`. The far box is out of reach of both grippers.
(define (problem box-on-tray)
  (:domain physical)
  (:objects gripperR gripperL table tray box farBox)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table tray)
         (object box) (object farBox)
         (on box table) (on farBox table))
  (:goal (on box tray)))
