// Tests of the `grasp bench` statistics: Kendall's tau-b against a naive pair count, the
// diversity against a direct computation, rates and summaries.

#include "bench/stats.h"

#include <cmath>
#include <random>

#include "test_common.h"

namespace grasp::bench {
namespace {

constexpr double kTol = 1e-12;

/// tau-b by classifying every pair: (C - D) / sqrt((C + D + Tx) (C + D + Ty)), Tx and Ty the
/// pairs tied in x only and in y only.
std::optional<double> NaiveTauB(const std::vector<double>& x, const std::vector<double>& y) {
  long concordant = 0, discordant = 0, tied_x = 0, tied_y = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx == 0 && dy == 0) continue;
      if (dx == 0) {
        ++tied_x;
      } else if (dy == 0) {
        ++tied_y;
      } else if ((dx > 0) == (dy > 0)) {
        ++concordant;
      } else {
        ++discordant;
      }
    }
  }
  const double d = std::sqrt(static_cast<double>(concordant + discordant + tied_x) *
                             static_cast<double>(concordant + discordant + tied_y));
  if (d == 0) return std::nullopt;
  return (concordant - discordant) / d;
}

planner::PlannedGrasp Grasp(double min_radius, double volume, double epsilon,
                            const Eigen::Isometry3d& X_OG) {
  planner::PlannedGrasp g;
  g.score = min_radius;
  g.metrics.min_radius_exact = min_radius;
  g.metrics.volume = volume;
  g.metrics.epsilon = epsilon;
  g.candidate.X_OG = X_OG;
  return g;
}

TEST_CASE("KendallTauB: hand examples", "[apps][bench]") {
  const std::vector<double> a = {1, 2, 3, 4, 5};
  CHECK(KendallTauB(a, a).value() == 1.0);
  CHECK(KendallTauB(a, {10, 8, 6, 4, 2}).value() == -1.0);
  // pairs: 4 concordant, one tied in x only, one tied in y only: 4 / sqrt(5 * 5)
  CHECK(std::abs(KendallTauB({1, 2, 2, 3}, {1, 3, 2, 3}).value() - 0.8) < kTol);
  // one swap of neighbours in 4: (5 - 1) / 6
  CHECK(std::abs(KendallTauB({1, 2, 3, 4}, {1, 3, 2, 4}).value() - 4.0 / 6.0) < kTol);
  // undefined: fewer than 2 pairs, a constant, a NaN
  CHECK(!KendallTauB({}, {}));
  CHECK(!KendallTauB({1}, {2}));
  CHECK(!KendallTauB({1, 1, 1}, {1, 2, 3}));
  CHECK(!KendallTauB({1, 2, 3}, {1, NAN, 3}));
}

TEST_CASE("KendallTauB agrees with the naive pair count, ties included", "[apps][bench]") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 40);
    const int levels = 1 + static_cast<int>(rng() % 6);  // few levels: many ties
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) {
      x[i] = static_cast<double>(rng() % levels);
      y[i] = static_cast<double>(rng() % (levels + 2));
    }
    INFO("trial " << trial << " n " << n);
    const std::optional<double> fast = KendallTauB(x, y), naive = NaiveTauB(x, y);
    REQUIRE(fast.has_value() == naive.has_value());
    if (fast) CHECK(std::abs(*fast - *naive) < kTol);
  }
}

TEST_CASE("MeanPairwiseDistance is the mean over the pairs", "[apps][bench]") {
  planner::PoseDistanceParams params;
  params.rotation_weight = 0.05;
  params.symmetry = 1;
  Eigen::Isometry3d X0 = Eigen::Isometry3d::Identity(), X1 = X0, X2 = X0;
  X1.translation() << 0.1, 0, 0;
  X1.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X2.translation() << 0, 0.2, 0;
  // by hand: translation plus 0.05 m per radian
  const double d01 = 0.1 + 0.05 * M_PI / 2, d02 = 0.2, d12 = std::sqrt(0.05) + 0.05 * M_PI / 2;
  CHECK(std::abs(MeanPairwiseDistance({X0, X1, X2}, params).value() - (d01 + d02 + d12) / 3) <
        kTol);
  CHECK(std::abs(MeanPairwiseDistance({X0, X2}, params).value() - 0.2) < kTol);
  CHECK(!MeanPairwiseDistance({X0}, params));
  CHECK(!MeanPairwiseDistance({}, params));
}

TEST_CASE("ComputeRunStats: rates from the counters, metrics of the kept grasps", "[apps][bench]") {
  planner::PlanResult plan;
  plan.stats.candidates = 40;
  plan.stats.collision_free = 10;
  plan.stats.force_closure = 4;
  plan.stats.scored = 3;
  plan.stats.search_seconds = 2.0;
  plan.stats.seconds = 3.0;
  plan.stats.first_force_closure_seconds = -1.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  plan.grasps.push_back(Grasp(3, 30, 0.3, X));
  X.translation() << 0.1, 0, 0;
  plan.grasps.push_back(Grasp(2, 10, 0.2, X));
  X.translation() << 0.2, 0, 0;
  plan.grasps.push_back(Grasp(1, 20, 0.1, X));
  planner::PlanParams params;
  params.seed = 9;
  params.distance.rotation_weight = 0.05;
  const RunStats r = ComputeRunStats(plan, params);
  CHECK(r.seed == 9);
  CHECK(r.kept == 3);
  CHECK(r.candidates_per_second.value() == 20.0);
  CHECK(r.evaluated_per_second.value() == 5.0);
  CHECK(r.collision_free_rate.value() == 0.25);
  CHECK(r.force_closure_rate.value() == 0.1);
  CHECK(!r.first_force_closure_seconds);
  CHECK(r.best[0].value() == 3.0);
  CHECK(r.best[1].value() == 30.0);
  CHECK(std::abs(r.mean[1].value() - 20.0) < kTol);
  CHECK(std::abs(r.mean[2].value() - 0.2) < kTol);
  CHECK(std::abs(r.diversity.value() - (0.1 + 0.2 + 0.1) / 3) < kTol);
  // min_radius and epsilon agree; volume orders 3 > 1 > 2
  CHECK(std::abs(r.tau[0].value() - 1.0 / 3.0) < kTol);
  CHECK(r.tau[1].value() == 1.0);
  CHECK(std::abs(r.tau[2].value() - 1.0 / 3.0) < kTol);
  CHECK(r.scores == std::vector<double>{3, 2, 1});

  // nothing proposed: rates undefined, no grasp: best, diversity and tau undefined
  const RunStats empty = ComputeRunStats(planner::PlanResult{}, params);
  CHECK(!empty.candidates_per_second);
  CHECK(!empty.collision_free_rate);
  CHECK(!empty.force_closure_rate);
  CHECK(!empty.best[0]);
  CHECK(!empty.diversity);
  CHECK(!empty.tau[0]);
}

TEST_CASE("Rate and Summarize", "[apps][bench]") {
  CHECK(Rate(3, 4).value() == 0.75);
  CHECK(!Rate(0, 0));
  const Summary s = Summarize({1.0, std::nullopt, 2.0, 3.0, INFINITY});
  CHECK(s.n == 3);
  CHECK(s.mean.value() == 2.0);
  CHECK(std::abs(s.std.value() - 1.0) < kTol);
  const Summary one = Summarize({5.0});
  CHECK(one.mean.value() == 5.0);
  CHECK(!one.std);
  CHECK(!Summarize({}).mean);
}

TEST_CASE("BenchStatistics: unique names, every one read from RunStats", "[apps][bench]") {
  const std::vector<BenchStatistic>& all = BenchStatistics();
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) CHECK(all[i].name != all[j].name);
    CHECK(all[i].get != nullptr);
  }
  CHECK(all.front().name == "candidates_per_second");
  CHECK(all.back().name == "tau_volume_epsilon");
}

}  // namespace
}  // namespace grasp::bench
