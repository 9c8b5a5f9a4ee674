# The Panda hand (panda.yaml boxes, used for contact finding) with the franka_description
# collision meshes for the collision checks. Paths are relative to this file; they reach
# ../shared/grippers/franka_hand when the repository sits beside ../shared.
# URDF: TCP at z = 0.1034 from the flange, finger joints at z = 0.0584, so in G the hand
# frame is at z = -0.1034 and the finger frames at z = 0.0584 - 0.1034 = -0.045. finger.stl's
# inner (pad) face is its y = 0 plane, so at zero opening both pads touch y_G = 0; the right
# finger is the same mesh turned by pi about z.
name: franka_hand_mesh
type: parallel_jaw
grip_force: 70
max_opening: 0.08
pad_width: 0.018
pad_height: 0.0174
finger_thickness: 0.015
finger_length: 0.0537
palm_size: [0.063, 0.204, 0.0843]
meshes:
  - part: palm
    file: ../../../shared/grippers/franka_hand/meshes/collision/hand.stl
    scale: 1.0
    xyz: [0, 0, -0.1034]
    rpy: [0, 0, 0]
  - part: left_finger
    file: ../../../shared/grippers/franka_hand/meshes/collision/finger.stl
    xyz: [0, 0, -0.045]
  - part: right_finger
    file: ../../../shared/grippers/franka_hand/meshes/collision/finger.stl
    xyz: [0, 0, -0.045]
    rpy: [0, 0, 3.141592653589793]
