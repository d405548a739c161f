; The far box into a gripper, in the two-arm grasp-and-place scene of the path-optimisation
; tests (tests/pathopt/scenes/two_arm_grasp_place.yaml): neither gripper reaches it, so every
; grasp of it fails at P1 and skeleton streams must forbid those prefixes.
(define (problem far-box)
  (:domain physical)
  (:objects gripperR gripperL table tray box farBox)
  (:init (gripper gripperR) (gripper gripperL) (table table) (table tray)
         (object box) (object farBox)
         (on box table) (on farBox table))
  (:goal (held farBox)))
