#include "io/gripper_yaml.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "gripper/kinematic_gripper.h"
#include "io/input_error.h"
#include "io/io_test_common.h"
#include "io/urdf_fixtures.h"
#include "test_common.h"

namespace grasp::io {
namespace {

namespace fs = std::filesystem;

using Catch::Contains;
using testing::CheckMessage;
using testing::InputErrorOf;
using testing::ScratchDir;

constexpr double kPoseTol = 1e-12;
constexpr double kPi = 3.14159265358979323846;

/// CHECKs that two grippers are equal field by field, bit for bit (mesh poses to kPoseTol
/// when `exact_poses` is false).
void CheckSameGripper(const gripper::Gripper& a, const gripper::Gripper& b,
                      bool exact_poses = true) {
  REQUIRE(a.kind == b.kind);
  CHECK(a.name() == b.name());
  CHECK(a.grip_force == b.grip_force);
  if (a.kind == gripper::GripperKind::kParallelJaw) {
    const gripper::ParallelJawParams &x = a.jaw, &y = b.jaw;
    CHECK(x.name == y.name);
    CHECK(x.max_opening == y.max_opening);
    CHECK(x.pad_width == y.pad_width);
    CHECK(x.pad_height == y.pad_height);
    CHECK(x.finger_thickness == y.finger_thickness);
    CHECK(x.finger_length == y.finger_length);
    CHECK(x.palm_size == y.palm_size);
    REQUIRE(x.meshes.size() == y.meshes.size());
    for (std::size_t i = 0; i < x.meshes.size(); ++i) {
      INFO("mesh " << i);
      CHECK(x.meshes[i].part == y.meshes[i].part);
      CHECK(x.meshes[i].source == y.meshes[i].source);
      CHECK(x.meshes[i].scale == y.meshes[i].scale);
      CHECK(x.meshes[i].mesh.vertices == y.meshes[i].mesh.vertices);
      CHECK(x.meshes[i].mesh.triangles == y.meshes[i].mesh.triangles);
      if (exact_poses) {
        CHECK(x.meshes[i].X_GP.matrix() == y.meshes[i].X_GP.matrix());
      } else {
        CHECK_ALL_CLOSE(x.meshes[i].X_GP.matrix(), y.meshes[i].X_GP.matrix(), kPoseTol);
      }
    }
  } else {
    const gripper::MultiFingerParams &x = a.hand, &y = b.hand;
    CHECK(x.name == y.name);
    CHECK(x.tip_radius == y.tip_radius);
    CHECK(x.link_radius == y.link_radius);
    CHECK(x.palm_size == y.palm_size);
    CHECK(x.palm_offset == y.palm_offset);
    REQUIRE(x.fingers.size() == y.fingers.size());
    for (std::size_t i = 0; i < x.fingers.size(); ++i) {
      INFO("finger " << i);
      CHECK(x.fingers[i].p_GOpen == y.fingers[i].p_GOpen);
      CHECK(x.fingers[i].p_GClosed == y.fingers[i].p_GClosed);
      CHECK(x.fingers[i].p_GBase == y.fingers[i].p_GBase);
    }
  }
}

/// The error ParseGripperYaml gives for `text` under the name "bad.yaml".
std::string YamlError(const std::string& text) {
  return InputErrorOf([&] { ParseGripperYaml(text, "bad.yaml", ""); });
}

/// A closed tetrahedron as ASCII STL, in millimetres (10 mm legs).
const char* kTetrahedronStl = R"(solid tet
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 10 0
  vertex 10 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 10 0 0
  vertex 0 0 10
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 10
  vertex 0 10 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 10 0 0
  vertex 0 10 0
  vertex 0 0 10
 endloop
endfacet
endsolid tet
)";

const char* kJawHead = "name: test\ntype: parallel_jaw\n";
const char* kHandHead = "name: test\ntype: multi_finger\n";

TEST_CASE("gripper config: each configs/grippers file equals its built-in") {
  for (const std::string& name : gripper::BuiltinGripperNames()) {
    INFO(name);
    const std::string path = grasp::testing::SourceFile("configs/grippers/" + name + ".yaml");
    REQUIRE(fs::exists(path));
    CheckSameGripper(LoadGripper(path), gripper::MakeBuiltinGripper(name));
  }
}

TEST_CASE("gripper config: built-in names load the built-ins") {
  for (const std::string& name : gripper::BuiltinGripperNames()) {
    INFO(name);
    CheckSameGripper(LoadGripper(name), gripper::MakeBuiltinGripper(name));
  }
}

TEST_CASE("gripper config: GripperToYaml round-trips every built-in exactly") {
  for (const std::string& name : gripper::BuiltinGripperNames()) {
    INFO(name);
    const gripper::Gripper gripper = gripper::MakeBuiltinGripper(name);
    const std::string yaml = GripperToYaml(gripper);
    INFO(yaml);
    CheckSameGripper(ParseGripperYaml(yaml, "roundtrip.yaml", ""), gripper);
  }
}

TEST_CASE("gripper config: GripperToYaml round-trips awkward names and numbers") {
  gripper::Gripper hand = gripper::MakeHand(5, 0.0937);
  hand.hand.name = "my hand: #1 \"quoted\"";
  hand.hand.tip_radius = 0.1 + 0.2;  // 0.30000000000000004
  hand.hand.fingers[1].p_GClosed = Eigen::Vector3d(1e-300, -3.5e-7, 1.0 / 3.0);
  CheckSameGripper(ParseGripperYaml(GripperToYaml(hand), "rt.yaml", ""), hand);

  gripper::Gripper jaw = gripper::MakePandaHand();
  jaw.jaw.name = "- dash";
  jaw.jaw.pad_width = std::nextafter(0.018, 1.0);
  CheckSameGripper(ParseGripperYaml(GripperToYaml(jaw), "rt.yaml", ""), jaw);

  gripper::Gripper number_name = gripper::MakeGenericJaw();
  number_name.jaw.name = "123";
  CheckSameGripper(ParseGripperYaml(GripperToYaml(number_name), "rt.yaml", ""), number_name);
}

TEST_CASE("gripper config: omitted jaw keys take the ParallelJawParams defaults") {
  const gripper::Gripper gripper = ParseGripperYaml("name: generic\ntype: parallel_jaw\n", "g", "");
  CheckSameGripper(gripper, gripper::MakeGenericJaw());
  const gripper::Gripper partial =
      ParseGripperYaml(std::string(kJawHead) + "max_opening: 0.07\n", "g", "");
  CHECK(partial.jaw.max_opening == 0.07);
  CHECK(partial.jaw.pad_width == gripper::ParallelJawParams{}.pad_width);
}

TEST_CASE("gripper config: listed and generated fingers") {
  // a list of fingers
  const gripper::Gripper listed = ParseGripperYaml(std::string(kHandHead) +
                                                       "fingers:\n"
                                                       "  - {open: [0.05, 0, 0], closed: [0.01, "
                                                       "0, 0], base: [0.02, 0, -0.05]}\n"
                                                       "  - {open: [0, 0.05, 0], closed: [0, 0, "
                                                       "0], base: [0, 0.02, -0.05]}\n"
                                                       "  - open: [0, -0.05, 0.01]\n"
                                                       "    closed: [0, 0, 0]\n"
                                                       "    base: [0, -0.02, -0.05]\n",
                                                   "h.yaml", "");
  REQUIRE(listed.hand.fingers.size() == 3);
  CHECK(listed.hand.fingers[0].p_GClosed == Eigen::Vector3d(0.01, 0, 0));
  CHECK(listed.hand.fingers[2].p_GOpen == Eigen::Vector3d(0, -0.05, 0.01));
  CHECK(listed.hand.tip_radius == gripper::MultiFingerParams{}.tip_radius);

  // generated: the default span, and the link roots follow a moved palm
  CheckSameGripper(
      ParseGripperYaml("name: hand4\ntype: multi_finger\nfingers: {count: 4}\n", "h.yaml", ""),
      gripper::MakeHand(4));
  const gripper::Gripper moved = ParseGripperYaml(
      std::string(kHandHead) + "palm_offset: 0.1\nfingers: {count: 3, span: 0.2}\n", "h.yaml", "");
  const gripper::Gripper expected = gripper::MakeHand(3, 0.2);
  CHECK(moved.hand.palm_size == expected.hand.palm_size);
  for (const gripper::FingerParams& finger : moved.hand.fingers) {
    CHECK(finger.p_GBase.z() == -0.1 + 0.5 * moved.hand.palm_size.z());
  }
}

TEST_CASE("gripper config: unknown keys are named with the allowed ones") {
  const std::string message = YamlError(std::string(kJawHead) + "pad_widht: 0.02\n");
  CheckMessage(message, {"bad.yaml", "pad_widht", "line 3", "unknown key", "allowed:", "pad_width",
                         "finger_length"});
  // a hand key in a jaw file
  CheckMessage(YamlError(std::string(kJawHead) + "tip_radius: 0.01\n"),
               {"bad.yaml", "tip_radius", "unknown key"});
  // nested
  CheckMessage(YamlError(std::string(kJawHead) +
                         "meshes:\n  - part: palm\n    file: a.stl\n    offset: [0, 0, 0]\n"),
               {"bad.yaml", "meshes[0].offset", "line 6", "unknown key", "rpy"});
  CheckMessage(YamlError(std::string(kHandHead) + "fingers: {count: 3, radius: 0.1}\n"),
               {"bad.yaml", "fingers.radius", "unknown key", "count, span"});
  CheckMessage(YamlError(std::string(kHandHead) +
                         "fingers:\n  - {open: [1, 0, 0], closed: [0, 0, 0], base: [0, 0, 0], "
                         "tip: 1}\n"),
               {"bad.yaml", "fingers[0].tip", "unknown key"});
  // repeated
  CheckMessage(YamlError(std::string(kJawHead) + "pad_width: 0.02\npad_width: 0.03\n"),
               {"bad.yaml", "pad_width", "line 4", "repeated"});
}

TEST_CASE("gripper config: wrong types name the key") {
  CheckMessage(YamlError(std::string(kJawHead) + "pad_width: [1, 2]\n"),
               {"bad.yaml", "pad_width", "line 3", "must be a number", "a list"});
  CheckMessage(YamlError(std::string(kJawHead) + "pad_width: wide\n"),
               {"bad.yaml", "pad_width", "must be a number", "'wide'"});
  for (const char* value : {".inf", "-.Inf", ".NaN", "inf", "nan"}) {
    CheckMessage(YamlError(std::string(kJawHead) + "pad_width: " + value + "\n"),
                 {"bad.yaml", "pad_width", "must be a finite number", value});
  }
  CheckMessage(YamlError(std::string(kJawHead) + "pad_width: 1e999\n"),
               {"bad.yaml", "pad_width", "must be a finite number", "'1e999'"});
  CheckMessage(YamlError(std::string(kJawHead) + "palm_size: 0.1\n"),
               {"bad.yaml", "palm_size", "list of 3 numbers", "'0.1'"});
  CheckMessage(YamlError(std::string(kJawHead) + "palm_size: [0.1, 0.2]\n"),
               {"bad.yaml", "palm_size", "list of 3 numbers", "a list of 2"});
  CheckMessage(YamlError(std::string(kJawHead) + "palm_size: [0.1, x, 0.2]\n"),
               {"bad.yaml", "palm_size[1]", "must be a number", "'x'"});
  CheckMessage(YamlError(std::string(kJawHead) + "meshes: palm.stl\n"),
               {"bad.yaml", "meshes", "list of meshes"});
  CheckMessage(YamlError(std::string(kJawHead) + "meshes:\n  - palm.stl\n"),
               {"bad.yaml", "meshes[0]", "must be a map"});
  CheckMessage(YamlError("name: [a, b]\ntype: parallel_jaw\n"),
               {"bad.yaml", "name", "must be a string"});
  CheckMessage(YamlError("name: x\ntype: {a: 1}\n"), {"bad.yaml", "type", "must be a string"});
  CheckMessage(YamlError(std::string(kHandHead) + "fingers: {count: 3.5}\n"),
               {"bad.yaml", "fingers.count", "integer", "'3.5'"});
  CheckMessage(YamlError(std::string(kHandHead) + "fingers: 3\n"),
               {"bad.yaml", "fingers", "list of fingers"});
  CheckMessage(YamlError(std::string(kHandHead) +
                         "fingers:\n  - {open: here, closed: [0, 0, 0], base: [0, 0, 0]}\n"),
               {"bad.yaml", "fingers[0].open", "list of 3 numbers"});
}

TEST_CASE("gripper config: a file that is one long scalar is quoted by its start, not whole") {
  // a URDF given as the gripper YAML parses as one multi-line scalar: the message once quoted
  // all of it (4 MB for a large URDF)
  std::string urdf = "<robot name=\"r\">\n";
  for (int i = 0; i < 2000; ++i) urdf += "  <link name=\"l" + std::to_string(i) + "\"/>\n";
  urdf += "</robot>\n";
  const std::string message = YamlError(urdf);
  CheckMessage(message, {"bad.yaml", "expected a map of gripper keys", "'<robot name=\"r\">"});
  CHECK(message.size() < 200);
  CHECK(message.find('\n') == std::string::npos);
  CheckMessage(YamlError(std::string(kJawHead) + "pad_width: " + std::string(100, 'w') + "\n"),
               {"bad.yaml", "pad_width", "must be a number", "'" + std::string(40, 'w') + "...'"});
}

TEST_CASE("gripper config: missing required keys") {
  CheckMessage(YamlError("type: parallel_jaw\npad_width: 0.02\n"),
               {"bad.yaml", "'name'", "missing"});
  CheckMessage(YamlError("name: x\npad_width: 0.02\n"),
               {"bad.yaml", "'type'", "missing", "parallel_jaw or multi_finger"});
  CheckMessage(YamlError(std::string(kHandHead) + "tip_radius: 0.01\n"),
               {"bad.yaml", "'fingers'", "missing"});
  CheckMessage(YamlError(std::string(kHandHead) + "fingers: {span: 0.1}\n"),
               {"bad.yaml", "fingers", "'count'", "missing"});
  CheckMessage(
      YamlError(std::string(kHandHead) + "fingers:\n  - {open: [1, 0, 0], closed: [0, 0, 0]}\n"),
      {"bad.yaml", "fingers[0]", "line 4", "'base'", "missing"});
  CheckMessage(YamlError(std::string(kJawHead) + "meshes:\n  - {file: a.stl}\n"),
               {"bad.yaml", "meshes[0]", "'part'", "missing"});
  CheckMessage(YamlError(std::string(kJawHead) + "meshes:\n  - {part: palm}\n"),
               {"bad.yaml", "meshes[0]", "'file'", "missing"});
}

TEST_CASE("gripper config: bad values") {
  CheckMessage(YamlError("name: x\ntype: robotiq\n"),
               {"bad.yaml", "type", "line 2", "'robotiq'", "parallel_jaw or multi_finger"});
  CheckMessage(YamlError(std::string(kJawHead) + "meshes:\n  - {part: thumb, file: a.stl}\n"),
               {"bad.yaml", "meshes[0].part", "line 4", "'thumb'", "palm, left_finger"});
  CheckMessage(YamlError(std::string(kJawHead) + "pad_width: -1\n"),
               {"bad.yaml", "gripper 'test'", "pad_width", "positive", "(got -1)"});
  CheckMessage(YamlError(std::string(kJawHead) + "palm_size: [0.1, 0, 0.1]\n"),
               {"bad.yaml", "palm_size[1]", "positive"});
  CheckMessage(YamlError(std::string(kHandHead) + "tip_radius: 0\nfingers: {count: 3}\n"),
               {"bad.yaml", "tip_radius", "positive"});
  CheckMessage(YamlError(std::string(kHandHead) + "fingers: {count: 6}\n"),
               {"bad.yaml", "fingers.count", "3, 4 or 5", "got 6"});
  CheckMessage(YamlError(std::string(kHandHead) + "fingers: {count: 3, span: -0.1}\n"),
               {"bad.yaml", "fingers.span", "positive"});
  CheckMessage(YamlError(std::string(kHandHead) +
                         "fingers:\n  - {open: [1, 0, 0], closed: [0, 0, 0], base: [0, 0, 0]}\n"),
               {"bad.yaml", "fingers", "3 to 5", "got 1"});
  CheckMessage(
      YamlError(std::string(kJawHead) + "meshes:\n  - {part: palm, file: a.stl, scale: 0}\n"),
      {"bad.yaml", "meshes[0].scale", "positive"});
}

TEST_CASE("gripper config: YAML syntax errors and odd documents") {
  CheckMessage(YamlError("name: test\ntype: parallel_jaw\npalm_size: [0.1, 0.2\n"),
               {"bad.yaml", "YAML syntax error", "line "});
  CheckMessage(YamlError(""), {"bad.yaml", "empty"});
  CheckMessage(YamlError("- a\n- b\n"), {"bad.yaml", "expected a map", "a list"});
  CheckMessage(YamlError("just text"), {"bad.yaml", "expected a map"});
}

TEST_CASE("gripper config: LoadGripper file errors") {
  ScratchDir dir;
  const std::string missing = dir.path("missing.yaml");
  CheckMessage(InputErrorOf([&] { LoadGripper(missing); }),
               {missing, "no such file", "generic, panda, hand3, hand4, hand5"});
  CheckMessage(InputErrorOf([&] { LoadGripper(dir.root()); }), {dir.root(), "directory"});
  const std::string bad = dir.Write("bad.yaml", std::string(kJawHead) + "pad_height: x\n");
  CheckMessage(InputErrorOf([&] { LoadGripper(bad); }), {bad, "pad_height", "line 3"});
}

TEST_CASE("gripper config: mesh files are loaded, scaled and posed") {
  ScratchDir dir;
  fs::create_directories(dir.path("meshes"));
  dir.Write("meshes/tet_mm.stl", kTetrahedronStl);
  const std::string yaml = dir.Write("g.yaml", std::string(kJawHead) +
                                                   "meshes:\n"
                                                   "  - part: left_finger\n"
                                                   "    file: meshes/tet_mm.stl\n"
                                                   "    scale: 0.001\n"
                                                   "    xyz: [0.01, 0.02, -0.03]\n"
                                                   "    rpy: [0.1, -0.2, 0.3]\n"
                                                   "  - part: palm\n"
                                                   "    file: meshes/tet_mm.stl\n");
  const gripper::Gripper gripper = LoadGripper(yaml);
  REQUIRE(gripper.jaw.meshes.size() == 2);
  const gripper::GripperMesh& finger = gripper.jaw.meshes[0];
  CHECK(finger.part == gripper::JawPart::kLeftFinger);
  CHECK(finger.scale == 0.001);
  CHECK(fs::path(finger.source).is_absolute());
  CHECK(fs::equivalent(finger.source, dir.path("meshes/tet_mm.stl")));
  CHECK(finger.mesh.num_triangles() == 4);
  CHECK(finger.mesh.vertices.maxCoeff() == 10.0 * 0.001);
  CHECK(finger.X_GP.translation() == Eigen::Vector3d(0.01, 0.02, -0.03));
  // roll about x, then pitch about y, then yaw about z, all fixed axes
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  CHECK_ALL_CLOSE(finger.X_GP.linear(), R, 1e-15);
  const gripper::GripperMesh& palm = gripper.jaw.meshes[1];
  CHECK(palm.part == gripper::JawPart::kPalm);
  CHECK(palm.scale == 1.0);
  CHECK(palm.X_GP.matrix() == Eigen::Matrix4d::Identity());
  CHECK(palm.mesh.vertices.maxCoeff() == 10.0);

  // written back and read from elsewhere: the same gripper (poses to rounding)
  const std::string text = GripperToYaml(gripper);
  INFO(text);
  CheckSameGripper(ParseGripperYaml(text, "written.yaml", "/"), gripper, false);

  // rotations near gimbal lock and by pi survive the roll-pitch-yaw trip
  gripper::Gripper turned = gripper;
  turned.jaw.meshes[0].X_GP.linear() =
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  turned.jaw.meshes[1].X_GP.linear() =
      Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CheckSameGripper(ParseGripperYaml(GripperToYaml(turned), "written.yaml", "/"), turned, false);
}

TEST_CASE("gripper config: a mesh file that does not load") {
  ScratchDir dir;
  const std::string yaml =
      dir.Write("g.yaml", std::string(kJawHead) + "meshes:\n  - {part: palm, file: nope.stl}\n");
  CheckMessage(InputErrorOf([&] { LoadGripper(yaml); }),
               {yaml, "meshes[0].file", "line 4", "nope.stl", "does not exist"});
  // a FIFO would block the read, a device never end (issue 25)
  const std::string fifo = dir.path("fifo.stl");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  for (const std::string& special : {fifo, std::string("/dev/zero")}) {
    const std::string bad = dir.Write(
        "f.yaml", std::string(kJawHead) + "meshes:\n  - {part: palm, file: " + special + "}\n");
    CheckMessage(InputErrorOf([&] { LoadGripper(bad); }),
                 {bad, "meshes[0].file", "mesh file '" + special + "' is not a regular file"});
  }
  dir.Write("empty.stl", "");
  const std::string empty =
      dir.Write("e.yaml", std::string(kJawHead) + "meshes:\n  - {part: palm, file: empty.stl}\n");
  CheckMessage(InputErrorOf([&] { LoadGripper(empty); }), {empty, "meshes[0].file", "empty.stl"});
}

TEST_CASE("gripper config: franka_hand_mesh.yaml holds the Franka collision meshes in meters") {
  GRASP_REQUIRE_SHARED(urdf, "grippers/franka_hand/franka_hand.urdf");
  const std::string config = grasp::testing::SourceFile("configs/grippers/franka_hand_mesh.yaml");
  // the config reaches the meshes by a path relative to the repository
  const fs::path relative = fs::path(config).parent_path() /
                            "../../../shared/grippers/franka_hand/meshes/collision/hand.stl";
  if (!fs::exists(relative)) {
    GRASP_SKIP("the shared folder is not beside the repository (" << relative.string() << ")");
  }
  const gripper::Gripper gripper = LoadGripper(config);
  CHECK(gripper.name() == "franka_hand_mesh");

  // the boxes are the panda's
  gripper::Gripper boxes = gripper;
  boxes.jaw.meshes.clear();
  boxes.jaw.name = "panda";
  CheckSameGripper(boxes, gripper::MakePandaHand());

  REQUIRE(gripper.jaw.meshes.size() == 3);
  CHECK(gripper.jaw.meshes[0].part == gripper::JawPart::kPalm);
  CHECK(gripper.jaw.meshes[1].part == gripper::JawPart::kLeftFinger);
  CHECK(gripper.jaw.meshes[2].part == gripper::JawPart::kRightFinger);
  std::vector<Points3> p_G;
  for (const gripper::GripperMesh& part : gripper.jaw.meshes) {
    INFO(part.source);
    CHECK(fs::path(part.source).is_absolute());
    REQUIRE(part.mesh.num_triangles() > 0);
    // in G at zero opening
    Points3 points = (part.mesh.vertices * part.X_GP.linear().transpose()).rowwise() +
                     part.X_GP.translation().transpose();
    // meters: a hand is well under 0.3 m
    const Eigen::RowVector3d extent = points.colwise().maxCoeff() - points.colwise().minCoeff();
    CHECK(extent.maxCoeff() < 0.3);
    CHECK(points.cwiseAbs().maxCoeff() < 0.3);
    p_G.push_back(points);
  }

  // the palm spans the flange (z_G = -0.1293 to -0.0374) and matches the palm box's footprint
  constexpr double kMeshTol = 1e-3;
  const Points3& palm = p_G[0];
  CHECK(std::abs(palm.col(2).minCoeff() - (-0.1293)) < kMeshTol);
  CHECK(std::abs(palm.col(0).maxCoeff() - 0.5 * gripper.jaw.palm_size.x()) < kMeshTol);
  CHECK(std::abs(palm.col(1).maxCoeff() - palm.col(1).minCoeff() - gripper.jaw.palm_size.y()) <
        kMeshTol);

  // finger inner faces on y_G = 0 at zero opening, fingers on their own side
  constexpr double kFaceTol = 1e-5;
  const Points3& left = p_G[1];
  const Points3& right = p_G[2];
  CHECK(std::abs(left.col(1).minCoeff()) < kFaceTol);
  CHECK(std::abs(right.col(1).maxCoeff()) < kFaceTol);
  // the pad face (the vertices on y_G = 0) is centred on z_G = 0 and ends at the box fingertip
  for (const Points3* finger : {&left, &right}) {
    double z_min = 1.0, z_max = -1.0;
    for (Eigen::Index i = 0; i < finger->rows(); ++i) {
      if (std::abs((*finger)(i, 1)) > kFaceTol) continue;
      z_min = std::min(z_min, (*finger)(i, 2));
      z_max = std::max(z_max, (*finger)(i, 2));
    }
    CHECK(std::abs(z_max - 0.5 * gripper.jaw.pad_height) < 1e-4);
    CHECK(std::abs(z_min + 0.5 * gripper.jaw.pad_height) < 1e-4);
    // the finger root on the joint plane, finger_length behind the fingertip
    CHECK(std::abs(finger->col(2).minCoeff() -
                   (0.5 * gripper.jaw.pad_height - gripper.jaw.finger_length)) < kMeshTol);
  }
}

TEST_CASE("gripper config: grip_force reads, defaults to 0 and round-trips") {
  CHECK(ParseGripperYaml(kJawHead, "g.yaml", "").grip_force == 0.0);
  const gripper::Gripper jaw =
      ParseGripperYaml(std::string(kJawHead) + "grip_force: 42.5\n", "g.yaml", "");
  CHECK(jaw.grip_force == 42.5);
  CHECK(ParseGripperYaml(GripperToYaml(jaw), "again.yaml", "").grip_force == 42.5);
  const gripper::Gripper hand = ParseGripperYaml(
      std::string(kHandHead) + "grip_force: 10\nfingers: {count: 3}\n", "h.yaml", "");
  CHECK(hand.grip_force == 10.0);
  CHECK(ParseGripperYaml(GripperToYaml(hand), "again.yaml", "").grip_force == 10.0);
  // the Panda's built-in and file agree on Franka's 70 N
  CHECK(gripper::MakePandaHand().grip_force == 70.0);
  CHECK(LoadGripper(grasp::testing::SourceFile("configs/grippers/panda.yaml")).grip_force == 70.0);
}

TEST_CASE("gripper config: bad grip_force values are rejected") {
  CheckMessage(YamlError(std::string(kJawHead) + "grip_force: -1\n"),
               {"bad.yaml", "grip_force", ">= 0", "(got -1)"});
  CheckMessage(YamlError(std::string(kJawHead) + "grip_force: .inf\n"),
               {"bad.yaml", "grip_force", "finite"});
  CheckMessage(YamlError(std::string(kJawHead) + "grip_force: strong\n"),
               {"bad.yaml", "grip_force", "number", "'strong'"});
  CheckMessage(YamlError(std::string(kHandHead) + "grip_force: [1]\nfingers: {count: 3}\n"),
               {"bad.yaml", "grip_force", "number"});
}

}  // namespace
}  // namespace grasp::io

// ---- URDF grippers

namespace grasp::io {
namespace {

/// Writes the slide jaw's URDF and YAML (with `yaml`'s text) into `dir`; returns the YAML path.
std::string WriteSlideJaw(const ScratchDir& dir, const std::string& yaml) {
  dir.Write("slide_jaw.urdf", grasp::testing::SlideJawUrdf());
  return dir.Write("slide.yaml", yaml);
}

TEST_CASE("URDF gripper config: names resolved, G placed, the jaw's pads and gap") {
  ScratchDir dir;
  const gripper::Gripper gripper = LoadGripper(WriteSlideJaw(dir, grasp::testing::SlideJawYaml()));
  REQUIRE(gripper.kinematic);
  const gripper::KinematicGripper& k = *gripper.kinematic;
  CHECK(gripper.kind == gripper::GripperKind::kParallelJaw);
  CHECK(gripper.name() == "slide");
  CHECK(gripper.grip_force == 50.0);
  CHECK(k.params.urdf == fs::path(dir.path("slide_jaw.urdf")).lexically_normal().string());
  CHECK(k.tree().links[k.params.root_link].name == "palm");
  CHECK(k.tree().links[k.params.tcp_link].name == "marker");
  // G at the palm's origin: marker 0.01 in front, the offset back
  CHECK_ALL_CLOSE(k.X_GR.matrix(), Eigen::Matrix4d::Identity(), kPoseTol);
  CHECK(k.tree().links[k.pads[0].link].name == "left");
  CHECK(gripper::MaxSpan(gripper) == Approx(0.08).margin(1e-12));
  CHECK(gripper.jaw.max_opening == Approx(0.08).margin(1e-12));
  REQUIRE(k.q_open.size() == 1);
  CHECK(k.q_open(0) == 0.04);
  CHECK(k.q_closed(0) == 0.0);
  // only planning's geometry unless asked: the left pad's visual box is always there
  CHECK(k.tree().links[k.pads[0].link].visuals.size() == 1);
}

TEST_CASE("URDF gripper config: GripperToYaml round-trips jaws and hands") {
  ScratchDir dir;
  dir.Write("hand.urdf", grasp::testing::HandUrdf());
  for (const std::string& path :
       {WriteSlideJaw(dir, grasp::testing::SlideJawYaml()),
        dir.Write("hand.yaml", grasp::testing::HandYaml("hand.urdf", "synergy")),
        dir.Write("hand_rpy.yaml", grasp::testing::HandYaml() + "root: palm\n")}) {
    INFO(path);
    const gripper::Gripper a = LoadGripper(path);
    const std::string yaml = GripperToYaml(a);
    INFO(yaml);
    const gripper::Gripper b = ParseGripperYaml(yaml, "again.yaml", "");
    REQUIRE(b.kinematic);
    const gripper::KinematicGripperParams &x = a.kinematic->params, &y = b.kinematic->params;
    CHECK(a.name() == b.name());
    CHECK(a.kind == b.kind);
    CHECK(a.grip_force == b.grip_force);
    CHECK(x.urdf == y.urdf);
    CHECK(x.root_link == y.root_link);
    CHECK(x.tcp_link == y.tcp_link);
    CHECK_ALL_CLOSE(x.X_LG.matrix(), y.X_LG.matrix(), kPoseTol);
    REQUIRE(x.joints.size() == y.joints.size());
    for (std::size_t i = 0; i < x.joints.size(); ++i) {
      CHECK(x.joints[i].joint == y.joints[i].joint);
      CHECK(x.joints[i].open == y.joints[i].open);
      CHECK(x.joints[i].closed == y.joints[i].closed);
    }
    CHECK(x.contact_links == y.contact_links);
    CHECK(x.closing == y.closing);
    // and the text is a fixed point
    CHECK(GripperToYaml(b) == yaml);
  }
  const gripper::Gripper hand = LoadGripper(dir.path("hand.yaml"));
  CHECK(hand.kinematic->params.closing == gripper::HandClosing::kSynergy);
  CHECK(hand.kinematic->fingers.size() == 3);
}

TEST_CASE("URDF gripper config: bad input is one line naming the file and the element") {
  ScratchDir dir;
  dir.Write("slide_jaw.urdf", grasp::testing::SlideJawUrdf());
  dir.Write("hand.urdf", grasp::testing::HandUrdf());
  const std::string jaw = grasp::testing::SlideJawYaml();
  auto replace = [](std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
  };
  auto error = [&](const std::string& yaml) {
    return InputErrorOf([&] { LoadGripper(dir.Write("bad.yaml", yaml)); });
  };
  const std::string bad = dir.path("bad.yaml");

  // the URDF: missing, unparsable, a missing mesh, a mimic of a missing joint, a loop
  CheckMessage(error(replace(jaw, "slide_jaw.urdf", "absent.urdf")),
               {bad, "urdf (line 3)", "URDF file", "absent.urdf' does not exist"});
  dir.Write("broken.urdf", "<robot name=\"r\"><link name=\"a\">\n</robot>\n");
  CheckMessage(error(replace(jaw, "slide_jaw.urdf", "broken.urdf")),
               {bad, "urdf", "broken.urdf:2", "XML error"});
  dir.Write("mesh.urdf", replace(grasp::testing::SlideJawUrdf(), "<box size=\"0.06 0.14 0.02\"/>",
                                 "<mesh filename=\"meshes/palm.stl\"/>"));
  CheckMessage(error(replace(jaw, "slide_jaw.urdf", "mesh.urdf")),
               {bad, "urdf", "link 'palm'", "meshes/palm.stl", "file not found"});
  dir.Write("ghost.urdf", replace(grasp::testing::SlideJawUrdf(), "<mimic joint=\"left_slide\"/>",
                                  "<mimic joint=\"ghost\"/>"));
  CheckMessage(error(replace(jaw, "slide_jaw.urdf", "ghost.urdf")),
               {bad, "urdf", "joint 'right_slide'", "mimics joint 'ghost'"});
  dir.Write("loop.urdf", replace(grasp::testing::SlideJawUrdf(), "</robot>",
                                 "  <joint name=\"extra\" type=\"fixed\"><parent link=\"right\"/>"
                                 "<child link=\"left\"/></joint>\n</robot>"));
  CheckMessage(error(replace(jaw, "slide_jaw.urdf", "loop.urdf")),
               {bad, "urdf", "joint 'extra'", "loop in the kinematic tree"});

  // names the URDF lacks
  CheckMessage(error(replace(jaw, "[left, right]", "[left, nope]")),
               {bad, "contact_links[1]", "no link 'nope'", "its links: palm, left, right, marker"});
  CheckMessage(error(replace(jaw, "link: marker", "link: nope")),
               {bad, "tcp.link", "no link 'nope'"});
  CheckMessage(error(replace(jaw, "root: palm", "root: nope")), {bad, "root", "no link 'nope'"});
  CheckMessage(error(replace(jaw, "name: left_slide", "name: nope")),
               {bad, "joints[0].name", "no joint 'nope'", "its joints: left_slide"});
  CheckMessage(error(replace(jaw, "name: left_slide", "name: right_slide")),
               {bad, "joints[0].name", "mimics 'left_slide'"});
  CheckMessage(error(replace(jaw, "name: left_slide", "name: marker_joint")),
               {bad, "joints[0].name", "is fixed"});

  // values outside the limits, a gripper that cannot open, G on a moving link
  CheckMessage(error(replace(jaw, "open: 0.04", "open: 0.05")),
               {bad, "joints[0].open", "0.05 is outside the limits [0, 0.04]", "slide_jaw.urdf"});
  CheckMessage(error(replace(jaw, "open: 0.04", "open: 0")), {bad, "cannot open to any width"});
  CheckMessage(error(replace(jaw, "link: marker", "link: left")),
               {bad, "slide_jaw.urdf", "tcp link 'left' moves with joint 'left_slide'"});

  // the schema: box keys with a URDF, closing for a jaw, a bad closing, a missing key
  CheckMessage(error(jaw + "max_opening: 0.1\n"), {bad, "max_opening", "unknown key"});
  CheckMessage(error(jaw + "closing: synergy\n"), {bad, "closing", "unknown key"});
  CheckMessage(error(replace(grasp::testing::HandYaml(), "closing: independent", "closing: maybe")),
               {bad, "closing", "unknown closing 'maybe'"});
  CheckMessage(error(replace(jaw, "contact_links: [left, right]\n", "")),
               {bad, "contact_links", "missing"});
}

TEST_CASE("URDF gripper config: the shipped URDF configs load", "[shared]") {
  GRASP_REQUIRE_SHARED(robotiq, "grippers/robotiq_2f85/robotiq_2f85.urdf");
  struct Case {
    const char* file;
    gripper::GripperKind kind;
    int actuated, non_fixed, fingers;
  };
  for (const Case& c :
       {Case{"configs/grippers/robotiq_2f85.yaml", gripper::GripperKind::kParallelJaw, 1, 6, 0},
        Case{"configs/grippers/franka_hand_urdf.yaml", gripper::GripperKind::kParallelJaw, 1, 2, 0},
        Case{"configs/grippers/allegro_right.yaml", gripper::GripperKind::kMultiFinger, 16, 16,
             4}}) {
    INFO(c.file);
    const gripper::Gripper gripper = LoadGripper(grasp::testing::SourceFile(c.file));
    REQUIRE(gripper.kinematic);
    const gripper::KinematicGripper& k = *gripper.kinematic;
    CHECK(gripper.kind == c.kind);
    CHECK(k.tree().num_actuated() == c.actuated);
    CHECK(static_cast<int>(gripper::NonFixedJoints(k.tree()).size()) == c.non_fixed);
    CHECK(static_cast<int>(k.fingers.size()) == c.fingers);
    CHECK(k.warnings.empty());
  }
  // the Robotiq opens to 86 mm between its pads, the Franka to 80 mm
  CHECK(gripper::MaxSpan(LoadGripper(grasp::testing::SourceFile(
            "configs/grippers/robotiq_2f85.yaml"))) == Approx(0.0860).margin(1e-4));
  CHECK(gripper::MaxSpan(LoadGripper(grasp::testing::SourceFile(
            "configs/grippers/franka_hand_urdf.yaml"))) == Approx(0.08).margin(1e-5));
}

TEST_CASE("gripper YAML units: millimetres and centimetres give the meter gripper") {
  const gripper::Gripper jaw_m = ParseGripperYaml(
      "name: j\ntype: parallel_jaw\nmax_opening: 0.085\npad_width: 0.022\npad_height: 0.0375\n"
      "finger_thickness: 0.008\nfinger_length: 0.06\npalm_size: [0.05, 0.15, 0.04]\n",
      "m.yaml", "");
  const gripper::Gripper jaw_mm = ParseGripperYaml(
      "name: j\ntype: parallel_jaw\nunits: mm\nmax_opening: 85\npad_width: 22\n"
      "pad_height: 37.5\nfinger_thickness: 8\nfinger_length: 60\npalm_size: [50, 150, 40]\n",
      "mm.yaml", "");
  // x mm is 0.001 x m: equal up to the rounding of the product
  constexpr double kTol = 1e-15;
  CHECK(jaw_mm.jaw.max_opening == Approx(jaw_m.jaw.max_opening).margin(kTol));
  CHECK(jaw_mm.jaw.pad_width == Approx(jaw_m.jaw.pad_width).margin(kTol));
  CHECK(jaw_mm.jaw.pad_height == Approx(jaw_m.jaw.pad_height).margin(kTol));
  CHECK(jaw_mm.jaw.finger_thickness == Approx(jaw_m.jaw.finger_thickness).margin(kTol));
  CHECK(jaw_mm.jaw.finger_length == Approx(jaw_m.jaw.finger_length).margin(kTol));
  CHECK_ALL_CLOSE(jaw_mm.jaw.palm_size, jaw_m.jaw.palm_size, kTol);

  const gripper::Gripper hand_m = ParseGripperYaml(
      "name: h\ntype: multi_finger\ntip_radius: 0.01\nfingers: {count: 4, span: 0.15}\n", "m.yaml",
      "");
  const gripper::Gripper hand_cm = ParseGripperYaml(
      "name: h\ntype: multi_finger\nunits: cm\ntip_radius: 1\nfingers: {count: 4, span: 15}\n",
      "cm.yaml", "");
  CHECK(hand_cm.hand.tip_radius == Approx(hand_m.hand.tip_radius).margin(kTol));
  REQUIRE(hand_cm.hand.fingers.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK_ALL_CLOSE(hand_cm.hand.fingers[i].p_GOpen, hand_m.hand.fingers[i].p_GOpen, kTol);
    CHECK_ALL_CLOSE(hand_cm.hand.fingers[i].p_GClosed, hand_m.hand.fingers[i].p_GClosed, kTol);
  }
  const gripper::Gripper listed_mm = ParseGripperYaml(
      "name: h\ntype: multi_finger\nunits: mm\nfingers:\n"
      "  - {open: [60, 0, 0], closed: [5, 0, 0], base: [40, 0, -80]}\n"
      "  - {open: [-30, 52, 0], closed: [-2.5, 4.33, 0], base: [-20, 34.6, -80]}\n"
      "  - {open: [-30, -52, 0], closed: [-2.5, -4.33, 0], base: [-20, -34.6, -80]}\n",
      "listed.yaml", "");
  CHECK_ALL_CLOSE(listed_mm.hand.fingers[0].p_GOpen, Eigen::Vector3d(0.06, 0, 0), kTol);
  CHECK_ALL_CLOSE(listed_mm.hand.fingers[2].p_GBase, Eigen::Vector3d(-0.02, -0.0346, -0.08), kTol);
}

TEST_CASE("gripper YAML units: sizes outside 1 mm .. 1 m need a units key") {
  // an 85 mm gripper written in millimetres without saying so
  CheckMessage(InputErrorOf([] {
                 ParseGripperYaml("name: j\ntype: parallel_jaw\nmax_opening: 85\n", "j.yaml", "");
               }),
               {"j.yaml", "max_opening", "85", "outside 1 mm .. 1 m", "units: mm"});
  CheckMessage(InputErrorOf([] {
                 ParseGripperYaml("name: h\ntype: multi_finger\nfingers: {count: 3, span: 150}\n",
                                  "h.yaml", "");
               }),
               {"h.yaml", "fingers", "span", "outside 1 mm .. 1 m", "units: mm"});
  CheckMessage(InputErrorOf([] {
                 ParseGripperYaml("name: j\ntype: parallel_jaw\nmax_opening: 0.0005\n", "t.yaml",
                                  "");
               }),
               {"t.yaml", "max_opening", "outside 1 mm .. 1 m"});
  // said: a 2 m jaw in meters and an 85 mm jaw in millimetres are read
  CHECK(ParseGripperYaml("name: j\ntype: parallel_jaw\nunits: m\nmax_opening: 2\n", "big.yaml", "")
            .jaw.max_opening == 2.0);
  CHECK(ParseGripperYaml("name: j\ntype: parallel_jaw\nunits: mm\nmax_opening: 85\n", "j.yaml", "")
            .jaw.max_opening == Approx(0.085).margin(1e-15));
  // an unknown unit names the key
  CheckMessage(InputErrorOf([] {
                 ParseGripperYaml("name: j\ntype: parallel_jaw\nunits: inch\n", "u.yaml", "");
               }),
               {"u.yaml", "units", "inch", "m, cm or mm"});
  // the shipped box grippers are within 1 mm .. 1 m without units
  for (const char* name : {"generic", "panda", "hand3", "hand4", "hand5"}) {
    INFO(name);
    CHECK_NOTHROW(
        LoadGripper(grasp::testing::SourceFile(std::string("configs/grippers/") + name + ".yaml")));
  }
}

}  // namespace
}  // namespace grasp::io
