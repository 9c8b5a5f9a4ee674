// Grasps at given poses (planner/pose_grasps.h): the planner's own grasps read back as poses
// give their contacts and scores again, for every gripper path; rigid motion of object and
// poses together changes no score; poses that miss or collide are kept with their reason.

#include "planner/pose_grasps.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/shapes.h"
#include "gripper/kinematic_fixtures.h"
#include "planner/grasp_collision.h"
#include "planner/plan.h"
#include "planner_fixtures.h"

namespace grasp::planner {
namespace {

using testing::MakePlannerModel;

/// The kept grasps' poses.
std::vector<Eigen::Isometry3d> PosesOf(const PlanResult& plan) {
  std::vector<Eigen::Isometry3d> poses;
  for (const PlannedGrasp& g : plan.grasps) poses.push_back(g.candidate.X_OG);
  return poses;
}

/// EvaluatePoses on `poses` with the fixture's params.
PoseResult ScorePoses(const PlannerModel& model, const testing::PlanFixture& fixture,
                      std::vector<Eigen::Isometry3d> poses, int threads = 1) {
  PoseRequest request;
  request.params = fixture.request.params;
  request.params.threads = threads;
  request.directions = fixture.request.directions;
  request.X_OG = std::move(poses);
  return EvaluatePoses(model, request);
}

/// Plans, then scores the kept grasps' poses: each closes onto the same contacts with the
/// same scores (the pose closing starts from the gripper fully open, the sampler's from the
/// pair's width: the rays meet the same surface first on these convex objects).
void CheckRoundTrip(const PlannerModel& model, int samples) {
  testing::PlanFixture fixture(model, samples);
  fixture.request.params.top = 5;
  const PlanResult plan = Plan(model, fixture.request);
  REQUIRE(!plan.grasps.empty());
  const PoseResult poses = ScorePoses(model, fixture, PosesOf(plan));
  REQUIRE(poses.grasps.size() == plan.grasps.size());
  CHECK(poses.stats.candidates == static_cast<long>(plan.grasps.size()));
  CHECK(poses.stats.scored == static_cast<long>(plan.grasps.size()));
  for (std::size_t i = 0; i < plan.grasps.size(); ++i) {
    INFO("grasp " << i);
    const PlannedGrasp& planned = plan.grasps[i];
    const PoseGrasp& posed = poses.grasps[i];
    CHECK_FALSE(posed.rejection);
    CHECK(posed.grasp.rank == static_cast<int>(i));
    REQUIRE(posed.grasp.candidate.contacts.size() == planned.candidate.contacts.size());
    for (std::size_t c = 0; c < planned.candidate.contacts.size(); ++c) {
      CHECK((posed.grasp.candidate.contacts[c].p_OC - planned.candidate.contacts[c].p_OC).norm() <
            1e-7);
      CHECK((posed.grasp.candidate.contacts[c].n_C - planned.candidate.contacts[c].n_C).norm() <
            1e-7);
    }
    CHECK(posed.grasp.metrics.min_radius_exact ==
          Approx(planned.metrics.min_radius_exact).epsilon(1e-5));
    CHECK(posed.grasp.metrics.volume == Approx(planned.metrics.volume).epsilon(1e-5));
    CHECK(posed.grasp.score == Approx(planned.score).epsilon(1e-5));
  }
}

TEST_CASE("poses: the planner's grasps read back as poses give their contacts and scores") {
  SECTION("box jaw (Panda)") {
    CheckRoundTrip(*MakePlannerModel(testing::SmallCylinder(), gripper::MakePandaHand()), 60);
  }
  SECTION("built-in three-finger hand") {
    CheckRoundTrip(*MakePlannerModel(testing::SmallCylinder(), gripper::MakeHand(3)), 150);
  }
  SECTION("URDF slide jaw") {
    CheckRoundTrip(*MakePlannerModel(testing::SmallBox(),
                                     testing::KinematicGripperOf(testing::SlideJawModel(), "jaw")),
                   80);
  }
  SECTION("URDF three-finger hand") {
    CheckRoundTrip(
        *MakePlannerModel(testing::SmallCylinder(),
                          testing::KinematicGripperOf(testing::ThreeFingerHandModel(), "hand")),
        150);
  }
}

TEST_CASE("poses: moving the object and the poses together changes no score") {
  const auto model = MakePlannerModel(testing::SmallCylinder(), gripper::MakePandaHand());
  testing::PlanFixture fixture(*model, 60);
  fixture.request.params.top = 4;
  const PlanResult plan = Plan(*model, fixture.request);
  REQUIRE(plan.grasps.size() >= 2);

  // X_WO: a turn about a skew axis and a shift; the object's mesh is given in W
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()).matrix();
  X_WO.translation() = Eigen::Vector3d(0.3, -0.2, 0.15);
  geometry::TriangleMesh moved = testing::SmallCylinder();
  for (int v = 0; v < moved.num_vertices(); ++v) {
    moved.vertices.row(v) = (X_WO * Eigen::Vector3d(moved.vertices.row(v).transpose())).transpose();
  }
  const auto moved_model = MakePlannerModel(std::move(moved), gripper::MakePandaHand());
  std::vector<Eigen::Isometry3d> poses;
  for (const Eigen::Isometry3d& X_OG : PosesOf(plan)) poses.push_back(X_WO * X_OG);
  testing::PlanFixture moved_fixture(*moved_model, 60);
  const PoseResult result = ScorePoses(*moved_model, moved_fixture, poses);
  for (std::size_t i = 0; i < plan.grasps.size(); ++i) {
    INFO("grasp " << i);
    REQUIRE_FALSE(result.grasps[i].rejection);
    CHECK(result.grasps[i].grasp.metrics.min_radius_exact ==
          Approx(plan.grasps[i].metrics.min_radius_exact).epsilon(1e-5));
    CHECK(result.grasps[i].grasp.metrics.epsilon ==
          Approx(plan.grasps[i].metrics.epsilon).epsilon(1e-5));
  }
}

TEST_CASE("poses: a pose that misses or collides is kept with its reason") {
  // a 40 x 60 x 100 mm box; the Panda closes along y_G across its 60 mm
  const auto model = MakePlannerModel(testing::SmallBox(), gripper::MakePandaHand());
  testing::PlanFixture fixture(*model);
  const Eigen::Vector3d y(0, 1, 0);
  // approach along +x: the pads (17.4 mm high) meet the 60 mm faces, fingers and palm stay
  // outside the 40 mm depth
  const Eigen::Isometry3d side = testing::PoseFrom(Eigen::Vector3d::Zero(), {1, 0, 0}, y);
  // approach along +z through the centre: the palm, 45 mm or more behind G, lies inside the
  // 100 mm tall box
  const Eigen::Isometry3d through = testing::PoseFrom(Eigen::Vector3d::Zero(), {0, 0, 1}, y);
  // a metre away: nothing to touch
  const Eigen::Isometry3d away = testing::PoseFrom({1.0, 0, 0}, {1, 0, 0}, y);
  const PoseResult result = ScorePoses(*model, fixture, {side, through, away});
  REQUIRE(result.grasps.size() == 3);
  CHECK_FALSE(result.grasps[0].rejection);
  CHECK(result.grasps[0].grasp.metrics.force_closure);
  CHECK(result.grasps[0].grasp.candidate.width == Approx(0.06).margin(1e-9));
  REQUIRE(result.grasps[1].rejection);
  CHECK(*result.grasps[1].rejection == Rejection::kCollisionGrasp);
  CHECK_FALSE(result.grasps[1].evaluated());
  REQUIRE(result.grasps[2].rejection);
  CHECK(*result.grasps[2].rejection == Rejection::kTooFewContacts);
  for (int i = 0; i < 3; ++i) CHECK(result.grasps[i].grasp.rank == i);
  CHECK(result.stats.candidates == 3);
  CHECK(result.stats.collision_free == 1);
  CHECK(result.stats.scored == 1);
  CHECK(result.stats.rejections[static_cast<int>(Rejection::kCollisionGrasp)] == 1);
  CHECK(result.stats.rejections[static_cast<int>(Rejection::kTooFewContacts)] == 1);
}

TEST_CASE("poses: the same poses give the same numbers for any thread count") {
  const auto model = MakePlannerModel(testing::SmallCylinder(), gripper::MakePandaHand());
  testing::PlanFixture fixture(*model, 60);
  fixture.request.params.top = 6;
  const std::vector<Eigen::Isometry3d> poses = PosesOf(Plan(*model, fixture.request));
  const PoseResult one = ScorePoses(*model, fixture, poses, 1);
  const PoseResult two = ScorePoses(*model, fixture, poses, 2);
  REQUIRE(one.grasps.size() == two.grasps.size());
  for (std::size_t i = 0; i < one.grasps.size(); ++i) {
    CHECK(one.grasps[i].grasp.metrics.min_radius_exact ==
          two.grasps[i].grasp.metrics.min_radius_exact);
    CHECK(one.grasps[i].grasp.metrics.volume == two.grasps[i].grasp.metrics.volume);
  }
}

TEST_CASE("poses: the contact-set sampler has no gripper to place") {
  const auto model = MakePlannerModel(testing::SmallBox(), gripper::MakePandaHand());
  testing::PlanFixture fixture(*model);
  fixture.request.params.sampler = SamplerKind::kContactSet;
  fixture.request.params.distance.symmetry = 1;
  CHECK_THROWS_AS(ScorePoses(*model, fixture, {Eigen::Isometry3d::Identity()}),
                  std::invalid_argument);
}

TEST_CASE("poses: a URDF jaw's closing motion through a scene obstacle collides with it") {
  // a 20 mm cube between the slide jaw's fingers (open 80 mm, closing along y); a 6 mm cube
  // obstacle midway along the left finger's travel: clear of the open and the closed fingers,
  // swept by the closing
  const gripper::Gripper jaw = testing::KinematicGripperOf(testing::SlideJawModel(), "jaw");
  geometry::TriangleMesh cube = geometry::MakeBox({0.006, 0.006, 0.006});
  cube.vertices.col(1).array() += 0.03;
  auto model_with = [&](std::vector<geometry::TriangleMesh> obstacles) {
    return std::make_unique<PlannerModel>(
        evaluator::BuildObjectModel(geometry::MakeBox({0.02, 0.02, 0.02}), "box"), jaw,
        std::move(obstacles));
  };
  const auto alone = model_with({});
  const PlanParams params = ResolvePlanParams(PlanParams{}, jaw);
  const Eigen::Isometry3d X_OG =
      testing::PoseFrom(Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
  const PoseClosing closing = CloseAtPose(*alone, params, X_OG);
  REQUIRE(closing.candidate);
  REQUIRE(closing.candidate->width == Approx(0.02).margin(1e-6));
  CHECK_FALSE(CheckCollision(*alone, *closing.candidate, params.collision));
  CHECK(CheckCollision(*model_with({cube}), *closing.candidate, params.collision) ==
        Rejection::kCollisionObstacle);
  // the same cube beyond the open finger's reach: free
  geometry::TriangleMesh far = cube;
  far.vertices.col(1).array() += 0.05;
  CHECK_FALSE(CheckCollision(*model_with({far}), *closing.candidate, params.collision));
}

TEST_CASE("poses: a built-in hand's fingertip path through a scene obstacle collides with it") {
  const gripper::Gripper hand = gripper::MakeHand(3);
  auto model_with = [&](std::vector<geometry::TriangleMesh> obstacles) {
    return std::make_unique<PlannerModel>(
        evaluator::BuildObjectModel(testing::SmallCylinder(), "cylinder"), hand,
        std::move(obstacles));
  };
  const auto alone = model_with({});
  testing::PlanFixture fixture(*alone, 150);
  const PlanResult plan = Plan(*alone, fixture.request);
  REQUIRE(!plan.grasps.empty());
  const PlanParams params = ResolvePlanParams(fixture.request.params, hand);
  const GraspCandidate& c = plan.grasps[0].candidate;
  const Eigen::Isometry3d& X_OG = c.X_OG;
  REQUIRE(c.p_GTips.size() == 3);
  CHECK_FALSE(CheckCollision(*alone, c, params.collision));
  // a 4 mm cube midway along the first fingertip's path from open to its touch
  const Eigen::Vector3d p_O = X_OG * (0.5 * (hand.hand.fingers[0].p_GOpen + c.p_GTips[0]));
  geometry::TriangleMesh cube = geometry::MakeBox({0.004, 0.004, 0.004});
  cube.vertices.rowwise() += p_O.transpose();
  INFO("open " << hand.hand.fingers[0].p_GOpen.transpose() << ", touch " << c.p_GTips[0].transpose());
  CHECK(CheckCollision(*model_with({cube}), c, params.collision) == Rejection::kCollisionObstacle);
}

}  // namespace
}  // namespace grasp::planner
