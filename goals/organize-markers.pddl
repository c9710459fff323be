; Task 2 of the paper, "Organize Markers": three markers go into the marker holder, which sits
; in the left drawer. As in the paper's example start, two markers lie on the desk and one in
; the right drawer (a marker in the left drawer cannot be grasped beside the holder).
; Everything starts closed and must end closed.
; Optimal plan: 10 skills over 7 unique ones; the paper reports 9 over 5 (see docs/planning.md).
(define (problem organize-markers)
  (:domain ember)
  (:objects
    robot - robot
    marker1 marker2 marker3 - marker)
  (:init
    (at marker1 desk) (at marker2 desk) (at marker3 right-drawer))
  (:goal (and
    (inserted marker1) (inserted marker2) (inserted marker3)
    (not (opened left-drawer)) (not (opened right-drawer)) (not (opened cabinet))
    (not (grasped robot)))))
