; Task 1 of the paper, "Organize Desk and Cabinet": three novel objects cluttered on the desk
; go into the cabinet. Everything starts closed and must end closed.
; Optimal plan: 8 skills (K*), 4 of them unique (K), as in the paper's Table 2.
(define (problem organize-desk)
  (:domain ember)
  (:objects
    robot - robot
    object1 object2 object3 - item)
  (:init
    (at object1 desk) (at object2 desk) (at object3 desk))
  (:goal (and
    (at object1 cabinet) (at object2 cabinet) (at object3 cabinet)
    (not (opened left-drawer)) (not (opened right-drawer)) (not (opened cabinet))
    (not (grasped robot)))))
