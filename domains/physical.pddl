; The physical manipulation domain of corvid (seed paper, Sec. IV-E, Tables I-II).
;
; Symbolic predicates (gripper, object, table, pusher, partOf, on, busy, animate, held,
; grasped) appear in preconditions and effects as in any STRIPS domain. The geometric
; predicates of Table I (touch, impulse, staFree, staOn, dynFree, dynOn, inside, above,
; push) appear ONLY in effects: corvid's LGP translator turns them into mode effects of the
; path problem and keeps them out of the symbolic state. A geometric constraint holds at
; the switch slice only; the suffix "-during" (e.g. above-during) makes it hold over the
; whole following phase. See docs/lgp.md for the vocabulary.
;
; Argument conventions of the switches (as in src/pathopt/skeleton.hpp): (staFree P C),
; (staOn S C) and (dynOn S C) create a joint from parent P or support S to child C;
; (dynFree C) a free flight joint from the world to C; (push X Y Z): X pushes Y along a
; straight line on Z.
(define (domain physical)
  (:requirements :strips :negative-preconditions :equality :conditional-effects
                 :universal-preconditions)
  (:predicates
    (gripper ?x) (object ?x) (table ?x) (pusher ?x) (partOf ?x ?y)
    (on ?x ?y) (busy ?x) (animate ?x) (held ?x) (grasped ?x ?y)
    ; geometric predicates (Table I), effects only
    (touch ?x ?y) (impulse ?x ?y) (inside ?x ?y) (above ?x ?y) (above-during ?x ?y)
    (staFree ?x ?y) (staOn ?x ?y) (dynFree ?x) (dynOn ?x ?y) (push ?x ?y ?z))

  ; A part (partOf P B: P is rigidly fixed to body B, e.g. a hook's tip) moves only with its
  ; body: it is never grasped, placed, thrown or struck itself, but it may strike or push.

  ; Gripper ?x grasps object ?y; parts rigidly joined to ?y become held with it.
  (:action grasp
    :parameters (?x ?y)
    :precondition (and (gripper ?x) (object ?y) (not (busy ?x)) (not (held ?y))
                       (forall (?b) (not (partOf ?y ?b))))
    :effect (and (grasped ?x ?y) (held ?y) (animate ?y) (busy ?x)
                 (forall (?s) (not (on ?y ?s)))
                 (forall (?p) (when (partOf ?p ?y) (and (held ?p) (animate ?p))))
                 (inside ?x ?y) (staFree ?x ?y)))

  ; Object ?y passes from gripper ?x to gripper ?z; ?x is free again.
  (:action handover
    :parameters (?x ?y ?z)
    :precondition (and (grasped ?x ?y) (gripper ?x) (gripper ?z) (object ?y)
                       (not (busy ?z)) (not (= ?x ?z)))
    :effect (and (grasped ?z ?y) (not (grasped ?x ?y)) (not (busy ?x)) (busy ?z)
                 (inside ?z ?y) (staFree ?z ?y)))

  ; Gripper ?x puts its object ?y down on support ?z.
  (:action place
    :parameters (?x ?y ?z)
    :precondition (and (grasped ?x ?y) (table ?z) (held ?y) (not (= ?y ?z)))
    :effect (and (on ?y ?z) (not (grasped ?x ?y)) (not (held ?y)) (not (busy ?x))
                 (not (animate ?y))
                 (forall (?p) (when (partOf ?p ?y) (and (not (held ?p)) (not (animate ?p)))))
                 (above ?y ?z) (staOn ?z ?y)))

  ; Gripper ?x releases ?y into free flight.
  (:action throw
    :parameters (?x ?y)
    :precondition (and (held ?y) (grasped ?x ?y))
    :effect (and (not (held ?y)) (not (grasped ?x ?y)) (not (busy ?x))
                 (forall (?p) (when (partOf ?p ?y) (not (held ?p))))
                 (dynFree ?y)))

  ; Held object ?x strikes ?y, which flies off.
  (:action hit
    :parameters (?x ?y)
    :precondition (and (held ?x) (object ?x) (object ?y) (not (held ?y)) (not (= ?x ?y))
                       (forall (?b) (not (partOf ?y ?b)))
                       (not (partOf ?x ?y)) (not (partOf ?y ?x)))
    :effect (and (animate ?y) (forall (?s) (not (on ?y ?s)))
                 (forall (?p) (when (partOf ?p ?y) (animate ?p)))
                 (touch ?x ?y) (impulse ?x ?y) (dynFree ?y)))

  ; Moving object ?x strikes ?y resting on ?z; ?y slides on ?z and stays above it.
  (:action hitSlide
    :parameters (?x ?y ?z)
    :precondition (and (animate ?x) (object ?x) (object ?y) (table ?z) (on ?y ?z)
                       (not (held ?y)) (forall (?b) (not (partOf ?y ?b)))
                       (not (= ?x ?y)) (not (= ?x ?z))
                       (not (partOf ?x ?y)) (not (partOf ?y ?x)))
    :effect (and (animate ?y) (forall (?p) (when (partOf ?p ?y) (animate ?p)))
                 (touch ?x ?y) (impulse ?x ?y) (above-during ?y ?z) (dynOn ?z ?y)))

  ; Flying object ?x strikes ?y on ?z: ?y slides on ?z and ?x comes to rest on ?z.
  (:action hitSlideSit
    :parameters (?x ?y ?z)
    :precondition (and (animate ?x) (not (held ?x)) (object ?x) (object ?y) (table ?z)
                       (on ?y ?z) (not (held ?y)) (forall (?b) (not (partOf ?y ?b)))
                       (not (= ?x ?y)) (not (= ?x ?z)) (not (partOf ?x ?y)) (not (partOf ?y ?x)))
    :effect (and (animate ?y) (on ?x ?z) (forall (?p) (when (partOf ?p ?y) (animate ?p)))
                 (touch ?x ?y) (impulse ?x ?y) (above-during ?y ?z) (dynOn ?z ?y)
                 (above ?x ?z) (staOn ?z ?x)))

  ; A moving, unheld object ?y comes to rest on support ?z (the original's two-argument
  ; place): how a thrown or struck object lands in the bucket.
  (:action sit
    :parameters (?y ?z)
    :precondition (and (animate ?y) (object ?y) (not (held ?y)) (table ?z) (not (= ?y ?z))
                       (forall (?b) (not (partOf ?y ?b))))
    :effect (and (forall (?s) (not (on ?y ?s))) (on ?y ?z) (not (animate ?y))
                 (above ?y ?z) (staOn ?z ?y)))

  ; Held pusher ?x pushes ?y along a straight line on ?z.
  (:action push
    :parameters (?x ?y ?z)
    :precondition (and (held ?x) (pusher ?x) (object ?y) (table ?z) (on ?y ?z)
                       (not (held ?y)) (forall (?b) (not (partOf ?y ?b)))
                       (not (= ?x ?y)) (not (= ?y ?z))
                       (not (partOf ?x ?y)) (not (partOf ?y ?x)))
    :effect (and (animate ?y) (push ?x ?y ?z))))
