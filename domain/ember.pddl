; EMBER (Wu, Nair, Fei-Fei, Finn, CoRL 2021): the symbolic layer over 14 learned visuomotor skills.
;
; This file is the single source of truth of ember-tamp. The grounding registry binds its
; predicates to learned success classifiers, and the skill registry binds its actions to skill
; executors; both are checked against this file by `ember-tamp check`.
;
; Every action is one learned skill. Its effects are what the skill's final-stage success
; classifier confirms; a precondition of the form (not P) is read off P's classifier by negation,
; as the paper derives "drawer is not open" from "drawer is open".
;
; The desk is always reachable: no action opens or closes it, and nothing requires it opened.
; The marker re-orientation of the paper is scripted and is not an action: the insert-marker
; skill runs it first.

(define (domain ember)
  (:requirements :strips :typing :negative-preconditions)

  (:types
    robot location item - object
    marker - item)

  (:constants
    desk left-drawer right-drawer cabinet - location)

  (:predicates
    ; The gripper is closed on something. Classifier: wrist and shoulder views of the fingers.
    (grasped ?r - robot)
    ; An item rests at a location. Classifier: is any item on the desk / in the drawer / in the
    ; cabinet? (the classifiers see locations, not identities; see docs/architecture.md).
    (at ?o - item ?l - location)
    ; A drawer is pulled out, or the cabinet door is swung open. Classifier: the shoulder view
    ; of that drawer or door (left shoulder for the cabinet, right shoulder for the drawers).
    (opened ?l - location)
    ; An item is held between the fingers. Classifier: the wrist view of the closed gripper.
    (in ?o - item ?r - robot)
    ; A marker stands in the marker holder in the left drawer. Classifier: the left-waist view.
    (inserted ?m - marker))

  ; ---- Grasp: from a location into the empty gripper ------------------------------------------

  ; Skill 4 of the paper's Table 1: "Grasp object from desk" (single object or clutter).
  (:action grasp-from-desk
    :parameters (?r - robot ?o - item)
    :precondition (and (at ?o desk) (not (grasped ?r)))
    :effect (and (in ?o ?r) (grasped ?r) (not (at ?o desk))))

  ; Skill 2 of the paper's Table 1: "Grasp object from left drawer" (single object or clutter).
  (:action grasp-from-left-drawer
    :parameters (?r - robot ?o - item)
    :precondition (and (at ?o left-drawer) (opened left-drawer) (not (grasped ?r)))
    :effect (and (in ?o ?r) (grasped ?r) (not (at ?o left-drawer))))

  ; Skill 3 of the paper's Table 1: "Grasp object from right drawer" (single object or clutter).
  (:action grasp-from-right-drawer
    :parameters (?r - robot ?o - item)
    :precondition (and (at ?o right-drawer) (opened right-drawer) (not (grasped ?r)))
    :effect (and (in ?o ?r) (grasped ?r) (not (at ?o right-drawer))))

  ; ---- Place: from the gripper onto or into a location ----------------------------------------

  ; Skill 8 of the paper's Table 1: "Place object on desk".
  (:action place-on-desk
    :parameters (?r - robot ?o - item)
    :precondition (and (in ?o ?r))
    :effect (and (at ?o desk) (not (in ?o ?r)) (not (grasped ?r))))

  ; Skill 9 of the paper's Table 1: "Place object in cabinet".
  (:action place-in-cabinet
    :parameters (?r - robot ?o - item)
    :precondition (and (in ?o ?r) (opened cabinet))
    :effect (and (at ?o cabinet) (not (in ?o ?r)) (not (grasped ?r))))

  ; Skill 10 of the paper's Table 1: "Place object in left drawer".
  (:action place-in-left-drawer
    :parameters (?r - robot ?o - item)
    :precondition (and (in ?o ?r) (opened left-drawer))
    :effect (and (at ?o left-drawer) (not (in ?o ?r)) (not (grasped ?r))))

  ; Skill 11 of the paper's Table 1: "Place object in right drawer".
  (:action place-in-right-drawer
    :parameters (?r - robot ?o - item)
    :precondition (and (in ?o ?r) (opened right-drawer))
    :effect (and (at ?o right-drawer) (not (in ?o ?r)) (not (grasped ?r))))

  ; ---- Open: a closed location, with the gripper empty ----------------------------------------

  ; Skill 6 of the paper's Table 1: "Open left drawer" (stages: gripper at handle, handle grasped, drawer open).
  (:action open-left-drawer
    :parameters (?r - robot)
    :precondition (and (not (opened left-drawer)) (not (grasped ?r)))
    :effect (opened left-drawer))

  ; Skill 5 of the paper's Table 1: "Open right drawer" (stages: gripper at handle, handle grasped, drawer open).
  (:action open-right-drawer
    :parameters (?r - robot)
    :precondition (and (not (opened right-drawer)) (not (grasped ?r)))
    :effect (opened right-drawer))

  ; Skill 7 of the paper's Table 1: "Open cabinet" (stages: gripper at handle, handle grasped, door open).
  (:action open-cabinet
    :parameters (?r - robot)
    :precondition (and (not (opened cabinet)) (not (grasped ?r)))
    :effect (opened cabinet))

  ; ---- Close: an opened location, with the gripper empty --------------------------------------

  ; Skill 13 of the paper's Table 1: "Close left drawer".
  (:action close-left-drawer
    :parameters (?r - robot)
    :precondition (and (opened left-drawer) (not (grasped ?r)))
    :effect (not (opened left-drawer)))

  ; Skill 12 of the paper's Table 1: "Close right drawer".
  (:action close-right-drawer
    :parameters (?r - robot)
    :precondition (and (opened right-drawer) (not (grasped ?r)))
    :effect (not (opened right-drawer)))

  ; Skill 14 of the paper's Table 1: "Close cabinet door".
  (:action close-cabinet
    :parameters (?r - robot)
    :precondition (and (opened cabinet) (not (grasped ?r)))
    :effect (not (opened cabinet)))

  ; ---- Insert: the held marker into the holder in the left drawer -----------------------------

  ; Skill 1 of the paper's Table 1: "Insert marker into a marker holder". The skill first runs the scripted
  ; re-orientation (horizontal to vertical against the desk edge), then the learned insertion.
  ; An inserted marker stands in the holder: it is no longer (at ?m left-drawer) for grasping.
  (:action insert-marker
    :parameters (?r - robot ?m - marker)
    :precondition (and (in ?m ?r) (opened left-drawer))
    :effect (and (inserted ?m) (not (in ?m ?r)) (not (grasped ?r))))
)
