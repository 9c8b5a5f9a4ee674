# Allegro Hand, right (Wonik Robotics / SimLab; ../shared/grippers/allegro_hand, BSD): 16
# revolute joints, four fingers. Collision geometry: a box per phalanx and 12 mm spheres on the
# tips, all of which may carry contacts. Preshape: the fingers straight and spread 0, the thumb
# turned to oppose them (joint_12.0 at its upper limit, joint_13.0 fixed); closing: each
# finger's flexion joints (1-3, 5-7, 9-11; the thumb's 14-15) from open to closed until one of
# its links touches. G: in front of the palm (x_B is out of the palm), approach z_G = +x_B,
# x_G = -z_B (towards the wrist), y_G = y_B. The total grip force is not documented: not
# configured (radii stay in grip-force units).
name: allegro_right
type: multi_finger
urdf: ../../../shared/grippers/allegro_hand/allegro_hand_right.urdf
root: base_link
tcp: {link: base_link, xyz: [0.07, 0, 0.03], rpy: [0, 1.5707963267948966, 0]}
joints:
  - {name: joint_1.0, open: 0.0, closed: 1.4}
  - {name: joint_2.0, open: 0.0, closed: 1.4}
  - {name: joint_3.0, open: 0.0, closed: 1.4}
  - {name: joint_5.0, open: 0.0, closed: 1.4}
  - {name: joint_6.0, open: 0.0, closed: 1.4}
  - {name: joint_7.0, open: 0.0, closed: 1.4}
  - {name: joint_9.0, open: 0.0, closed: 1.4}
  - {name: joint_10.0, open: 0.0, closed: 1.4}
  - {name: joint_11.0, open: 0.0, closed: 1.4}
  - {name: joint_12.0, open: 1.396, closed: 1.396}
  - {name: joint_13.0, open: 0.5, closed: 0.5}
  - {name: joint_14.0, open: 0.1, closed: 1.4}
  - {name: joint_15.0, open: 0.1, closed: 1.4}
contact_links: [link_1.0, link_2.0, link_3.0, link_3.0_tip,
                link_5.0, link_6.0, link_7.0, link_7.0_tip,
                link_9.0, link_10.0, link_11.0, link_11.0_tip,
                link_14.0, link_15.0, link_15.0_tip]
closing: independent
