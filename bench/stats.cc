#include "bench/stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "common/assert.h"

namespace grasp::bench {
namespace {

/// Pairs among the runs of equal values in the sorted `v`: sum of t (t - 1) / 2.
template <typename Equal>
long TiedPairs(long n, Equal equal) {
  long pairs = 0, run = 1;
  for (long i = 1; i <= n; ++i) {
    if (i < n && equal(i - 1, i)) {
      ++run;
      continue;
    }
    pairs += run * (run - 1) / 2;
    run = 1;
  }
  return pairs;
}

/// Sorts v[lo, hi) ascending by merge sort, using `buffer`; returns the swaps an insertion
/// sort would make (pairs out of order, ties not counted).
long MergeSortCountingSwaps(std::vector<double>& v, std::vector<double>& buffer, long lo, long hi) {
  if (hi - lo < 2) return 0;
  const long mid = lo + (hi - lo) / 2;
  long swaps =
      MergeSortCountingSwaps(v, buffer, lo, mid) + MergeSortCountingSwaps(v, buffer, mid, hi);
  long i = lo, j = mid, k = lo;
  while (i < mid || j < hi) {
    if (j >= hi || (i < mid && v[i] <= v[j])) {
      buffer[k++] = v[i++];
    } else {
      swaps += mid - i;  // v[j] jumps over the rest of the left half
      buffer[k++] = v[j++];
    }
  }
  std::copy(buffer.begin() + lo, buffer.begin() + hi, v.begin() + lo);
  return swaps;
}

/// Maximum and mean; nullopt for an empty list.
std::pair<std::optional<double>, std::optional<double>> BestAndMean(const std::vector<double>& v) {
  if (v.empty()) return {std::nullopt, std::nullopt};
  const double sum = std::accumulate(v.begin(), v.end(), 0.0);
  return {*std::max_element(v.begin(), v.end()), sum / static_cast<double>(v.size())};
}

}  // namespace

std::optional<double> KendallTauB(const std::vector<double>& a, const std::vector<double>& b) {
  GRASP_ASSERT(a.size() == b.size());
  const long n = static_cast<long>(a.size());
  if (n < 2 || b.size() != a.size()) return std::nullopt;
  for (long i = 0; i < n; ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) return std::nullopt;
  }

  // sort by (a, b): ties in a, and joint ties, are then runs
  std::vector<long> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](long i, long j) { return a[i] < a[j] || (a[i] == a[j] && b[i] < b[j]); });
  const long ties_a = TiedPairs(n, [&](long i, long j) { return a[order[i]] == a[order[j]]; });
  const long ties_ab = TiedPairs(
      n, [&](long i, long j) { return a[order[i]] == a[order[j]] && b[order[i]] == b[order[j]]; });

  // sorting the b values of that order counts the discordant pairs (Knight 1966)
  std::vector<double> sorted_b(n), buffer(n);
  for (long i = 0; i < n; ++i) sorted_b[i] = b[order[i]];
  const long discordant = MergeSortCountingSwaps(sorted_b, buffer, 0, n);
  const long ties_b = TiedPairs(n, [&](long i, long j) { return sorted_b[i] == sorted_b[j]; });

  // tau-b = (n0 - n1 - n2 + n3 - 2 swaps) / sqrt((n0 - n1) (n0 - n2))
  const long pairs = n * (n - 1) / 2;
  const double denominator =
      std::sqrt(static_cast<double>(pairs - ties_a) * static_cast<double>(pairs - ties_b));
  if (!(denominator > 0.0)) return std::nullopt;
  const long numerator = pairs - ties_a - ties_b + ties_ab - 2 * discordant;
  return static_cast<double>(numerator) / denominator;
}

std::optional<double> MeanPairwiseDistance(const std::vector<Eigen::Isometry3d>& poses,
                                           const planner::PoseDistanceParams& params) {
  const std::size_t n = poses.size();
  if (n < 2) return std::nullopt;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j)
      sum += planner::PoseDistance(poses[i], poses[j], params);
  }
  return sum / (static_cast<double>(n) * static_cast<double>(n - 1) / 2.0);
}

double Median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::optional<double> Rate(long count, long total) {
  if (total <= 0) return std::nullopt;
  return static_cast<double>(count) / static_cast<double>(total);
}

RunStats ComputeRunStats(const planner::PlanResult& plan, const planner::PlanParams& params) {
  const planner::PlanStats& s = plan.stats;
  RunStats r;
  r.seed = params.seed;
  r.candidates = s.candidates;
  r.collision_free = s.collision_free;
  r.force_closure = s.force_closure;
  r.scored = s.scored;
  r.kept = static_cast<int>(plan.grasps.size());
  r.seconds = s.seconds;
  r.search_seconds = s.search_seconds;
  if (s.search_seconds > 0.0) {
    r.candidates_per_second = s.candidates / s.search_seconds;
    r.evaluated_per_second = s.collision_free / s.search_seconds;
  }
  r.collision_free_rate = Rate(s.collision_free, s.candidates);
  r.force_closure_rate = Rate(s.force_closure, s.candidates);
  if (s.first_force_closure_seconds >= 0.0) {
    r.first_force_closure_seconds = s.first_force_closure_seconds;
  }

  // the kept grasps under every metric
  std::array<std::vector<double>, kNumBenchMetrics> values;
  std::vector<Eigen::Isometry3d> poses;
  for (const planner::PlannedGrasp& g : plan.grasps) {
    for (int m = 0; m < kNumBenchMetrics; ++m) {
      values[m].push_back(planner::ScoreOf(g.metrics, kBenchMetrics[m]));
    }
    poses.push_back(g.candidate.X_OG);
    r.scores.push_back(g.score);
  }
  for (int m = 0; m < kNumBenchMetrics; ++m) {
    std::tie(r.best[m], r.mean[m]) = BestAndMean(values[m]);
  }
  r.diversity = MeanPairwiseDistance(poses, params.distance);
  for (std::size_t p = 0; p < kBenchMetricPairs.size(); ++p) {
    r.tau[p] = KendallTauB(values[kBenchMetricPairs[p][0]], values[kBenchMetricPairs[p][1]]);
  }
  return r;
}

Summary Summarize(const std::vector<std::optional<double>>& values) {
  std::vector<double> v;
  for (const std::optional<double>& value : values) {
    if (value && std::isfinite(*value)) v.push_back(*value);
  }
  Summary s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.mean = mean;
  if (v.size() >= 2) {
    double sum = 0.0;
    for (double x : v) sum += (x - mean) * (x - mean);
    s.std = std::sqrt(sum / static_cast<double>(v.size() - 1));
  }
  return s;
}

const std::vector<BenchStatistic>& BenchStatistics() {
  static const std::vector<BenchStatistic> statistics = [] {
    using Get = std::optional<double> (*)(const RunStats&);
    std::vector<BenchStatistic> s = {
        {"candidates_per_second", "cand/s", 1.0,
         [](const RunStats& r) { return r.candidates_per_second; }},
        {"evaluated_per_second", "eval/s", 1.0,
         [](const RunStats& r) { return r.evaluated_per_second; }},
        {"collision_free_rate", "free %", 100.0,
         [](const RunStats& r) { return r.collision_free_rate; }},
        {"force_closure_rate", "FC %", 100.0,
         [](const RunStats& r) { return r.force_closure_rate; }},
        {"first_force_closure_seconds", "1st FC ms", 1000.0,
         [](const RunStats& r) { return r.first_force_closure_seconds; }},
        {"seconds", "run s", 1.0,
         [](const RunStats& r) { return std::optional<double>(r.seconds); }},
        {"kept", "kept", 1.0, [](const RunStats& r) { return std::optional<double>(r.kept); }},
    };
    const Get best[] = {[](const RunStats& r) { return r.best[0]; },
                        [](const RunStats& r) { return r.best[1]; },
                        [](const RunStats& r) { return r.best[2]; }};
    const Get mean[] = {[](const RunStats& r) { return r.mean[0]; },
                        [](const RunStats& r) { return r.mean[1]; },
                        [](const RunStats& r) { return r.mean[2]; }};
    for (int m = 0; m < kNumBenchMetrics; ++m) {
      const std::string name = planner::ToString(kBenchMetrics[m]);
      s.push_back({"best_" + name, "best " + name, 1.0, best[m]});
      s.push_back({"mean_" + name, "mean " + name, 1.0, mean[m]});
    }
    s.push_back({"diversity", "div m", 1.0, [](const RunStats& r) { return r.diversity; }});
    const Get tau[] = {[](const RunStats& r) { return r.tau[0]; },
                       [](const RunStats& r) { return r.tau[1]; },
                       [](const RunStats& r) { return r.tau[2]; }};
    const char* short_names[] = {"r", "v", "e"};
    for (std::size_t p = 0; p < kBenchMetricPairs.size(); ++p) {
      const int i = kBenchMetricPairs[p][0], j = kBenchMetricPairs[p][1];
      s.push_back({std::string("tau_") + planner::ToString(kBenchMetrics[i]) + "_" +
                       planner::ToString(kBenchMetrics[j]),
                   std::string("tau ") + short_names[i] + "/" + short_names[j], 1.0, tau[p]});
    }
    return s;
  }();
  return statistics;
}

}  // namespace grasp::bench
