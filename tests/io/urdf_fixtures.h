#pragma once
/// @file
/// Small URDF grippers as text, with their gripper YAML, for the io and command-line tests: a
/// parallel jaw on two prismatic joints and a three-finger hand, boxes and spheres only (no
/// mesh files, so the tests need nothing beside them).

#include <cmath>
#include <string>

namespace grasp::testing {

/// A jaw: a palm box (front face at z = -0.02), the left pad box sliding along +y by
/// `left_slide` in [0, 0.04] m, the right one mimicking it along -y (pad inner faces at
/// y = +-q, gap 2 q); a geometry-less `marker` link 0.01 in front of the palm origin.
inline std::string SlideJawUrdf() {
  return R"(<?xml version="1.0"?>
<robot name="slide_jaw">
  <link name="palm">
    <collision><origin xyz="0 0 -0.03"/><geometry><box size="0.06 0.14 0.02"/></geometry></collision>
  </link>
  <link name="left">
    <visual><origin xyz="0 0.005 0"/><geometry><box size="0.02 0.01 0.03"/></geometry></visual>
    <collision><origin xyz="0 0.005 0"/><geometry><box size="0.02 0.01 0.03"/></geometry></collision>
  </link>
  <link name="right">
    <collision><origin xyz="0 -0.005 0"/><geometry><box size="0.02 0.01 0.03"/></geometry></collision>
  </link>
  <link name="marker"/>
  <joint name="left_slide" type="prismatic">
    <parent link="palm"/><child link="left"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
  </joint>
  <joint name="right_slide" type="prismatic">
    <parent link="palm"/><child link="right"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="1" velocity="1"/>
    <mimic joint="left_slide"/>
  </joint>
  <joint name="marker_joint" type="fixed">
    <parent link="palm"/><child link="marker"/><origin xyz="0 0 0.01"/>
  </joint>
</robot>
)";
}

/// The slide jaw's YAML, its URDF at `urdf` (relative to the YAML): G at the palm origin
/// (marker less 0.01), open 40 mm a side, closed 0, grip force 50 N.
inline std::string SlideJawYaml(const std::string& urdf = "slide_jaw.urdf") {
  return "name: slide\ntype: parallel_jaw\nurdf: " + urdf +
         "\ngrip_force: 50\nroot: palm\ntcp: {link: marker, xyz: [0, 0, -0.01]}\n"
         "joints:\n  - {name: left_slide, open: 0.04, closed: 0}\n"
         "contact_links: [left, right]\n";
}

/// A jaw on a linkage: each finger an arm (10 x 10 x 60 mm) on a hinge 30 mm to the side of
/// the palm origin, turning by `left_hinge` in [0, 0.4] rad about x (the right one mimicking
/// it about -x), its pad (20 x 10 x 30 mm) on a second hinge at the arm's end that turns back
/// by the same angle (mimic -1), so the pads translate: their inner faces at
/// y = +-(0.02 - 0.06 sin q), 40 mm apart when open, at height 0.06 cos q.
inline std::string HingeJawUrdf() {
  std::string urdf = R"(<?xml version="1.0"?>
<robot name="hinge_jaw">
  <link name="palm">
    <collision><origin xyz="0 0 -0.03"/><geometry><box size="0.06 0.14 0.02"/></geometry></collision>
  </link>
  <link name="marker"/>
  <joint name="marker_joint" type="fixed">
    <parent link="palm"/><child link="marker"/><origin xyz="0 0 0.01"/>
  </joint>
)";
  for (int side = 0; side < 2; ++side) {
    const std::string n = side == 0 ? "left" : "right";
    const std::string y = side == 0 ? "0.03" : "-0.03", pad_y = side == 0 ? "-0.005" : "0.005";
    const std::string axis = side == 0 ? "1 0 0" : "-1 0 0";
    const std::string mimic = side == 0 ? "" : "<mimic joint=\"left_hinge\"/>";
    urdf += "  <link name=\"" + n +
            "_arm\"><collision><origin xyz=\"0 0 0.03\"/><geometry>"
            "<box size=\"0.01 0.01 0.06\"/></geometry></collision></link>\n";
    urdf += "  <link name=\"" + n + "_pad\"><collision><origin xyz=\"0 " + pad_y +
            " 0\"/><geometry><box size=\"0.02 0.01 0.03\"/></geometry></collision></link>\n";
    urdf += "  <joint name=\"" + n +
            "_hinge\" type=\"revolute\"><parent link=\"palm\"/><child link=\"" + n +
            "_arm\"/><origin xyz=\"0 " + y + " 0\"/><axis xyz=\"" + axis +
            "\"/><limit lower=\"0\" upper=\"0.4\" effort=\"1\" velocity=\"1\"/>" + mimic +
            "</joint>\n";
    urdf += "  <joint name=\"" + n + "_pad_joint\" type=\"revolute\"><parent link=\"" + n +
            "_arm\"/><child link=\"" + n + "_pad\"/><origin xyz=\"0 0 0.06\"/><axis xyz=\"" + axis +
            "\"/><limit lower=\"-0.4\" upper=\"0\" effort=\"1\" velocity=\"1\"/>"
            "<mimic joint=\"left_hinge\" multiplier=\"-1\"/></joint>\n";
  }
  return urdf + "</robot>\n";
}

/// The hinge jaw's YAML: G at 59 mm in front of the palm origin (the pads' centre height at
/// a 20 mm gap), open 0, closed 0.3 rad, grip force 50 N.
inline std::string HingeJawYaml(const std::string& urdf = "hinge_jaw.urdf") {
  return "name: hinge\ntype: parallel_jaw\nurdf: " + urdf +
         "\ngrip_force: 50\nroot: palm\ntcp: {link: marker, xyz: [0, 0, 0.049]}\n"
         "joints:\n  - {name: left_hinge, open: 0, closed: 0.3}\n"
         "contact_links: [left_pad, right_pad]\n";
}

/// A hand: three fingers on a palm box (150 x 150 x 20 mm below z = -0.001), finger i at
/// radius 0.05 and angle 2 pi i / 3 about z, a 10 x 10 x 60 mm box turning inwards by `flex_i`
/// in [-0.8, 1.5] rad (outwards for negative values), a tip link with a sphere of radius 0.008
/// at its end.
inline std::string HandUrdf() {
  std::string urdf = R"(<?xml version="1.0"?>
<robot name="hand">
  <link name="palm">
    <collision><origin xyz="0 0 -0.011"/><geometry><box size="0.15 0.15 0.02"/></geometry></collision>
  </link>
)";
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i);
    const double phi = 2.0 * M_PI * i / 3.0;
    const std::string x = std::to_string(0.05 * std::cos(phi)),
                      y = std::to_string(0.05 * std::sin(phi));
    const std::string ax = std::to_string(std::sin(phi)), ay = std::to_string(-std::cos(phi));
    urdf += "  <link name=\"finger_" + n +
            "\"><collision><origin xyz=\"0 0 0.03\"/><geometry><box size=\"0.01 0.01 0.06\"/>"
            "</geometry></collision></link>\n";
    urdf += "  <link name=\"tip_" + n +
            "\"><collision><geometry><sphere radius=\"0.008\"/></geometry></collision></link>\n";
    urdf += "  <joint name=\"flex_" + n +
            "\" type=\"revolute\"><parent link=\"palm\"/>"
            "<child link=\"finger_" +
            n + "\"/><origin xyz=\"" + x + " " + y +
            " 0\"/>"
            "<axis xyz=\"" +
            ax + " " + ay +
            " 0\"/>"
            "<limit lower=\"-0.8\" upper=\"1.5\" effort=\"1\" velocity=\"1\"/></joint>\n";
    urdf += "  <joint name=\"tip_joint_" + n + "\" type=\"fixed\"><parent link=\"finger_" + n +
            "\"/><child link=\"tip_" + n + "\"/><origin xyz=\"0 0 0.06\"/></joint>\n";
  }
  return urdf + "</robot>\n";
}

/// The hand's YAML: G 50 mm in front of the palm, fingers open -0.6 (spread) and closed 1.2,
/// every finger and tip a contact link.
inline std::string HandYaml(const std::string& urdf = "hand.urdf",
                            const std::string& closing = "independent") {
  return "name: hand\ntype: multi_finger\nurdf: " + urdf +
         "\ntcp: {link: palm, xyz: [0, 0, 0.05]}\njoints:\n"
         "  - {name: flex_0, open: -0.6, closed: 1.2}\n"
         "  - {name: flex_1, open: -0.6, closed: 1.2}\n"
         "  - {name: flex_2, open: -0.6, closed: 1.2}\n"
         "contact_links: [finger_0, tip_0, finger_1, tip_1, finger_2, tip_2]\nclosing: " +
         closing + "\n";
}

}  // namespace grasp::testing
