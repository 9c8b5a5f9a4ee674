#include "gripper/kinematic_tree.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinematic_fixtures.h"
#include "test_common.h"

namespace grasp::gripper {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using testing::MakeJoint;
using testing::MakeLink;
using testing::Mimic;
using testing::PlanarArm;

constexpr double kTol = 1e-15;

/// Position of `value` in `order` (order.size() when absent).
std::size_t PositionOf(const std::vector<int>& order, int value) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), value) - order.begin());
}

/// The message BuildKinematicTree throws for `tree` ("" when it does not throw).
std::string BuildError(KinematicTree tree) {
  try {
    BuildKinematicTree(std::move(tree));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("BuildKinematicTree indexes, orders and normalises", "[kinematic_tree]") {
  const KinematicTree tree = BuildKinematicTree(PlanarArm());
  // links: tip, lower, base, upper; joints: tip_joint, slide, shoulder
  CHECK(tree.root == 2);
  CHECK(tree.links[tree.root].parent_joint == -1);
  CHECK(tree.links[3].parent_joint == 2);  // upper <- shoulder
  CHECK(tree.links[1].parent_joint == 1);  // lower <- slide
  CHECK(tree.links[0].parent_joint == 0);  // tip <- tip_joint
  CHECK(tree.joints[1].parent == 3);
  CHECK(tree.joints[1].child == 1);

  // every joint once, each after the joint of its parent link
  REQUIRE(tree.joint_order.size() == 3);
  for (int j = 0; j < tree.num_joints(); ++j) {
    const int before = tree.links[tree.joints[j].parent].parent_joint;
    CHECK(PositionOf(tree.joint_order, j) < tree.joint_order.size());
    if (before >= 0) CHECK(PositionOf(tree.joint_order, before) < PositionOf(tree.joint_order, j));
  }

  // actuated: the moving joints without a mimic, in joints order
  CHECK(tree.actuated == std::vector<int>{1, 2});
  CHECK(tree.mimic_order.empty());
  // the slide's axis (2, 0, 0) becomes a unit vector; the fixed joint's limits are 0
  CHECK_ALL_CLOSE(tree.joints[1].axis_J, Eigen::Vector3d::UnitX(), kTol);
  CHECK(tree.joints[0].lower == 0.0);
  CHECK(tree.joints[0].upper == 0.0);
}

TEST_CASE("continuous joints have no limits, mimics of mimics are ordered", "[kinematic_tree]") {
  KinematicTree tree;
  tree.source = "chain.urdf";
  tree.links = {MakeLink("a"), MakeLink("b"), MakeLink("c"), MakeLink("d")};
  tree.joints = {MakeJoint("third", JointType::kRevolute, "c", "d"),
                 MakeJoint("second", JointType::kRevolute, "b", "c"),
                 MakeJoint("first", JointType::kContinuous, "a", "b")};
  // third follows second, which follows first: declared before the joints they follow
  tree.joints[0].mimic = Mimic("second", 2.0, 0.1);
  tree.joints[1].mimic = Mimic("first", -1.0, 0.0);
  const KinematicTree built = BuildKinematicTree(tree);
  CHECK(built.joints[2].lower == -std::numeric_limits<double>::infinity());
  CHECK(built.joints[2].upper == std::numeric_limits<double>::infinity());
  CHECK(built.actuated == std::vector<int>{2});
  CHECK(built.joints[0].mimic->index == 1);
  CHECK(built.joints[1].mimic->index == 2);
  CHECK(built.mimic_order == std::vector<int>{1, 0});
}

TEST_CASE("BuildKinematicTree rejects bad trees with one line naming the element",
          "[kinematic_tree]") {
  using JT = JointType;
  // each case: a change to the arm, and what the message must contain
  struct Case {
    const char* name;
    std::function<void(KinematicTree*)> change;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"no links",
       [](KinematicTree* t) {
         t->links.clear();
         t->joints.clear();
       },
       {"no links"}},
      {"unnamed link", [](KinematicTree* t) { t->links[1].name = ""; }, {"link 1 has no name"}},
      {"repeated link",
       [](KinematicTree* t) { t->links[1].name = "tip"; },
       {"link 'tip'", "two links"}},
      {"repeated joint",
       [](KinematicTree* t) { t->joints[1].name = "shoulder"; },
       {"joint 'shoulder'", "two joints"}},
      {"missing parent",
       [](KinematicTree* t) { t->joints[1].parent_link = "elbow"; },
       {"joint 'slide'", "parent link 'elbow'"}},
      {"missing child",
       [](KinematicTree* t) { t->joints[1].child_link = "hand"; },
       {"joint 'slide'", "child link 'hand'"}},
      {"self loop",
       [](KinematicTree* t) { t->joints[1].child_link = "upper"; },
       {"joint 'slide'", "both its parent and its child"}},
      {"two parents",
       [](KinematicTree* t) {
         t->joints.push_back(MakeJoint("extra", JT::kFixed, "base", "lower"));
       },
       {"joint 'extra'", "already the child of joint 'slide'", "loop"}},
      {"a cycle away from the root",
       [](KinematicTree* t) {
         t->links.push_back(MakeLink("p"));
         t->links.push_back(MakeLink("q"));
         t->joints.push_back(MakeJoint("pq", JT::kFixed, "p", "q"));
         t->joints.push_back(MakeJoint("qp", JT::kFixed, "q", "p"));
       },
       {"joint 'pq'", "not reachable from the root link 'base'", "loop"}},
      {"every link a child",
       [](KinematicTree* t) { t->joints.push_back(MakeJoint("close", JT::kFixed, "tip", "base")); },
       {"every link is a joint's child", "loop"}},
      {"two roots",
       [](KinematicTree* t) { t->links.push_back(MakeLink("stray")); },
       {"2 links are no joint's child (base, stray)", "one root"}},
      {"zero axis",
       [](KinematicTree* t) { t->joints[2].axis_J.setZero(); },
       {"joint 'shoulder'", "axis must be a finite non-zero vector"}},
      {"nan axis",
       [](KinematicTree* t) { t->joints[1].axis_J.y() = std::nan(""); },
       {"joint 'slide'", "axis"}},
      {"inverted limits",
       [](KinematicTree* t) { t->joints[2].lower = 3.0; },
       {"joint 'shoulder'", "lower <= upper", "[3, 2]"}},
      {"infinite limit",
       [](KinematicTree* t) { t->joints[1].upper = std::numeric_limits<double>::infinity(); },
       {"joint 'slide'", "finite"}},
      {"scaled origin",
       [](KinematicTree* t) { t->joints[0].X_PJ.linear() *= 2.0; },
       {"joint 'tip_joint'", "origin is not a finite rigid motion"}},
      {"mimic of a missing joint",
       [](KinematicTree* t) { t->joints[1].mimic = Mimic("elbow", 1, 0); },
       {"joint 'slide'", "mimics joint 'elbow', which the tree lacks"}},
      {"mimic of itself",
       [](KinematicTree* t) { t->joints[1].mimic = Mimic("slide", 1, 0); },
       {"joint 'slide'", "mimics itself"}},
      {"mimic of a fixed joint",
       [](KinematicTree* t) { t->joints[1].mimic = Mimic("tip_joint", 1, 0); },
       {"joint 'slide'", "'tip_joint', which is fixed"}},
      {"fixed mimic",
       [](KinematicTree* t) { t->joints[0].mimic = Mimic("slide", 1, 0); },
       {"joint 'tip_joint'", "fixed joint cannot mimic"}},
      {"nan multiplier",
       [](KinematicTree* t) { t->joints[1].mimic = Mimic("shoulder", std::nan(""), 0); },
       {"joint 'slide'", "multiplier and offset must be finite"}},
      {"mimic cycle",
       [](KinematicTree* t) {
         t->joints[1].mimic = Mimic("shoulder", 1, 0);
         t->joints[2].mimic = Mimic("slide", 1, 0);
       },
       {"mimic joints form a cycle"}},
      {"box size",
       [](KinematicTree* t) {
         t->links[0].collisions.push_back(
             testing::BoxGeometry({0.1, -0.1, 0.1}, Eigen::Isometry3d::Identity()));
       },
       {"link 'tip'", "collision box size must be 3 positive finite numbers"}},
      {"sphere radius",
       [](KinematicTree* t) {
         LinkGeometry sphere;
         sphere.kind = GeometryKind::kSphere;
         t->links[0].visuals.push_back(sphere);
       },
       {"link 'tip'", "visual sphere radius"}},
      {"cylinder length",
       [](KinematicTree* t) {
         LinkGeometry cylinder;
         cylinder.kind = GeometryKind::kCylinder;
         cylinder.size = Eigen::Vector3d(0.1, std::nan(""), 0.0);
         t->links[0].collisions.push_back(cylinder);
       },
       {"link 'tip'", "collision cylinder radius and length"}},
      {"collision mesh not loaded",
       [](KinematicTree* t) {
         LinkGeometry mesh;
         mesh.kind = GeometryKind::kMesh;
         mesh.source = "tip.stl";
         t->links[0].collisions.push_back(mesh);
       },
       {"link 'tip'", "collision mesh 'tip.stl' has no mesh"}},
      {"empty mesh",
       [](KinematicTree* t) {
         LinkGeometry mesh;
         mesh.kind = GeometryKind::kMesh;
         mesh.source = "tip.stl";
         mesh.mesh = std::make_shared<geometry::TriangleMesh>();
         t->links[0].visuals.push_back(mesh);
       },
       {"link 'tip'", "visual mesh 'tip.stl' has no triangles"}},
      {"geometry pose",
       [](KinematicTree* t) {
         t->links[0].collisions.push_back(testing::BoxGeometry(
             {0.1, 0.1, 0.1}, testing::Translation(Eigen::Vector3d(0, std::nan(""), 0))));
       },
       {"link 'tip'", "pose that is not a finite rigid motion"}},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    KinematicTree tree = PlanarArm();
    c.change(&tree);
    const std::string error = BuildError(tree);
    CHECK_THAT(error, StartsWith("arm.urdf"));
    CHECK(error.find('\n') == std::string::npos);
    for (const std::string& part : c.expected) CHECK_THAT(error, Contains(part));
  }
}

TEST_CASE("a tree of more than kMaxTreeLinks links is refused; kMaxTreeLinks is accepted",
          "[kinematic_tree]") {
  // a palm with fixed children: 20,000 of them once planned for seconds, then overflowed MuJoCo
  const auto fan = [](int links) {
    KinematicTree tree = PlanarArm();
    const int start = tree.num_links();
    for (int i = start; i < links; ++i) {
      const std::string name = "extra" + std::to_string(i);
      tree.links.push_back(MakeLink(name));
      tree.joints.push_back(
          MakeJoint("fix" + std::to_string(i), JointType::kFixed, tree.links[0].name, name));
    }
    return tree;
  };
  CHECK(BuildKinematicTree(fan(kMaxTreeLinks)).num_links() == kMaxTreeLinks);
  const std::string error = BuildError(fan(kMaxTreeLinks + 1));
  CHECK_THAT(error, StartsWith("arm.urdf"));
  CHECK_THAT(error, Contains("257 links; at most 256"));
}

TEST_CASE("a chain deeper than kMaxTreeDepth joints is refused; kMaxTreeDepth is accepted",
          "[kinematic_tree]") {
  // 250 nested links compiled in neither MuJoCo nor, as XML, anything that bounds depth
  const auto chain = [](int joints) {
    KinematicTree tree;
    tree.name = "chain";
    tree.source = "chain.urdf";
    tree.links.push_back(MakeLink("l0"));
    for (int i = 1; i <= joints; ++i) {
      tree.links.push_back(MakeLink("l" + std::to_string(i)));
      tree.joints.push_back(MakeJoint("j" + std::to_string(i), JointType::kRevolute,
                                      "l" + std::to_string(i - 1), "l" + std::to_string(i)));
    }
    return tree;
  };
  CHECK(BuildKinematicTree(chain(kMaxTreeDepth)).num_joints() == kMaxTreeDepth);
  const std::string error = BuildError(chain(kMaxTreeDepth + 1));
  CHECK_THAT(error, StartsWith("chain.urdf"));
  CHECK_THAT(error, Contains("joint 'j65'"));
  CHECK_THAT(error, Contains("link 'l65' is more than 64 joints from the root"));
}

TEST_CASE("messages carry the element's line and the source", "[kinematic_tree]") {
  KinematicTree tree = PlanarArm();
  tree.joints[1].line = 42;
  tree.joints[1].mimic = Mimic("elbow", 1, 0);
  CHECK(BuildError(tree) ==
        "arm.urdf:42: joint 'slide': it mimics joint 'elbow', which the tree "
        "lacks");
  tree.source = "";
  CHECK_THAT(BuildError(tree), StartsWith("kinematic tree:42: joint 'slide'"));
  CHECK(WhereInSource(tree, 0) == "kinematic tree");
}

TEST_CASE("links and joints are found by name", "[kinematic_tree]") {
  const KinematicTree tree = BuildKinematicTree(PlanarArm());
  CHECK(FindLink(tree, "upper") == 3);
  CHECK(FindLink(tree, "elbow") == -1);
  CHECK(FindJoint(tree, "slide") == 1);
  CHECK(FindJoint(tree, "elbow") == -1);
  CHECK(LinkIndex(tree, "base") == 2);
  CHECK(JointIndex(tree, "shoulder") == 2);
  CHECK_THROWS_WITH(LinkIndex(tree, "hand"),
                    "arm.urdf: link 'hand': no such link (the links are tip, lower, base, upper)");
  CHECK_THROWS_WITH(JointIndex(tree, "wrist"),
                    "arm.urdf: joint 'wrist': no such joint (the joints are tip_joint, slide, "
                    "shoulder)");
  CHECK_THROWS_AS(LinkIndex(tree, "hand"), std::invalid_argument);
}

TEST_CASE("type names are the URDF spellings", "[kinematic_tree]") {
  CHECK(std::string(ToString(JointType::kFixed)) == "fixed");
  CHECK(std::string(ToString(JointType::kRevolute)) == "revolute");
  CHECK(std::string(ToString(JointType::kContinuous)) == "continuous");
  CHECK(std::string(ToString(JointType::kPrismatic)) == "prismatic");
  CHECK(std::string(ToString(GeometryKind::kBox)) == "box");
  CHECK(std::string(ToString(GeometryKind::kCylinder)) == "cylinder");
  CHECK(std::string(ToString(GeometryKind::kSphere)) == "sphere");
  CHECK(std::string(ToString(GeometryKind::kMesh)) == "mesh");
}

}  // namespace
}  // namespace grasp::gripper
