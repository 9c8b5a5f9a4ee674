#pragma once
/// @file
/// The statistics `grasp bench` reports of planning runs: rates, scores of the kept grasps
/// under every metric, their diversity and the rank agreement between metrics.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "planner/plan.h"
#include "planner/pose_distance.h"

namespace grasp::bench {

/// Kendall's tau-b of the paired values (a[i], b[i]): (concordant - discordant pairs) /
/// sqrt((pairs - ties in a) (pairs - ties in b)), by Knight's O(n log n) merge sort.
/// @returns nullopt with fewer than 2 pairs, when every value of a or of b is tied (the
///          denominator is 0) or for a NaN.
/// @pre a.size() == b.size().
std::optional<double> KendallTauB(const std::vector<double>& a, const std::vector<double>& b);

/// Mean of PoseDistance over the unordered pairs of `poses` (m).
/// @returns nullopt with fewer than 2 poses.
std::optional<double> MeanPairwiseDistance(const std::vector<Eigen::Isometry3d>& poses,
                                           const planner::PoseDistanceParams& params);

/// The median of `values` (the mean of the middle two for an even count); NaN when empty.
double Median(std::vector<double> values);

/// count / total; nullopt when total is 0.
std::optional<double> Rate(long count, long total);

/// The metrics every kept grasp is compared under.
constexpr int kNumBenchMetrics = 3;
/// min_radius (min_radius_exact, as the ranking score), volume, epsilon.
constexpr std::array<planner::ScoreKind, kNumBenchMetrics> kBenchMetrics = {
    planner::ScoreKind::kMinRadius, planner::ScoreKind::kVolume, planner::ScoreKind::kEpsilon};
/// The metric pairs Kendall's tau is reported for, as indices into kBenchMetrics:
/// min_radius/volume, min_radius/epsilon, volume/epsilon.
constexpr std::array<std::array<int, 2>, 3> kBenchMetricPairs = {{{0, 1}, {0, 2}, {1, 2}}};

/// The statistics of one planning run; nullopt where undefined.
struct RunStats {
  std::uint64_t seed = 0;
  long candidates = 0;
  long collision_free = 0;
  long force_closure = 0;
  long scored = 0;
  int kept = 0;                 ///< grasps kept (at most params.top)
  double seconds = 0.0;         ///< wall time of the run (search and final evaluation)
  double search_seconds = 0.0;  ///< wall time of sampling, collision checks and ranking
  std::optional<double> candidates_per_second;                 ///< candidates / search_seconds
  std::optional<double> evaluated_per_second;                  ///< collision_free / search_seconds
  std::optional<double> collision_free_rate;                   ///< collision_free / candidates
  std::optional<double> force_closure_rate;                    ///< force_closure / candidates
  std::optional<double> first_force_closure_seconds;           ///< wall time; nullopt when none
  std::array<std::optional<double>, kNumBenchMetrics> best{};  ///< max over the kept grasps
  std::array<std::optional<double>, kNumBenchMetrics> mean{};  ///< mean over the kept grasps
  std::optional<double> diversity;             ///< MeanPairwiseDistance of the kept poses (m)
  std::array<std::optional<double>, 3> tau{};  ///< per kBenchMetricPairs
  std::vector<double> scores;                  ///< the kept grasps' ranking scores, by rank
};

/// The statistics of `plan`, a run with `params` (its distance params for the diversity).
RunStats ComputeRunStats(const planner::PlanResult& plan, const planner::PlanParams& params);

/// Mean and sample standard deviation of the defined values.
struct Summary {
  std::optional<double> mean;  ///< nullopt when no value is defined
  std::optional<double> std;   ///< n - 1 in the denominator; nullopt with fewer than 2 values
  int n = 0;                   ///< defined values
};

/// Summarises the defined (and finite) values of `values`.
Summary Summarize(const std::vector<std::optional<double>>& values);

/// One statistic of RunStats by name (the JSON and CSV name, e.g. "force_closure_rate").
struct BenchStatistic {
  std::string name;
  std::string header;  ///< short table header with the unit, e.g. "FC %"
  double table_scale;  ///< table value = value * table_scale (100 for rates, 1000 for ms)
  std::optional<double> (*get)(const RunStats&);
};

/// Every statistic, in the order of the outputs: candidates_per_second,
/// evaluated_per_second, collision_free_rate, force_closure_rate,
/// first_force_closure_seconds, seconds, kept, best_/mean_ min_radius, volume and epsilon,
/// diversity, tau_min_radius_volume, tau_min_radius_epsilon, tau_volume_epsilon.
const std::vector<BenchStatistic>& BenchStatistics();

}  // namespace grasp::bench
