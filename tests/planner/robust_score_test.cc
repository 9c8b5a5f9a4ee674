// Robust scores (planner/robust_score.h): the quantile, closing again at the nominal pose
// reproducing the nominal scores for every gripper path, determinism.

#include "planner/robust_score.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "gripper/kinematic_fixtures.h"
#include "planner/plan.h"
#include "planner_fixtures.h"
#include "test_common.h"

namespace grasp::planner {
namespace {

using testing::MakePlannerModel;

TEST_CASE("robust: Quantile interpolates between order statistics as numpy does") {
  // numpy.quantile([4, 1, 3, 2], q) = 1, 1.75, 2.5, 4 for q = 0, 0.25, 0.5, 1
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0};
  CHECK(Quantile(v, 0.0) == 1.0);
  CHECK(Quantile(v, 0.25) == Approx(1.75));
  CHECK(Quantile(v, 0.5) == Approx(2.5));
  CHECK(Quantile(v, 1.0) == 4.0);
  CHECK(Quantile({7.0}, 0.3) == 7.0);
}

/// A plan with robust scores at zero perturbation: every sample closes the gripper again at
/// the grasp's own pose with its own friction.
PlanResult PlanUnperturbed(const PlannerModel& model, SamplerKind sampler, int samples) {
  testing::PlanFixture fixture(model, samples);
  if (sampler == SamplerKind::kContactSet) {
    fixture.request.params.sampler = sampler;
    fixture.request.params.distance.symmetry = 1;
  }
  fixture.request.params.top = 4;
  fixture.request.params.robust.samples = 3;
  fixture.request.params.robust.sigma_translation = 0.0;
  fixture.request.params.robust.sigma_rotation = 0.0;
  fixture.request.params.robust.sigma_mu = 0.0;
  return Plan(model, fixture.request);
}

void CheckReproducesNominal(const PlanResult& result) {
  REQUIRE(!result.grasps.empty());
  for (const PlannedGrasp& g : result.grasps) {
    INFO("rank " << g.rank);
    REQUIRE(g.robust);
    CHECK(g.robust->samples == 3);
    CHECK(g.robust->touched == 3);
    CHECK(g.robust->force_closure == 3);
    // the closing again found the same contacts: the same scores, from an independent path
    CHECK(g.robust->min_radius == Approx(g.metrics.min_radius_exact).epsilon(1e-9));
    CHECK(g.robust->epsilon == Approx(g.metrics.epsilon).epsilon(1e-9));
    CHECK(g.robust->min_radius_mean == Approx(g.metrics.min_radius_exact).epsilon(1e-9));
  }
}

TEST_CASE("robust: unperturbed samples reproduce the nominal scores (box jaw, patch and corners)") {
  const auto model = MakePlannerModel(testing::SmallCylinder(), gripper::MakePandaHand());
  SECTION("patch") { CheckReproducesNominal(PlanUnperturbed(*model, SamplerKind::kAntipodal, 60)); }
  SECTION("corners") {
    testing::PlanFixture fixture(*model, 60);
    fixture.request.params.antipodal.pad.model = ContactModel::kCorners;
    fixture.request.params.top = 4;
    fixture.request.params.robust.samples = 3;
    fixture.request.params.robust.sigma_translation = 0.0;
    fixture.request.params.robust.sigma_rotation = 0.0;
    fixture.request.params.robust.sigma_mu = 0.0;
    CheckReproducesNominal(Plan(*model, fixture.request));
  }
}

TEST_CASE("robust: unperturbed samples reproduce the nominal scores (URDF jaw and hands)") {
  SECTION("URDF slide jaw") {
    const auto model = MakePlannerModel(
        testing::SmallBox(), testing::KinematicGripperOf(testing::SlideJawModel(), "jaw"));
    CheckReproducesNominal(PlanUnperturbed(*model, SamplerKind::kAntipodal, 80));
  }
  SECTION("URDF three-finger hand") {
    const auto model = MakePlannerModel(
        testing::SmallCylinder(),
        testing::KinematicGripperOf(testing::ThreeFingerHandModel(), "hand"));
    CheckReproducesNominal(PlanUnperturbed(*model, SamplerKind::kMultiFinger, 150));
  }
  SECTION("built-in three-finger hand") {
    const auto model = MakePlannerModel(testing::SmallCylinder(), gripper::MakeHand(3));
    CheckReproducesNominal(PlanUnperturbed(*model, SamplerKind::kMultiFinger, 150));
  }
  SECTION("contact set") {
    const auto model = MakePlannerModel(testing::SmallBox(), gripper::MakePandaHand());
    CheckReproducesNominal(PlanUnperturbed(*model, SamplerKind::kContactSet, 150));
  }
}

TEST_CASE("robust: perturbed scores are deterministic per grasp, whatever threads, rank or top") {
  const auto model = MakePlannerModel(testing::SmallCylinder(), gripper::MakePandaHand());
  testing::PlanFixture fixture(*model, 80);
  fixture.request.params.seed = 5;
  fixture.request.params.robust.samples = 8;
  fixture.request.params.top = 4;
  fixture.request.params.threads = 1;
  const PlanResult one = Plan(*model, fixture.request);
  fixture.request.params.threads = 2;
  fixture.request.params.top = 2;
  const PlanResult two = Plan(*model, fixture.request);
  REQUIRE(one.grasps.size() == 4);
  REQUIRE(two.grasps.size() == 2);
  bool perturbed = false;
  for (int i = 0; i < 2; ++i) {
    const RobustScores& a = *one.grasps[i].robust;
    const RobustScores& b = *two.grasps[i].robust;
    CHECK(a.min_radius == b.min_radius);
    CHECK(a.epsilon == b.epsilon);
    CHECK(a.min_radius_mean == b.min_radius_mean);
    CHECK(a.force_closure == b.force_closure);
    perturbed |= a.min_radius != one.grasps[i].metrics.min_radius_exact;
  }
  CHECK(perturbed);  // the default sigmas do move the grasps
}

TEST_CASE("robust: the lowest quantile is at most the mean, the highest at least") {
  const auto model = MakePlannerModel(testing::SmallCylinder(), gripper::MakePandaHand());
  testing::PlanFixture fixture(*model, 80);
  fixture.request.params.robust.samples = 10;
  fixture.request.params.top = 3;
  fixture.request.params.robust.quantile = 0.0;
  const PlanResult low = Plan(*model, fixture.request);
  fixture.request.params.robust.quantile = 1.0;
  const PlanResult high = Plan(*model, fixture.request);
  REQUIRE(low.grasps.size() == high.grasps.size());
  REQUIRE(!low.grasps.empty());
  for (std::size_t i = 0; i < low.grasps.size(); ++i) {
    const RobustScores& a = *low.grasps[i].robust;
    const RobustScores& b = *high.grasps[i].robust;
    CHECK(a.min_radius_mean == b.min_radius_mean);  // the same samples
    CHECK(a.min_radius <= a.min_radius_mean);
    CHECK(b.min_radius >= b.min_radius_mean);
    CHECK(a.epsilon <= a.epsilon_mean);
    CHECK(b.epsilon >= b.epsilon_mean);
  }
}

TEST_CASE("robust: no robust scores unless asked; bad robust params are refused by name") {
  const auto model = MakePlannerModel(testing::SmallCylinder(), gripper::MakePandaHand());
  testing::PlanFixture fixture(*model, 40);
  const PlanResult plain = Plan(*model, fixture.request);
  REQUIRE(!plain.grasps.empty());
  CHECK_FALSE(plain.grasps[0].robust);
  fixture.request.params.robust.quantile = 1.5;
  CHECK_THROWS_WITH(Plan(*model, fixture.request), Catch::Contains("robust_quantile"));
  fixture.request.params.robust.quantile = 0.25;
  fixture.request.params.robust.samples = -1;
  CHECK_THROWS_WITH(Plan(*model, fixture.request), Catch::Contains("robust_samples"));
}

}  // namespace
}  // namespace grasp::planner
