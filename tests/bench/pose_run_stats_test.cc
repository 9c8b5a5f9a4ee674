// The bench statistics of another planner's scored poses (bench::PoseRunStats): the poses
// that scored, best first and at most `top`, are the kept grasps; the others count only in
// the rates.

#include <vector>

#include "bench/run.h"
#include "test_common.h"

namespace grasp::bench {
namespace {

/// A pose that scored `score` (min_radius_exact too), or was rejected.
planner::PoseGrasp Posed(int index, double score, bool scored) {
  planner::PoseGrasp g;
  g.grasp.rank = index;
  g.grasp.score = score;
  g.grasp.metrics.min_radius_exact = score;
  g.grasp.metrics.force_closure = scored;
  g.grasp.candidate.X_OG.translation() = Eigen::Vector3d(0.01 * index, 0, 0);
  if (!scored) g.rejection = planner::Rejection::kNotForceClosure;
  return g;
}

TEST_CASE("PoseRunStats: the best-scoring poses, at most top, are the kept grasps") {
  planner::PoseResult result;
  result.grasps = {Posed(0, 0.01, true), Posed(1, 0.03, true), Posed(2, 0.0, false),
                   Posed(3, 0.02, true), Posed(4, 0.03, true)};
  result.stats.candidates = 5;
  result.stats.collision_free = 5;
  result.stats.force_closure = 4;
  result.stats.scored = 4;
  result.stats.seconds = 0.5;
  planner::PlanParams params;
  params.top = 3;
  const RunStats r = PoseRunStats(result, params);
  CHECK(r.kept == 3);
  // ties keep the file's order: pose 1 before pose 4
  REQUIRE(r.scores.size() == 3);
  CHECK(r.scores == std::vector<double>{0.03, 0.03, 0.02});
  CHECK(*r.best[0] == 0.03);
  CHECK(*r.mean[0] == Approx((0.03 + 0.03 + 0.02) / 3));
  CHECK(*r.force_closure_rate == Approx(0.8));
  CHECK(*r.candidates_per_second == Approx(10.0));
  CHECK_FALSE(r.first_force_closure_seconds);
  // poses 1, 4 and 3: x at 0.01, 0.04 and 0.03 m
  REQUIRE(r.diversity);
  CHECK(*r.diversity == Approx((0.03 + 0.02 + 0.01) / 3));
}

}  // namespace
}  // namespace grasp::bench
