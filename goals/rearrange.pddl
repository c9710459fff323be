; Task 3 of the paper, "Rearrange Objects": one novel object on the desk, one in the left
; drawer, one in the right drawer, each to a new place, so that every grasp skill is needed.
; Everything starts closed and must end closed.
; Optimal plan: 12 skills (K*), all 12 unique (K), as in the paper's Table 2.
(define (problem rearrange)
  (:domain ember)
  (:objects
    robot - robot
    object1 object2 object3 - item)
  (:init
    (at object1 desk) (at object2 left-drawer) (at object3 right-drawer))
  (:goal (and
    (at object1 left-drawer) (at object2 cabinet) (at object3 desk)
    (not (opened left-drawer)) (not (opened right-drawer)) (not (opened cabinet))
    (not (grasped robot)))))
