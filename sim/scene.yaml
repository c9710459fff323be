# The desk scene, as data. Units: metres, radians, kilograms. The world frame has the Panda's
# base at the origin on the desk top (z = 0), +x away from the robot, +y to the robot's left.

physics:
  timestep: 0.004166666666666667   # 1/240 s
  substeps: 12                     # physics steps per control step: 20 control steps per second of sim time
  gravity: -9.81
  ramp: 8                          # physics steps over which the arm's joint targets move to each command (1: at once)

robot:
  urdf: franka_panda/panda.urdf    # from pybullet_data
  base: [0.0, 0.0, 0.0]
  # Home joint configuration: the gripper above the desk, pointing down.
  home: [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785]
  home_ee: [0.40, 0.0, 0.30]       # the end-effector target that reset returns to
  max_translation_cm: 4.0          # |dx|, |dy|, |dz| per control step
  max_rotation: 0.3                # |d yaw| per control step
  workspace:                       # end-effector targets are clipped to this box
    low: [0.15, -0.45, 0.012]
    high: [0.75, 0.66, 0.56]
  finger_open: 0.04
  finger_force: 40.0
  arm_force: 240.0

floor_z: -0.75       # the room's floor, below the desk (fallen items land here)

desk:
  center: [0.35, 0.0, -0.025]
  half_extents: [0.60, 0.75, 0.025]
  rgba: [0.72, 0.58, 0.42, 1.0]
  # Where items may rest "on the desk": the region in front of the robot (x, y bounds).
  region:
    low: [0.26, -0.26]
    high: [0.38, 0.14]

chest:
  # A chest of two drawers on the far side of the desk; the drawers slide toward the robot (-x).
  front_x: 0.68
  depth: 0.22
  half_width: 0.32
  height: 0.16
  wall: 0.01
  rgba: [0.85, 0.85, 0.88, 1.0]
  drawer:
    travel: 0.18        # fully open
    opened_above: 0.165 # ground truth: open (usable) when pulled out further than this
    shut_below: 0.015   # ground truth: shut when pushed in closer than this; in between it is ajar
    inner_depth: 0.19
    inner_height: 0.045
    front_height: 0.10  # the front panel stands taller than the walls, to carry the knob
    inner_half_width: 0.14
    bottom_z: 0.012
    damping: 8.0
    friction: 0.6
    rgba: [0.95, 0.95, 0.97, 1.0]
    centers_y: {left-drawer: 0.16, right-drawer: -0.16}

cabinet:
  # A cabinet on the robot's left; its door is a lid hinged along the back (+y) edge, so the
  # top-down gripper can open it and place items from above.
  center: [0.30, 0.40]
  half_size: [0.13, 0.12]
  height: 0.20
  wall: 0.01
  rgba: [0.62, 0.70, 0.80, 1.0]
  door:
    max_angle: 1.80
    give: 0.01          # how far past 0 or max_angle the arm can press the lid: the walls and the stop hold it there
    opened_above: 1.58  # past vertical: the door then stays open by itself
    shut_below: 0.1
    damping: 0.4
    friction: 0.05
    rgba: [0.55, 0.63, 0.75, 1.0]

handle:
  # Pink handles, as on the paper's desk. The drawers have upright knobs on stand-offs (the
  # top-down gripper pinches them with its long side along the chest); the cabinet's door has a
  # bar on stand-offs.
  rgba: [1.0, 0.35, 0.72, 1.0]
  radius: 0.008
  length: 0.10           # the door's bar
  standoff: 0.06         # the door's bar in front of its front edge
  knob_length: 0.04      # the drawers' knobs, upright
  knob_standoff: 0.05    # from the front panel
  knob_height: 0.075     # of the knobs' centres above the desk

holder:
  # A cup for markers, loose in the left drawer.
  outer_half: 0.026
  inner_half: 0.017
  height: 0.05
  mass: 0.3
  rgba: [0.15, 0.15, 0.18, 1.0]
  drawer_xy: [0.06, 0.065]    # in the left drawer's frame: depth from the front face, and y
  parked: [-0.5, 0.9]         # where it stands (on the floor) when a skill needs the drawer empty

marker:
  radius: 0.0085
  length: 0.10
  mass: 0.03

items:
  # random_urdfs objects are scaled so that their largest extent is this, to fit the
  # 8 cm Panda gripper as the paper's household objects do.
  max_extent: 0.045
  mass: 0.08
  lateral_friction: 1.0

cameras:
  width: 64
  height: 64
  fov: 70.0          # degrees, as the paper's cameras
  near: 0.02
  far: 3.0
  default: [wrist, left-shoulder, right-shoulder, left-waist]
  views:
    left-shoulder:  {eye: [0.05, 0.05, 0.65], target: [0.32, 0.42, 0.08]}
    right-shoulder: {eye: [0.05, -0.55, 0.60], target: [0.58, 0.00, 0.05]}
    left-waist:     {eye: [0.60, 0.50, 0.32], target: [0.58, 0.16, 0.02]}
    right-waist:    {eye: [0.60, -0.50, 0.32], target: [0.58, -0.16, 0.02]}
  wrist:
    offset: [0.06, 0.0, -0.02]   # in the hand frame, beside the fingers
    look: 0.25
  scene_view: {eye: [-0.45, -0.65, 0.85], target: [0.45, 0.05, 0.05], width: 320, height: 240}
