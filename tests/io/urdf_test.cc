#include "io/urdf.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/collada_fixtures.h"
#include "geometry/shapes.h"
#include "gripper/collision.h"
#include "gripper/forward_kinematics.h"
#include "gripper/tree_collision.h"
#include "test_common.h"

namespace grasp::io {
namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using gripper::KinematicTree;

/// Poses composed from the URDF's numbers: round-off only.
constexpr double kTol = 1e-12;
/// assimp stores coordinates as floats: relative error of a vertex read from a file.
constexpr double kFloatTol = 1e-6;
/// m: the visual and the collision mesh of one part are different tessellations of it; their
/// bounding boxes agree to this (a wrong up axis would move them by centimetres).
constexpr double kSamePart = 2e-3;

const char* const kRobotiq = "grippers/robotiq_2f85/robotiq_2f85.urdf";
const char* const kFranka = "grippers/franka_hand/franka_hand.urdf";
const char* const kAllegro = "grippers/allegro_hand/allegro_hand_right.urdf";

/// A temporary directory removed with the object.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/grasp_urdf_XXXXXX";
    path_ = mkdtemp(pattern);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  /// Writes `text` to `name` (folders created) and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const fs::path path = fs::path(path_) / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// The tree read from `path`, or the error message; nothing may be printed.
struct Attempt {
  std::optional<KinematicTree> tree;
  std::string error;
};
Attempt ReadQuietly(const std::string& path, const UrdfReadParams& params = {}) {
  Attempt attempt;
  const std::string printed = testing::CaptureOutput([&] {
    try {
      attempt.tree = ReadUrdf(path, params);
    } catch (const InputError& e) {
      attempt.error = e.what();
    }
  });
  INFO(path << ": " << attempt.error);
  CHECK(printed.empty());
  return attempt;
}

/// The text of a file.
std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// 1-based line of the first occurrence of `needle` in `text` (0 when absent).
int LineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

/// URDF's <origin xyz rpy>: translation, then R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d Origin(double x, double y, double z, double roll = 0.0, double pitch = 0.0,
                         double yaw = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

/// A rotation by `angle` about a coordinate axis (0 = x, 1 = y, 2 = z).
Eigen::Isometry3d Turn(int axis, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
  return X;
}

/// The link poses of `tree` at the actuated values given by name.
std::vector<Eigen::Isometry3d> PosesAt(const KinematicTree& tree,
                                       const std::vector<std::pair<std::string, double>>& values) {
  return gripper::ComputeLinkPoses(
      tree, gripper::JointValuesFromActuated(tree, gripper::ActuatedValuesFromNames(tree, values)));
}

/// Bounding box (min, max) of a mesh's vertices.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Bounds(const geometry::TriangleMesh& mesh) {
  return {mesh.vertices.colwise().minCoeff().transpose(),
          mesh.vertices.colwise().maxCoeff().transpose()};
}

/// The first mesh geometry of a link's collisions or visuals.
const gripper::LinkGeometry& FirstMesh(const std::vector<gripper::LinkGeometry>& geometries) {
  for (const gripper::LinkGeometry& g : geometries) {
    if (g.kind == gripper::GeometryKind::kMesh) return g;
  }
  FAIL("no mesh geometry");
  return geometries.front();
}

// ---------------------------------------------------------------------------------------------
// Robotiq 2F-85

/// The Robotiq's pad link origins in the base frame B, composed by hand from the URDF's joint
/// origins (rpy as Rz Ry Rx) and axes (all x): finger_joint q, the outer finger fixed to the
/// outer knuckle, the inner finger joint at -q (mimic -1), the pad fixed to the inner finger.
/// The right side mirrors the left with yaw 0 instead of pi and y = +0.0306011.
Eigen::Isometry3d RobotiqPadByHand(bool left, double q) {
  const double pi = 3.141592653589793;
  const Eigen::Isometry3d knuckle =
      left ? Origin(0, -0.0306011, 0.054904, 0, 0, pi) : Origin(0, 0.0306011, 0.054904, 0, 0, 0);
  return knuckle * Turn(0, q)                        // finger_joint / right_outer_knuckle_joint
         * Origin(0, 0.0315, -0.0041)                // *_outer_finger_joint (fixed)
         * Origin(0, 0.0061, 0.0471) * Turn(0, -q)   // *_inner_finger_joint, mimic -1
         * Origin(0, -0.0220203446692936, 0.03242);  // *_inner_finger_pad_joint (fixed)
}

TEST_CASE("Robotiq 2F-85: the pad centres follow the chain of joint origins", "[urdf][shared]") {
  GRASP_REQUIRE_SHARED(path, kRobotiq);
  const Attempt attempt = ReadQuietly(path, {false});
  REQUIRE(attempt.tree);
  const KinematicTree& tree = *attempt.tree;
  const int left = gripper::LinkIndex(tree, "left_inner_finger_pad");
  const int right = gripper::LinkIndex(tree, "right_inner_finger_pad");
  for (double q : {0.0, 0.4, 0.8}) {
    INFO("finger_joint " << q);
    const std::vector<Eigen::Isometry3d> X_BL = PosesAt(tree, {{"finger_joint", q}});
    CHECK_ALL_CLOSE(X_BL[left].matrix(), RobotiqPadByHand(true, q).matrix(), kTol);
    CHECK_ALL_CLOSE(X_BL[right].matrix(), RobotiqPadByHand(false, q).matrix(), kTol);

    // closed form: the outer knuckle turns the vector (0, 0.0315 + 0.0061, -0.0041 + 0.0471)
    // by q, the inner finger turns back by -q, so the pads translate without turning
    const double c = std::cos(q), s = std::sin(q);
    const double y = 0.0306011 + 0.0376 * c - 0.043 * s - 0.0220203446692936;
    const double z = 0.054904 + 0.0376 * s + 0.043 * c + 0.03242;
    CHECK_ALL_CLOSE(X_BL[left].translation(), Eigen::Vector3d(0, -y, z), kTol);
    CHECK_ALL_CLOSE(X_BL[right].translation(), Eigen::Vector3d(0, y, z), kTol);
    CHECK_ALL_CLOSE(X_BL[left].linear(), Turn(2, M_PI).linear(), kTol);
    CHECK_ALL_CLOSE(X_BL[right].linear(), Eigen::Matrix3d::Identity(), kTol);
  }
  // at 0 by hand: y = 0.0306011 + 0.0376 - 0.0220203446692936, z = 0.054904 + 0.043 + 0.03242
  const std::vector<Eigen::Isometry3d> X_BL = PosesAt(tree, {{"finger_joint", 0.0}});
  CHECK_ALL_CLOSE(X_BL[right].translation(), Eigen::Vector3d(0, 0.0461807553307064, 0.130324),
                  kTol);
}

/// The gap between the Robotiq's pads at finger_joint q, m: the pad collision boxes posed by the
/// forward kinematics, the left pad's largest y_B corner to the right pad's smallest (the pads
/// stay parallel to the base, so these are their inner faces and the gap is exact).
double RobotiqPadGap(const KinematicTree& tree, double q) {
  const std::vector<Eigen::Isometry3d> X_BL = PosesAt(tree, {{"finger_joint", q}});
  double left_inner = -std::numeric_limits<double>::infinity();
  double right_inner = std::numeric_limits<double>::infinity();
  for (const bool left : {true, false}) {
    const int link =
        gripper::LinkIndex(tree, left ? "left_inner_finger_pad" : "right_inner_finger_pad");
    REQUIRE(tree.links[link].collisions.size() == 1);
    const gripper::LinkGeometry& box = tree.links[link].collisions[0];
    REQUIRE(box.kind == gripper::GeometryKind::kBox);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_S(corner & 1 ? 0.5 : -0.5, corner & 2 ? 0.5 : -0.5,
                                corner & 4 ? 0.5 : -0.5);
      const double y = (X_BL[link] * box.X_LS * p_S.cwiseProduct(box.size)).y();
      if (left) left_inner = std::max(left_inner, y);
      if (!left) right_inner = std::min(right_inner, y);
    }
  }
  return right_inner - left_inner;
}

TEST_CASE("Robotiq 2F-85: the pad gap closes monotonically from about 85 mm to about 0",
          "[urdf][shared]") {
  GRASP_REQUIRE_SHARED(path, kRobotiq);
  const Attempt attempt = ReadQuietly(path, {false});
  REQUIRE(attempt.tree);
  double previous = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 80; ++i) {
    const double q = 0.01 * i;
    const double gap = RobotiqPadGap(*attempt.tree, q);
    INFO("finger_joint " << q << ": gap " << gap);
    CHECK(gap < previous);
    previous = gap;
  }
  // open: twice the pad centre's y (above) less the 6.35 mm pad thickness
  const double open = RobotiqPadGap(*attempt.tree, 0.0);
  CHECK(open == Approx(2 * 0.0461807553307064 - 0.00635).margin(kTol));
  CHECK(open > 0.084);
  CHECK(open < 0.088);
  const double closed = RobotiqPadGap(*attempt.tree, 0.8);
  CHECK(closed > 0.0);
  CHECK(closed < 0.003);
}

TEST_CASE("Robotiq 2F-85: five mimic joints follow finger_joint, whose limits are checked",
          "[urdf][shared]") {
  GRASP_REQUIRE_SHARED(path, kRobotiq);
  const Attempt attempt = ReadQuietly(path, {false});
  REQUIRE(attempt.tree);
  const KinematicTree& tree = *attempt.tree;
  REQUIRE(tree.num_actuated() == 1);
  CHECK(tree.joints[tree.actuated[0]].name == "finger_joint");
  // the URDF's mimic elements: joint, multiplier (offsets are 0)
  const std::vector<std::pair<std::string, double>> mimics = {{"left_inner_knuckle_joint", 1.0},
                                                              {"left_inner_finger_joint", -1.0},
                                                              {"right_outer_knuckle_joint", 1.0},
                                                              {"right_inner_knuckle_joint", 1.0},
                                                              {"right_inner_finger_joint", -1.0}};
  int count = 0;
  for (const gripper::Joint& joint : tree.joints) count += joint.mimic ? 1 : 0;
  CHECK(count == 5);
  for (double q : {0.0, 0.37, 0.8}) {
    Eigen::VectorXd q_a(1);
    q_a << q;
    const Eigen::VectorXd values = gripper::JointValuesFromActuated(tree, q_a);
    for (const auto& [name, multiplier] : mimics) {
      const gripper::Joint& joint = tree.joints[gripper::JointIndex(tree, name)];
      REQUIRE(joint.mimic);
      CHECK(joint.mimic->joint == "finger_joint");
      CHECK(joint.mimic->multiplier == multiplier);
      CHECK(joint.mimic->offset == 0.0);
      CHECK(values(gripper::JointIndex(tree, name)) == multiplier * q);
    }
  }

  // finger_joint is limited to [0, 0.8]; the message names the file, line and joint
  const int line = LineOf(ReadText(path), "<joint name=\"finger_joint\"");
  Eigen::VectorXd q_a(1);
  for (double q : {0.0, 0.8}) {
    q_a << q;
    CHECK_NOTHROW(gripper::CheckJointLimits(tree, q_a));
  }
  q_a << 0.9;
  CHECK_THROWS_WITH(gripper::CheckJointLimits(tree, q_a),
                    path + ":" + std::to_string(line) +
                        ": joint 'finger_joint': value 0.9 rad is outside its limits [0, 0.8]");
  q_a << -0.1;
  CHECK_THROWS_WITH(gripper::CheckJointLimits(tree, q_a),
                    Contains("joint 'finger_joint': value -0.1 rad is outside"));
}

TEST_CASE("Robotiq 2F-85 and Franka hand: meshes in meters, visual and collision aligned",
          "[urdf][shared]") {
  GRASP_REQUIRE_SHARED(robotiq_path, kRobotiq);
  const Attempt robotiq = ReadQuietly(robotiq_path);
  REQUIRE(robotiq.tree);
  // knuckles and fingers: millimetre COLLADA files with scale 0.001 (collision Y_UP, visual
  // mostly Z_UP): a few centimetres each, the visual mesh where the collision mesh is
  for (const char* name : {"left_outer_knuckle", "left_outer_finger", "left_inner_finger",
                           "left_inner_knuckle", "right_inner_finger"}) {
    INFO(name);
    const gripper::Link& link = robotiq.tree->links[gripper::LinkIndex(*robotiq.tree, name)];
    const gripper::LinkGeometry& collision = FirstMesh(link.collisions);
    const gripper::LinkGeometry& visual = FirstMesh(link.visuals);
    CHECK_ALL_CLOSE(collision.scale, Eigen::Vector3d::Constant(0.001), 0.0);
    CHECK_THAT(collision.source, Contains("/meshes/collision/"));
    CHECK_THAT(collision.source, Contains(".dae"));
    const auto [lo, hi] = Bounds(*collision.mesh);
    const Eigen::Vector3d size = hi - lo;
    CHECK(size.minCoeff() > 0.01);
    CHECK(size.maxCoeff() < 0.06);
    const auto [visual_lo, visual_hi] = Bounds(*visual.mesh);
    CHECK_ALL_CLOSE(visual_lo, lo, kSamePart);
    CHECK_ALL_CLOSE(visual_hi, hi, kSamePart);
  }
  // the base: a metre STL for collision, a millimetre Z_UP COLLADA file for the visual
  const gripper::Link& base = robotiq.tree->links[robotiq.tree->root];
  CHECK(base.name == "robotiq_arg2f_base_link");
  CHECK_ALL_CLOSE(FirstMesh(base.collisions).scale, Eigen::Vector3d::Ones(), 0.0);
  const auto [base_lo, base_hi] = Bounds(*FirstMesh(base.collisions).mesh);
  const auto [base_visual_lo, base_visual_hi] = Bounds(*FirstMesh(base.visuals).mesh);
  CHECK_ALL_CLOSE(base_visual_lo, base_lo, kSamePart);
  CHECK_ALL_CLOSE(base_visual_hi, base_hi, kSamePart);
  CHECK((base_hi - base_lo).maxCoeff() < 0.1);
  // left and right share one mesh
  const auto& trees = *robotiq.tree;
  CHECK(FirstMesh(trees.links[gripper::LinkIndex(trees, "left_inner_finger")].collisions).mesh ==
        FirstMesh(trees.links[gripper::LinkIndex(trees, "right_inner_finger")].collisions).mesh);

  GRASP_REQUIRE_SHARED(franka_path, kFranka);
  const Attempt franka = ReadQuietly(franka_path);
  REQUIRE(franka.tree);
  // binary STL in meters for collision, COLLADA meter=1 Z_UP for the visuals
  for (const char* name : {"panda_hand", "panda_leftfinger"}) {
    INFO(name);
    const gripper::Link& link = franka.tree->links[gripper::LinkIndex(*franka.tree, name)];
    const auto [lo, hi] = Bounds(*FirstMesh(link.collisions).mesh);
    const auto [visual_lo, visual_hi] = Bounds(*FirstMesh(link.visuals).mesh);
    CHECK_ALL_CLOSE(visual_lo, lo, kSamePart);
    CHECK_ALL_CLOSE(visual_hi, hi, kSamePart);
    CHECK((hi - lo).minCoeff() > 0.02);
    CHECK((hi - lo).maxCoeff() < 0.21);
  }
}

TEST_CASE("Robotiq 2F-85: collision shapes at a joint vector agree with the kinematics",
          "[urdf][shared]") {
  GRASP_REQUIRE_SHARED(path, kRobotiq);
  const Attempt attempt = ReadQuietly(path, {false});
  REQUIRE(attempt.tree);
  const gripper::TreeCollisionModel model = gripper::BuildTreeCollisionModel(*attempt.tree);
  const KinematicTree& tree = model.tree;
  // one shape per collision element (9 meshes and 2 pad boxes), one BVH per distinct file
  std::set<std::string> files;
  std::size_t elements = 0;
  for (const gripper::Link& link : tree.links) {
    for (const gripper::LinkGeometry& geometry : link.collisions) {
      ++elements;
      if (geometry.kind == gripper::GeometryKind::kMesh) files.insert(geometry.source);
    }
  }
  CHECK(elements == 11);
  CHECK(model.shapes.size() == elements);
  CHECK(model.meshes.size() == files.size());
  CHECK(files.size() == 5);

  // the pads' shapes are the hand-composed pad poses (the box origins are the identity)
  const Eigen::Isometry3d X_GB = Origin(0.01, -0.02, 0.3, 0.1, -0.2, 0.3);
  Eigen::VectorXd q_a(1);
  q_a << 0.5;
  const std::vector<gripper::CollisionShape> shapes = gripper::CollisionShapesAt(model, q_a, X_GB);
  int pads = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const std::string& name = tree.links[model.shapes[i].link].name;
    if (name != "left_inner_finger_pad" && name != "right_inner_finger_pad") continue;
    ++pads;
    CHECK(shapes[i].kind == gripper::ShapeKind::kBox);
    CHECK_ALL_CLOSE(shapes[i].size, Eigen::Vector3d(0.022, 0.00635, 0.0375), 0.0);
    const bool left = name == "left_inner_finger_pad";
    CHECK_ALL_CLOSE(shapes[i].X_GS.matrix(), (X_GB * RobotiqPadByHand(left, 0.5)).matrix(), kTol);
  }
  CHECK(pads == 2);

  // a 50 mm cube centred between the pads: clear of the open gripper, squeezed when closed
  const gripper::ObjectCollider cube(geometry::MakeBox(Eigen::Vector3d::Constant(0.05)));
  const Eigen::Isometry3d X_OB = Origin(0.0, 0.0, -0.13);  // pad centres at z_B = 0.130 open
  q_a << 0.0;
  CHECK(cube.FirstCollision(gripper::CollisionShapesAt(model, q_a), X_OB) == -1);
  q_a << 0.8;
  const std::vector<gripper::CollisionShape> closed = gripper::CollisionShapesAt(model, q_a);
  const int hit = cube.FirstCollision(closed, X_OB);
  REQUIRE(hit >= 0);
  CHECK(closed[hit].label != tree.root);
  // both pads reach into the cube
  for (std::size_t i = 0; i < closed.size(); ++i) {
    const std::string& name = tree.links[closed[i].label].name;
    if (name.find("inner_finger_pad") == std::string::npos) continue;
    INFO(name);
    CHECK(cube.FirstCollision({closed[i]}, X_OB) == 0);
  }
}

// ---------------------------------------------------------------------------------------------
// Allegro hand and Franka hand

TEST_CASE("Allegro hand: the index fingertip follows its chain at zero and at the limits",
          "[urdf][shared]") {
  GRASP_REQUIRE_SHARED(path, kAllegro);
  const Attempt attempt = ReadQuietly(path, {false});
  REQUIRE(attempt.tree);
  const KinematicTree& tree = *attempt.tree;
  CHECK(tree.num_actuated() == 16);
  const int tip = gripper::LinkIndex(tree, "link_3.0_tip");
  REQUIRE(tree.links[tip].collisions.size() == 1);
  CHECK(tree.links[tip].collisions[0].kind == gripper::GeometryKind::kSphere);
  CHECK(tree.links[tip].collisions[0].size.x() == 0.012);

  // index finger: joint_0.0 about z, joints 1.0, 2.0, 3.0 about y, a fixed tip
  struct Case {
    const char* name;
    double q0, q1, q2, q3;
  };
  for (const Case& c : {Case{"zero", 0, 0, 0, 0}, Case{"lower", -0.47, -0.196, -0.174, -0.227},
                        Case{"upper", 0.47, 1.61, 1.709, 1.618}}) {
    INFO(c.name);
    const std::vector<std::pair<std::string, double>> values = {
        {"joint_0.0", c.q0}, {"joint_1.0", c.q1}, {"joint_2.0", c.q2}, {"joint_3.0", c.q3}};
    const Eigen::VectorXd q_a = gripper::ActuatedValuesFromNames(tree, values);
    CHECK(gripper::FirstJointOutsideLimits(tree, q_a) == -1);
    const Eigen::Isometry3d by_hand = Origin(0, 0.0435, -0.001542, -0.08726646255) * Turn(2, c.q0) *
                                      Origin(0, 0, 0.0164) * Turn(1, c.q1) * Origin(0, 0, 0.054) *
                                      Turn(1, c.q2) * Origin(0, 0, 0.0384) * Turn(1, c.q3) *
                                      Origin(0, 0, 0.0267);
    const std::vector<Eigen::Isometry3d> X_BL = PosesAt(tree, values);
    CHECK_ALL_CLOSE(X_BL[tip].matrix(), by_hand.matrix(), kTol);
  }
  // at zero: 0.1355 m of finger straight along z, tilted by -5 degrees about x
  const std::vector<Eigen::Isometry3d> X_BL = PosesAt(tree, {});
  const double a = -0.08726646255, length = 0.0164 + 0.054 + 0.0384 + 0.0267;
  CHECK_ALL_CLOSE(
      X_BL[tip].translation(),
      Eigen::Vector3d(0, 0.0435 - length * std::sin(a), -0.001542 + length * std::cos(a)), kTol);
}

TEST_CASE("Franka hand: the fingers slide apart by the finger joint each", "[urdf][shared]") {
  GRASP_REQUIRE_SHARED(path, kFranka);
  const Attempt attempt = ReadQuietly(path, {false});
  REQUIRE(attempt.tree);
  const KinematicTree& tree = *attempt.tree;
  REQUIRE(tree.num_actuated() == 1);
  CHECK(tree.joints[tree.actuated[0]].name == "panda_finger_joint1");
  for (double q : {0.0, 0.013, 0.04}) {
    const std::vector<Eigen::Isometry3d> X_HL = PosesAt(tree, {{"panda_finger_joint1", q}});
    CHECK_ALL_CLOSE(X_HL[gripper::LinkIndex(tree, "panda_leftfinger")].translation(),
                    Eigen::Vector3d(0, q, 0.0584), kTol);
    // panda_finger_joint2 mimics joint1 (multiplier 1) along -y
    CHECK_ALL_CLOSE(X_HL[gripper::LinkIndex(tree, "panda_rightfinger")].translation(),
                    Eigen::Vector3d(0, -q, 0.0584), kTol);
    CHECK_ALL_CLOSE(X_HL[gripper::LinkIndex(tree, "panda_hand_tcp")].translation(),
                    Eigen::Vector3d(0, 0, 0.1034), kTol);
  }
  // the right finger's geometry is turned by pi about z
  const gripper::Link& right = tree.links[gripper::LinkIndex(tree, "panda_rightfinger")];
  CHECK_ALL_CLOSE(right.collisions[0].X_LS.linear(), Turn(2, 3.14159265359).linear(), kTol);
}

// ---------------------------------------------------------------------------------------------
// small files written by the tests

/// A COLLADA file of one triangle with the given <unit meter> and <up_axis>.
using grasp::testing::Collada;

/// A one-link URDF whose link has `geometry` as collision.
std::string OneLink(const std::string& geometry) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"one\">\n  <link name=\"body\">\n"
         "    <collision>\n      <geometry>" +
         geometry + "</geometry>\n    </collision>\n  </link>\n</robot>\n";
}

TEST_CASE("COLLADA meshes: the unit applies, the up axis does not, the URDF scale on top",
          "[urdf]") {
  TempDir dir;
  // centimetres, Z_UP: assimp's default would turn (x, y, z) into (x, z, -y)
  dir.Write("meshes/tri.dae", Collada("0.01", "Z_UP", "1 2 3 4 5 6 7 8 10"));
  const std::string path =
      dir.Write("one.urdf", OneLink("<mesh filename=\"meshes/tri.dae\" scale=\"2 3 4\"/>"));
  const Attempt attempt = ReadQuietly(path);
  REQUIRE(attempt.tree);
  const gripper::LinkGeometry& mesh = attempt.tree->links[0].collisions[0];
  REQUIRE(mesh.mesh);
  REQUIRE(mesh.mesh->num_vertices() == 3);
  CHECK(mesh.source == (fs::path(dir.path()) / "meshes/tri.dae").string());
  const std::vector<Eigen::Vector3d> raw = {{1, 2, 3}, {4, 5, 6}, {7, 8, 10}};
  const Eigen::Vector3d scale(2, 3, 4);
  for (int v = 0; v < 3; ++v) {
    INFO("vertex " << v);
    const Eigen::Vector3d expected = 0.01 * raw[v].cwiseProduct(scale);
    CHECK_ALL_CLOSE(mesh.mesh->vertices.row(v).transpose(), expected, kFloatTol);
  }
}

TEST_CASE("a mirroring scale keeps the triangles facing out", "[urdf]") {
  TempDir dir;
  // a unit cube as OBJ, counter-clockwise from outside
  std::string obj;
  for (int i = 0; i < 8; ++i) {
    obj += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " +
           std::to_string((i >> 2) & 1) + "\n";
  }
  obj +=
      "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\n"
      "f 2 4 8\nf 2 8 6\n";
  dir.Write("cube.obj", obj);
  // the signed volume (divergence theorem) is +1 for outward-facing triangles
  auto volume = [](const geometry::TriangleMesh& m) {
    double v = 0.0;
    for (int f = 0; f < m.num_triangles(); ++f) {
      const Eigen::Vector3d a = m.vertices.row(m.triangles(f, 0)).transpose();
      const Eigen::Vector3d b = m.vertices.row(m.triangles(f, 1)).transpose();
      const Eigen::Vector3d c = m.vertices.row(m.triangles(f, 2)).transpose();
      v += a.dot(b.cross(c)) / 6.0;
    }
    return v;
  };
  for (const char* scale : {"1 1 1", "-1 1 1", "2 -0.5 3", "-1 -1 -1"}) {
    INFO(scale);
    const std::string path = dir.Write(
        "cube.urdf", OneLink(std::string("<mesh filename=\"cube.obj\" scale=\"") + scale + "\"/>"));
    const Attempt attempt = ReadQuietly(path);
    REQUIRE(attempt.tree);
    const gripper::LinkGeometry& mesh = attempt.tree->links[0].collisions[0];
    CHECK(volume(*mesh.mesh) == Approx(std::abs(mesh.scale.prod())).epsilon(kFloatTol));
  }
}

TEST_CASE("a mimic of a mimic, declared first, is read and applied", "[urdf]") {
  TempDir dir;
  const std::string path = dir.Write("chain.urdf", R"(<?xml version="1.0"?>
<robot name="chain">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="j3" type="prismatic">
    <parent link="c"/><child link="d"/><axis xyz="0 0 2"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j2" multiplier="-0.5" offset="0.2"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="b"/><child link="c"/><origin xyz="0 0 0.1" rpy="0 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="2" offset="0.1"/>
  </joint>
  <joint name="j1" type="continuous">
    <parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
  </joint>
</robot>
)");
  const Attempt attempt = ReadQuietly(path);
  REQUIRE(attempt.tree);
  const KinematicTree& tree = *attempt.tree;
  // file order is kept
  CHECK(tree.joints[0].name == "j3");
  CHECK(tree.links[3].name == "d");
  CHECK(tree.joints[0].line == 4);
  CHECK(tree.links[0].line == 3);
  REQUIRE(tree.num_actuated() == 1);
  CHECK(tree.joints[tree.actuated[0]].name == "j1");
  CHECK_ALL_CLOSE(tree.joints[0].axis_J, Eigen::Vector3d::UnitZ(), kTol);
  CHECK(tree.joints[1].axis_J == Eigen::Vector3d::UnitX());  // URDF's default axis
  Eigen::VectorXd q_a(1);
  q_a << 0.3;
  const Eigen::VectorXd q = gripper::JointValuesFromActuated(tree, q_a);
  CHECK(q(2) == 0.3);
  CHECK(q(1) == Approx(2 * 0.3 + 0.1).margin(kTol));
  CHECK(q(0) == Approx(-0.5 * (2 * 0.3 + 0.1) + 0.2).margin(kTol));
}

TEST_CASE("box, sphere and cylinder geometry with origins", "[urdf]") {
  TempDir dir;
  const std::string path = dir.Write("shapes.urdf", R"(<?xml version="1.0"?>
<robot name="shapes">
  <link name="body">
    <collision><origin xyz="1 2 3" rpy="0 0 1.5707963267948966"/>
      <geometry><box size="0.1 0.2 0.3"/></geometry></collision>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0 0 -1" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.02" length="0.4"/></geometry></collision>
    <visual><geometry><cylinder radius="0.03" length="0.5"/></geometry></visual>
  </link>
</robot>
)");
  const Attempt attempt = ReadQuietly(path);
  REQUIRE(attempt.tree);
  const gripper::Link& body = attempt.tree->links[0];
  REQUIRE(body.collisions.size() == 3);
  REQUIRE(body.visuals.size() == 1);
  CHECK(body.collisions[0].kind == gripper::GeometryKind::kBox);
  CHECK_ALL_CLOSE(body.collisions[0].size, Eigen::Vector3d(0.1, 0.2, 0.3), 0.0);
  CHECK_ALL_CLOSE(body.collisions[0].X_LS.matrix(), Origin(1, 2, 3, 0, 0, M_PI / 2).matrix(), kTol);
  CHECK(body.collisions[1].kind == gripper::GeometryKind::kSphere);
  CHECK(body.collisions[1].size.x() == 0.05);
  CHECK(body.collisions[2].kind == gripper::GeometryKind::kCylinder);
  CHECK_ALL_CLOSE(body.collisions[2].size, Eigen::Vector3d(0.02, 0.4, 0.0), 0.0);
  CHECK_ALL_CLOSE(body.collisions[2].X_LS.matrix(), Origin(0, 0, -1, M_PI / 2).matrix(), kTol);
  CHECK(body.visuals[0].kind == gripper::GeometryKind::kCylinder);
  // and the cylinder becomes an FCL cylinder shape
  const gripper::TreeCollisionModel model = gripper::BuildTreeCollisionModel(*attempt.tree);
  const std::vector<gripper::CollisionShape> shapes =
      gripper::CollisionShapesAt(model, Eigen::VectorXd(0));
  REQUIRE(shapes.size() == 3);
  CHECK(shapes[2].kind == gripper::ShapeKind::kCylinder);
  CHECK_ALL_CLOSE(shapes[2].X_GS.matrix(), Origin(0, 0, -1, M_PI / 2).matrix(), kTol);
}

TEST_CASE("mesh references resolve against the URDF's folder", "[urdf]") {
  const std::string dir = "/data/robots/pkg/urdf";
  // package://: the enclosing package, a package folder beside the URDF, its content beside it
  CHECK(UrdfResourceCandidates("package://pkg/meshes/a.dae", dir) ==
        std::vector<std::string>{"/data/robots/pkg/meshes/a.dae",
                                 "/data/robots/pkg/urdf/pkg/meshes/a.dae",
                                 "/data/robots/pkg/urdf/meshes/a.dae"});
  CHECK(UrdfResourceCandidates("package://other/meshes/a.dae", dir) ==
        std::vector<std::string>{"/data/robots/pkg/urdf/other/meshes/a.dae",
                                 "/data/robots/pkg/urdf/meshes/a.dae"});
  CHECK(
      UrdfResourceCandidates("package://urdf/x/../b.stl", dir) ==
      std::vector<std::string>{"/data/robots/pkg/urdf/b.stl", "/data/robots/pkg/urdf/urdf/b.stl"});
  // file://, absolute and relative paths
  CHECK(UrdfResourceCandidates("file:///abs/m.stl", dir) == std::vector<std::string>{"/abs/m.stl"});
  CHECK(UrdfResourceCandidates("file://rel/m.stl", dir) ==
        std::vector<std::string>{"/data/robots/pkg/urdf/rel/m.stl"});
  CHECK(UrdfResourceCandidates("/abs/m.stl", dir) == std::vector<std::string>{"/abs/m.stl"});
  CHECK(UrdfResourceCandidates("../meshes/m.stl", dir) ==
        std::vector<std::string>{"/data/robots/pkg/meshes/m.stl"});
  // not a file reference
  CHECK(UrdfResourceCandidates("http://example.com/m.stl", dir).empty());
  CHECK(UrdfResourceCandidates("model://m/meshes/m.stl", dir).empty());
  CHECK(UrdfResourceCandidates("package://pkg", dir).empty());
  CHECK(UrdfResourceCandidates("", dir).empty());
}

// ---------------------------------------------------------------------------------------------
// bad input

/// A two-link URDF; `joint_extra` goes inside the joint, `extra` after it.
std::string TwoLinks(const std::string& joint_extra = "", const std::string& extra = "",
                     const std::string& type = "revolute") {
  return "<?xml version=\"1.0\"?>\n<robot name=\"two\">\n  <link name=\"a\"/>\n"
         "  <link name=\"b\"/>\n  <joint name=\"j\" type=\"" +
         type +
         "\">\n    <parent link=\"a\"/>\n    <child link=\"b\"/>\n"
         "    <limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n" +
         joint_extra + "  </joint>\n" + extra + "</robot>\n";
}

/// `text` with the first `from` replaced by `to`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST_CASE("bad URDFs: one line naming the file and the element, nothing printed", "[urdf]") {
  TempDir dir;
  const std::string d = dir.path();
  dir.Write("meshes/garbage.stl", "this is not an STL file at all\n");
  struct Case {
    const char* name;
    std::string text;
    std::string expected;  ///< the message after "PATH"
  };
  const std::vector<Case> cases = {
      {"xml syntax", "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n",
       ":4:1: XML error: Error reading end tag."},
      {"not a robot", "<?xml version=\"1.0\"?>\n<gripper/>\n",
       ": invalid URDF: Could not find the 'robot' element in the xml file"},
      {"revolute without limits",
       "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute\">"
       "<parent link=\"a\"/><child link=\"b\"/></joint></robot>",
       ": invalid URDF: Joint [j] is of type REVOLUTE but it does not specify limits; joint xml "
       "is not initialized correctly"},
      {"malformed box", OneLink("<box size=\"1 2\"/>"),
       ": invalid URDF: Parser found 2 elements but 3 expected while parsing vector [1 2]; Could "
       "not parse collision element for Link [body]"},
      {"missing child link", Replace(TwoLinks(), "child link=\"b\"", "child link=\"c\""),
       ": invalid URDF: Failed to build tree: child link [c] of joint [j] not found"},
      {"missing mesh", OneLink("<mesh filename=\"meshes/none.stl\"/>"),
       ":3: link 'body': collision mesh 'meshes/none.stl': file not found (looked for " + d +
           "/meshes/none.stl)"},
      {"missing package mesh", OneLink("<mesh filename=\"package://pkg/meshes/none.stl\"/>"),
       ":3: link 'body': collision mesh 'package://pkg/meshes/none.stl': file not found (looked "
       "for " +
           d + "/pkg/meshes/none.stl, " + d + "/meshes/none.stl)"},
      {"unreadable mesh", OneLink("<mesh filename=\"meshes/garbage.stl\"/>"),
       ":3: link 'body': collision mesh 'meshes/garbage.stl': " + d +
           "/meshes/garbage.stl: cannot read"},
      {"unsupported reference", OneLink("<mesh filename=\"http://example.com/m.stl\"/>"),
       ":3: link 'body': collision mesh 'http://example.com/m.stl': unsupported reference "
       "(package://, file:// or a path expected)"},
      {"zero scale", OneLink("<mesh filename=\"meshes/garbage.stl\" scale=\"1 0 1\"/>"),
       ":3: link 'body': collision mesh 'meshes/garbage.stl': scale must be 3 finite non-zero "
       "numbers, got 1 0 1"},
      {"mimic of a missing joint", TwoLinks("    <mimic joint=\"zz\"/>\n"),
       ":5: joint 'j': it mimics joint 'zz', which the tree lacks"},
      {"loop: a link with two parents",
       TwoLinks("",
                "  <joint name=\"k\" type=\"fixed\">\n    <parent link=\"a\"/>\n"
                "    <child link=\"b\"/>\n  </joint>\n"),
       ":10: joint 'k': link 'b' is already the child of joint 'j': a link has one parent, so "
       "the joints form a loop in the kinematic tree"},
      {"loop: no root",
       TwoLinks("",
                "  <joint name=\"k\" type=\"fixed\">\n    <parent link=\"b\"/>\n"
                "    <child link=\"a\"/>\n  </joint>\n"),
       ": invalid URDF: Failed to find root link: No root link found. The robot xml is not a "
       "valid tree. (every link is a joint's child: the joints form a loop in the kinematic "
       "tree)"},
      {"planar joint", TwoLinks("", "", "planar"),
       ":5: joint 'j': type is not supported (revolute, continuous, prismatic or fixed)"},
      {"zero axis", TwoLinks("    <axis xyz=\"0 0 0\"/>\n"),
       ":5: joint 'j': its axis must be a finite non-zero vector, got 0 0 0"},
      {"inverted limits", Replace(TwoLinks(), "upper=\"1\"", "upper=\"-1\""),
       ":5: joint 'j': limits must be finite with lower <= upper, got [0, -1]"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string path = dir.Write("bad.urdf", c.text);
    const Attempt attempt = ReadQuietly(path);
    CHECK_FALSE(attempt.tree);
    if (c.expected.find("cannot read") != std::string::npos) {
      CHECK_THAT(attempt.error, StartsWith(path + c.expected));
    } else {
      CHECK(attempt.error == path + c.expected);
    }
    CHECK(attempt.error.find('\n') == std::string::npos);
  }

  // the file itself
  CHECK(ReadQuietly(d + "/absent.urdf").error ==
        "URDF file '" + d + "/absent.urdf' does not exist");
  CHECK(ReadQuietly(d + "/meshes").error == "URDF file '" + d + "/meshes' is a directory");
  // a good file still reads after all that (urdfdom's logger was restored each time)
  CHECK(ReadQuietly(dir.Write("good.urdf", TwoLinks())).tree);
}

/// A third link `c` on a prismatic joint `k` after TwoLinks' `j`, with `joint_extra` in `k`.
std::string ThreeLinks(const std::string& joint_extra) {
  return TwoLinks("",
                  "  <link name=\"c\"/>\n  <joint name=\"k\" type=\"prismatic\">\n"
                  "    <parent link=\"b\"/>\n    <child link=\"c\"/>\n"
                  "    <limit lower=\"0\" upper=\"0.1\" effort=\"1\" velocity=\"1\"/>\n" +
                      joint_extra + "  </joint>\n");
}

TEST_CASE("hostile URDFs: deep nesting and huge numbers are one line, before any parser or ray",
          "[urdf][hostile]") {
  TempDir dir;
  const std::string d = dir.path();
  struct Case {
    const char* name;
    std::string text;
    std::string expected;  ///< part of the message after "PATH"
  };
  // 50,000 nested elements (150 KB) overflowed the stack in tinyxml: SIGSEGV
  std::string deep = "<robot name=\"r\">\n<link name=\"a\"/>\n";
  for (int i = 0; i < 50000; ++i) deep += "<g>";
  for (int i = 0; i < 50000; ++i) deep += "</g>";
  deep += "\n</robot>\n";
  // quoted '>', comments and CDATA do not count; a URDF of 100 levels still parses
  std::string nested = "<robot name=\"r\" a=\"x>y\">\n<!-- <g><g> -->\n<link name=\"a\"/>";
  for (int i = 0; i < kMaxUrdfDepth - 1; ++i) nested += "<g b='>'>";
  nested += "<![CDATA[<g><g>]]>";
  for (int i = 0; i < kMaxUrdfDepth - 1; ++i) nested += "</g>";
  nested += "\n</robot>\n";
  CHECK(ReadQuietly(dir.Write("nested.urdf", nested)).tree);
  std::string one_more = nested;
  one_more.insert(one_more.find("<![CDATA["), "<g/><g>x</g><g>");
  one_more.insert(one_more.find("\n</robot>"), "</g>");

  const std::vector<Case> cases = {
      {"50,000 nested elements", deep, ":3: XML elements nest deeper than 100 levels"},
      {"101 nested elements", one_more, ":3: XML elements nest deeper than 100 levels"},
      // 1e20 aborted inside Embree (ray.valid())
      {"joint origin 1e20",
       Replace(TwoLinks(), "<parent", "<origin xyz=\"1e20 0 0.0584\"/>\n    <parent"),
       ":5: joint 'j': its origin 1e+20 0 0.0584 is too far (at most 1000 m in magnitude)"},
      {"geometry origin 1e5",
       OneLink("<box size=\"1 1 1\"/></geometry><origin xyz=\"0 1e5 0\"/><geometry>"),
       "collision box origin 0 100000 0 is too far"},
      {"box 1e4 m", OneLink("<box size=\"1 1e4 1\"/>"), "collision box size 10000 m is too large"},
      {"limits 1e20", Replace(TwoLinks(), "upper=\"1\"", "upper=\"1e20\""),
       ":5: joint 'j': limits [0, 1e+20] are too large (at most 1000 rad in magnitude)"},
      {"mimic multiplier 1e40", ThreeLinks("    <mimic joint=\"j\" multiplier=\"1e40\"/>\n"),
       ":11: joint 'k': its mimic multiplier 1e+40 or offset 0 is too large (at most 1000000 and "
       "1000 in magnitude)"},
      {"mimic offset -1e4", ThreeLinks("    <mimic joint=\"j\" offset=\"-1e4\"/>\n"),
       ":11: joint 'k': its mimic multiplier 1 or offset -10000 is too large"},
      {"mimic travel 1e6 m", ThreeLinks("    <mimic joint=\"j\" multiplier=\"1e6\"/>\n"),
       ":11: joint 'k': its mimic moves it up to 1000000 m (at most 1000 m in magnitude)"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string path = dir.Write("bad.urdf", c.text);
    const Attempt attempt = ReadQuietly(path);
    CHECK_FALSE(attempt.tree);
    CHECK_THAT(attempt.error, StartsWith(path) && Contains(c.expected));
    CHECK(attempt.error.find('\n') == std::string::npos);
  }
  // a millimetre mesh without its scale times 1000
  dir.Write("tri.dae", Collada("1", "Y_UP", "0 0 0 85 0 0 0 85 0"));
  const std::string scaled =
      dir.Write("scaled.urdf", OneLink("<mesh filename=\"tri.dae\" scale=\"1000 1000 1000\"/>"));
  CHECK_THAT(ReadQuietly(scaled).error,
             Contains("collision mesh '" + d + "/tri.dae' has a vertex 85000 m from its origin"));
  CHECK(ReadQuietly(dir.Write("unscaled.urdf", OneLink("<mesh filename=\"tri.dae\"/>"))).tree);
}

TEST_CASE("hostile URDFs: FIFOs, devices and directories are refused without reading them",
          "[urdf][hostile]") {
  TempDir dir;
  const std::string d = dir.path();
  const std::string fifo = d + "/fifo";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  // a FIFO hung forever, /dev/zero read until memory ran out
  CHECK(ReadQuietly(fifo).error ==
        "URDF file '" + fifo + "' is not a regular file (a FIFO, a device or a socket)");
  CHECK(ReadQuietly("/dev/zero").error ==
        "URDF file '/dev/zero' is not a regular file (a FIFO, a device or a socket)");
  // a URDF over 16 MiB
  const std::string big = dir.Write("big.urdf", TwoLinks() + std::string(kMaxUrdfBytes, ' '));
  CHECK(ReadQuietly(big).error == "URDF file '" + big + "' is larger than 16 MiB");
  // meshes: a FIFO, a device and a directory were "file not found" or read forever
  dir.Write("meshes/x.txt", "");
  for (const std::string& mesh : {fifo, std::string("/dev/zero"), d + "/meshes"}) {
    INFO(mesh);
    const std::string path = dir.Write("m.urdf", OneLink("<mesh filename=\"" + mesh + "\"/>"));
    const std::string problem =
        mesh == d + "/meshes" ? "' is a directory" : "' is not a regular file";
    CHECK_THAT(ReadQuietly(path).error, StartsWith(path + ":3: link 'body': collision mesh '" +
                                                   mesh + "': mesh file '" + mesh + problem));
  }
}

TEST_CASE("names the URDF lacks are errors naming the file and the element", "[urdf]") {
  TempDir dir;
  const std::string path = dir.Write("two.urdf", TwoLinks());
  const Attempt attempt = ReadQuietly(path);
  REQUIRE(attempt.tree);
  CHECK_THROWS_WITH(gripper::LinkIndex(*attempt.tree, "tcp"),
                    path + ": link 'tcp': no such link (the links are a, b)");
  CHECK_THROWS_WITH(gripper::ActuatedValuesFromNames(*attempt.tree, {{"k", 0.5}}),
                    path + ": joint 'k': no such joint (the joints are j)");
  Eigen::VectorXd q_a(1);
  q_a << 1.5;
  CHECK_THROWS_WITH(gripper::CheckJointLimits(*attempt.tree, q_a),
                    path + ":5: joint 'j': value 1.5 rad is outside its limits [0, 1]");
}

TEST_CASE("visual meshes can be left unread", "[urdf]") {
  TempDir dir;
  dir.Write("tri.dae", Collada("1", "Y_UP", "0 0 0 1 0 0 0 1 0"));
  const std::string path =
      dir.Write("v.urdf",
                "<robot name=\"v\"><link name=\"a\"><visual><geometry><mesh filename=\"tri.dae\"/>"
                "</geometry></visual><collision><geometry><mesh filename=\"tri.dae\"/></geometry>"
                "</collision></link></robot>");
  const Attempt skipped = ReadQuietly(path, {false});
  REQUIRE(skipped.tree);
  CHECK(skipped.tree->links[0].visuals[0].mesh == nullptr);
  CHECK(skipped.tree->links[0].visuals[0].source == (fs::path(dir.path()) / "tri.dae").string());
  CHECK(skipped.tree->links[0].collisions[0].mesh != nullptr);
  const Attempt read = ReadQuietly(path);
  REQUIRE(read.tree);
  // the same file at the same scale is read once
  CHECK(read.tree->links[0].visuals[0].mesh == read.tree->links[0].collisions[0].mesh);
}

}  // namespace
}  // namespace grasp::io
