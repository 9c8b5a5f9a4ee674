// Physics validation in a scene (issue 24): static obstacles and a support in MuJoCo, the lift
// away from the support, and an obstacle in the lift's way reported as blocked.

#include <catch2/catch.hpp>

#include "geometry/shapes.h"
#include "io/object_loader.h"
#include "planner/antipodal_sampler.h"
#include "planner/grasp_collision.h"
#include "planner/planner_model.h"
#include "test_common.h"
#include "validate/validate.h"

namespace {

using grasp::validate::GraspValidation;
using grasp::validate::SimGrasp;
using grasp::validate::SimObject;
using grasp::validate::SimScene;
using grasp::validate::SimStatus;

/// The paper's box (20 x 20 x 50 mm, centred at O) and the Panda from above closing across its
/// x faces at its centre (approach -z_O), predicted along y_O at the centre.
struct BoxGrasp {
  SimObject object;
  SimGrasp grasp;
  /// m, the hand's boxes' bounds in O at the grasp
  Eigen::Vector3d hand_min, hand_max;
};

BoxGrasp MakeBoxGrasp() {
  grasp::io::ObjectLoadParams load;
  load.meters = true;
  load.units = grasp::io::LengthUnit::kCentimeters;
  grasp::io::LoadedObject box =
      grasp::io::LoadObject(grasp::testing::SourceFile("data/box_2x2x5.obj"), load);
  BoxGrasp out;
  out.object.mesh = box.model.mesh;
  SimGrasp& g = out.grasp;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitY();
  R.col(1) = Eigen::Vector3d::UnitX();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  g.X_OG.linear() = R;
  g.opening = 0.04;
  const grasp::planner::PlannerModel model(std::move(box.model), grasp::gripper::MakePandaHand());
  const grasp::planner::PadClosing closing =
      grasp::planner::ClosePads(model, grasp::planner::AntipodalParams{}, 0.3, g.X_OG, g.opening);
  REQUIRE(closing.candidate);
  // an illustrative prediction: the pushes are not what these tests check
  g.min_radius = 0.3;
  g.worst_direction = Eigen::Vector3d::UnitY();
  g.has_worst = true;
  // the hand's bounds, from its collision boxes' corners (independent of the MuJoCo scene)
  out.hand_min.setConstant(1.0);
  out.hand_max.setConstant(-1.0);
  for (const grasp::gripper::CollisionShape& shape :
       grasp::planner::GraspShapes(model, *closing.candidate, {})) {
    REQUIRE(shape.kind == grasp::gripper::ShapeKind::kBox);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p_S(corner & 1 ? 0.5 : -0.5, corner & 2 ? 0.5 : -0.5,
                                corner & 4 ? 0.5 : -0.5);
      const Eigen::Vector3d p_O = g.X_OG * (shape.X_GS * p_S.cwiseProduct(shape.size));
      out.hand_min = out.hand_min.cwiseMin(p_O);
      out.hand_max = out.hand_max.cwiseMax(p_O);
    }
  }
  return out;
}

/// A slab 0.4 x 0.4 x 0.02 m whose lowest face is at height `bottom` (z of O), centred over
/// (x, y).
grasp::geometry::TriangleMesh Slab(double bottom, double x = 0.0, double y = 0.0) {
  grasp::geometry::TriangleMesh slab = grasp::geometry::MakeBox(Eigen::Vector3d(0.4, 0.4, 0.02));
  slab.vertices.rowwise() += Eigen::RowVector3d(x, y, bottom + 0.01);
  return slab;
}

GraspValidation RunOne(const BoxGrasp& box, const SimScene& scene) {
  grasp::validate::ValidateRequest request;
  request.object = &box.object;
  request.gripper = grasp::gripper::MakePandaHand();
  request.grasps = {box.grasp};
  request.scene = scene;
  request.params.shake_cycles = 1;
  request.params.push_rate = 20.0;
  const grasp::validate::ValidateResult result = grasp::validate::Validate(request);
  REQUIRE(result.validations.size() == 1);
  const GraspValidation& v = result.validations[0];
  INFO("status " << grasp::validate::ToString(v.status) << " " << v.message);
  return v;
}

}  // namespace

TEST_CASE("Validate in a scene: an obstacle over the hand blocks the lift of a grasp that holds "
          "without it",
          "[validate][scene]") {
  const BoxGrasp box = MakeBoxGrasp();
  REQUIRE(box.hand_max.z() > 0.05);
  REQUIRE(box.hand_max.z() < 0.2);

  // alone: it holds
  const GraspValidation alone = RunOne(box, SimScene());
  REQUIRE(alone.status == SimStatus::kOk);
  REQUIRE(alone.hold_success);

  // a ceiling 3 cm over the hand, within the 10 cm lift: blocked, and only by the lift (the
  // close and settle saw no obstacle: the same settled grasp)
  SimScene ceiling;
  ceiling.obstacles = {Slab(box.hand_max.z() + 0.03)};
  const GraspValidation blocked = RunOne(box, ceiling);
  CHECK(blocked.status == SimStatus::kBlocked);
  CHECK_FALSE(blocked.hold_success);
  CHECK_FALSE(blocked.breaking_force);
  CHECK(blocked.settle_contacts == alone.settle_contacts);
  CHECK(blocked.settle_distance == Approx(alone.settle_distance).margin(1e-9));
  CHECK(std::string(grasp::validate::ToString(blocked.status)) == "blocked");

  // the same ceiling above the lift's end (the shake goes on without the scene): it holds
  SimScene high;
  high.obstacles = {Slab(box.hand_max.z() + 0.15)};
  const GraspValidation clear = RunOne(box, high);
  CHECK(clear.status == SimStatus::kOk);
  CHECK(clear.hold_success);
  CHECK(clear.hold_distance == Approx(alone.hold_distance).margin(1e-6));

  // a wall 2 cm beside the hand (beyond its +x finger), along the lift: it holds
  SimScene wall;
  grasp::geometry::TriangleMesh side = grasp::geometry::MakeBox(Eigen::Vector3d(0.02, 0.4, 0.4));
  side.vertices.rowwise() += Eigen::RowVector3d(box.hand_max.x() + 0.03, 0.0, 0.0);
  wall.obstacles = {side};
  const GraspValidation beside = RunOne(box, wall);
  CHECK(beside.status == SimStatus::kOk);
  CHECK(beside.hold_success);
}

TEST_CASE("Validate in a scene: the lift goes along the support's normal",
          "[validate][scene]") {
  const BoxGrasp box = MakeBoxGrasp();
  // a wall 3 cm beyond the hand along -y of O, 2 cm thick, 40 cm wide and tall
  SimScene scene;
  grasp::geometry::TriangleMesh wall = grasp::geometry::MakeBox(Eigen::Vector3d(0.4, 0.02, 0.4));
  wall.vertices.rowwise() += Eigen::RowVector3d(0.0, box.hand_min.y() - 0.04, 0.0);
  scene.obstacles = {wall};

  // standing on a table (the box's bottom face on z = -0.025): lifted up, clear of the wall;
  // the table's contact is not a finger's
  scene.support = grasp::gripper::Plane{Eigen::Vector3d::UnitZ(), -0.025};
  const GraspValidation up = RunOne(box, scene);
  CHECK(up.status == SimStatus::kOk);
  CHECK(up.hold_success);
  CHECK(up.settle_contacts == RunOne(box, SimScene()).settle_contacts);

  // lying on a support whose normal is -y of O (its plane 0.1 mm from the box's +y face), with
  // gravity along +y: the lift along -y runs into the wall
  scene.support = grasp::gripper::Plane{-Eigen::Vector3d::UnitY(), -0.0101};
  scene.up_O = -Eigen::Vector3d::UnitY();
  const GraspValidation sideways = RunOne(box, scene);
  CHECK(sideways.status == SimStatus::kBlocked);
  CHECK_FALSE(sideways.hold_success);

  // without the wall it holds: gravity along the pads' tangent, the grip's friction against it
  scene.obstacles.clear();
  const GraspValidation held = RunOne(box, scene);
  CHECK(held.status == SimStatus::kOk);
  CHECK(held.hold_success);
}

TEST_CASE("Validate in a scene: bad surroundings are refused", "[validate][scene]") {
  const BoxGrasp box = MakeBoxGrasp();
  grasp::validate::ValidateRequest request;
  request.object = &box.object;
  request.gripper = grasp::gripper::MakePandaHand();
  request.grasps = {box.grasp};
  request.scene.up_O = Eigen::Vector3d(0.0, 0.0, 2.0);
  CHECK_THROWS_WITH(grasp::validate::Validate(request), Catch::Contains("up direction"));
  request.scene.up_O = Eigen::Vector3d::UnitZ();
  grasp::geometry::TriangleMesh flat = grasp::geometry::MakeBox(Eigen::Vector3d(0.1, 0.1, 0.1));
  flat.vertices.col(2).setZero();
  request.scene.obstacles = {flat};
  CHECK_THROWS_WITH(grasp::validate::Validate(request), Catch::Contains("obstacle 1 is flat"));
}
