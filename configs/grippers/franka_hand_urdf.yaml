# The Franka Emika hand from its URDF (../shared/grippers/franka_hand, Apache-2.0): the real
# collision meshes, fingers on two prismatic joints (panda_finger_joint2 mimics joint1), 0 to
# 80 mm between the pads. G is Franka's TCP (panda_hand_tcp, 103.4 mm in front of the flange);
# the pads are the inner faces of finger.stl near the tips. Grip force 70 N (Franka's
# continuous force), as the box panda.
name: franka_hand_urdf
type: parallel_jaw
urdf: ../../../shared/grippers/franka_hand/franka_hand.urdf
grip_force: 70
root: panda_hand
tcp: {link: panda_hand_tcp}
joints:
  - {name: panda_finger_joint1, open: 0.04, closed: 0.0}
contact_links: [panda_leftfinger, panda_rightfinger]
