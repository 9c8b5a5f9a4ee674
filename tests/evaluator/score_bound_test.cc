// Upper bounds on min_radius_exact and epsilon from the wrenches alone (score_bound.h) against
// the evaluator's exact values: never below them, on random grasps of several objects with and
// without vertex cones and an offset wrench.

#include "evaluator/score_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "evaluator/evaluate.h"
#include "evaluator/exact_scores.h"
#include "evaluator/surface.h"
#include "evaluator/wrench_hull.h"
#include "evaluator_fixtures.h"
#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::evaluator {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Object {
  const char* name;
  ObjectModel model;
};

std::vector<Object> Objects() {
  std::vector<Object> objects = {
      {"paper box", testing::PaperBox()},
      {"L", BuildObjectModel(geometry::MakeLShape(), "lshape")},
      {"cylinder", BuildObjectModel(geometry::MakeCylinder(0.04, 0.1, 48), "cylinder")}};
  return objects;
}

/// Random 3- to 6-contact grasps; each bound is compared with a full evaluation.
TEST_CASE("the score bounds are never below the exact scores", "[score_bound]") {
  std::mt19937_64 rng(20261222);
  const geometry::DirectionSet directions = geometry::GeodesicDome(2);
  int compared = 0, tight = 0, volumes = 0, volume_tight = 0;
  for (const Object& object : Objects()) {
    for (const double mu_d : {kInf, 1.5, 0.3}) {
      for (const double gravity : {0.0, -0.1}) {
        INFO(object.name << ", mu_d " << mu_d << ", gravity " << gravity);
        EvalRequest request = testing::PaperRequest({}, directions);
        request.params.disturbance.mu_d = mu_d;
        request.params.offset_wrench(2) = gravity;
        const DisturbanceSet set = BuildDisturbanceSet(object.model, request.params.disturbance);
        const RadiusProbes probes = BuildRadiusProbes(set);
        REQUIRE(probes.size() > 0);
        const VolumeProbes volume_probes = BuildVolumeProbes(set, directions);
        // (the exact volume of an unrestricted set has no bound)
        CHECK(volume_probes.direction_rays.empty() == set.unrestricted);
        EvalWorkspace workspace;
        for (int trial = 0; trial < 60; ++trial) {
          request.contacts =
              testing::RandomContacts(object.model, 3 + static_cast<int>(rng() % 4), rng);
          const EvalResult exact = Evaluate(object.model, set, workspace, request);
          if (exact.status != EvalStatus::kOk || !exact.force_closure) continue;
          const Wrenches wrenches = ComputePrimitiveWrenches(
              request.contacts, request.params.friction, object.model.p_OR);
          const double radius_bound =
              MinRadiusUpperBound(probes, wrenches, request.params.total_offset_wrench());
          const double epsilon_bound = EpsilonUpperBound(wrenches, exact.torque_scale);
          CHECK(radius_bound >= exact.min_radius_exact * (1.0 - 1e-9));
          CHECK(epsilon_bound >= exact.epsilon * (1.0 - 1e-9));
          CHECK(std::isfinite(radius_bound));
          if (!set.unrestricted) {
            // the evaluator's quadrature volume over the same directions (0 when S is open)
            const double volume_bound = VolumeUpperBound(
                volume_probes, wrenches, request.params.total_offset_wrench());
            CHECK(volume_bound >= exact.volume * (1.0 - 1e-9));
            CHECK(std::isfinite(volume_bound));
            if (exact.volume > 0.0) {
              ++volumes;
              volume_tight += volume_bound <= 20.0 * exact.volume;
            }
          }
          ++compared;
          tight += radius_bound <= 2.0 * exact.min_radius_exact;
        }
      }
    }
  }
  // enough grasps were compared for the check to mean something
  CHECK(compared > 200);
  // the bound is useful, not merely valid: most force-closure grasps are within a factor 2
  CHECK(tight > compared / 2);
  // the volume bound on closed surfaces: most within a factor 20 (about 2.4 per direction,
  // cubed: the bound of each direction is not refined as the radius bound's few are)
  CHECK(volumes > 50);
  CHECK(volume_tight > volumes / 2);
}

/// The bound with every refinement off is the first one; each refinement can only lower it
/// and each stays valid (the cutting planes are valid whether Wolfe converged or not).
TEST_CASE("refining the radius bound lowers it and keeps it valid", "[score_bound]") {
  std::mt19937_64 rng(7);
  const ObjectModel model = testing::PaperBox();
  const geometry::DirectionSet directions = geometry::GeodesicDome(2);
  EvalRequest request = testing::PaperRequest({}, directions);
  const DisturbanceSet set = BuildDisturbanceSet(model, request.params.disturbance);
  const RadiusProbes probes = BuildRadiusProbes(set);
  EvalWorkspace workspace;
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    request.contacts = testing::RandomContacts(model, 4, rng);
    const EvalResult exact = Evaluate(model, set, workspace, request);
    if (exact.status != EvalStatus::kOk || !exact.force_closure) continue;
    const Wrenches wrenches =
        ComputePrimitiveWrenches(request.contacts, request.params.friction, model.p_OR);
    const Vector6d w_RO = request.params.total_offset_wrench();
    double previous = kInf;
    for (const RadiusBoundParams params : {RadiusBoundParams{0, 0}, RadiusBoundParams{1, 1},
                                           RadiusBoundParams{3, 2}, RadiusBoundParams{78, 8}}) {
      const double bound = MinRadiusUpperBound(probes, wrenches, w_RO, params);
      CHECK(bound <= previous);
      CHECK(bound >= exact.min_radius_exact * (1.0 - 1e-9));
      previous = bound;
    }
    ++compared;
  }
  CHECK(compared > 20);
}

TEST_CASE("the probes keep eligible points only", "[score_bound]") {
  const ObjectModel model = testing::PaperBox();
  DisturbanceParams params;
  params.mu_d = 0.3;
  const DisturbanceSet set = BuildDisturbanceSet(model, params);
  const RadiusProbes probes = BuildRadiusProbes(set, RadiusProbeParams{2});
  REQUIRE(probes.size() > 0);
  CHECK(probes.size() <= 26 * 2);
  for (int r = 0; r < probes.size(); ++r) {
    const Eigen::Vector3d u = -probes.rays.row(r).head<3>().transpose();
    CHECK(u.norm() == Approx(1.0));
    // some eligible point of the set gives the ray's torque part
    bool found = false;
    for (int i = 0; i < set.size() && !found; ++i) {
      found =
          set.Eligible(i, u) &&
          (u.cross(set.p_RV.row(i).transpose()) - probes.rays.row(r).tail<3>().transpose()).norm() <
              1e-12;
    }
    CHECK(found);
  }
}

}  // namespace
}  // namespace grasp::evaluator

namespace grasp::evaluator {
namespace {

TEST_CASE("the probe surface bounds S from above; the volume cutoff drops only what it must",
          "[score_bound]") {
  std::mt19937_64 rng(7);
  const geometry::DirectionSet directions = geometry::GeodesicDome(2);
  const ObjectModel model = BuildObjectModel(geometry::MakeCylinder(0.04, 0.1, 48), "cylinder");
  EvalRequest request = testing::PaperRequest({}, directions);
  request.params.compute_volume = true;
  const DisturbanceSet set = BuildDisturbanceSet(model, request.params.disturbance);
  const DirectionCache probes = BuildProbeCache(set, directions.directions);
  REQUIRE_FALSE(probes.empty());
  EvalWorkspace workspace;
  int compared = 0, dropped = 0, kept = 0, tight = 0;
  for (int trial = 0; trial < 80; ++trial) {
    request.contacts = testing::RandomContacts(model, 3 + static_cast<int>(rng() % 4), rng);
    request.volume_probes = nullptr;
    request.volume_cutoff = 0.0;
    const EvalResult full = Evaluate(model, set, workspace, request);
    if (full.status != EvalStatus::kOk || !full.closed) continue;
    ++compared;
    // S over the probes alone is never below S
    WrenchHullParams hull_params;
    hull_params.torque_scale = full.torque_scale;
    const Hyperplanes planes = ShiftHyperplanes(
        ComputeWrenchHull(ComputePrimitiveWrenches(request.contacts, request.params.friction,
                                                   model.p_OR),
                          hull_params),
        request.params.total_offset_wrench());
    const Surface probed = ComputeSurface(planes, set, directions.directions,
                                          request.params.surface, workspace.surface, &probes);
    for (int d = 0; d < directions.size(); ++d) {
      CHECK(probed.radius(d) >= full.surface.radius(d));
    }
    // and useful: its volume is close to the volume
    tight += ComputeQuadratureVolume(probed, directions.weights) <= 1.2 * full.volume;
    // a cutoff at the volume keeps the grasp with the same result; far above it drops it
    request.volume_probes = &probes;
    request.volume_cutoff = full.volume;
    const EvalResult at = Evaluate(model, set, workspace, request);
    CHECK_FALSE(at.below_cutoff);
    CHECK(at.volume == full.volume);
    CHECK(at.min_radius == full.min_radius);
    request.volume_cutoff = 1e6 * full.volume;
    const EvalResult above = Evaluate(model, set, workspace, request);
    CHECK(above.below_cutoff);
    (above.below_cutoff ? dropped : kept) += 1;
  }
  CHECK(compared > 20);
  CHECK(dropped == compared);
  CHECK(tight > compared / 2);
}

}  // namespace
}  // namespace grasp::evaluator
