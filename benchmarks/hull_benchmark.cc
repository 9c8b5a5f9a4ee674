// The 6-D wrench hull: the structured facet walk against Qhull's option sets, on the same wrench
// sets. See benchmarks/README.md ("Wrench hull").

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "evaluator/structured_hull.h"
#include "evaluator/wrench_hull.h"
#include "hull_fixtures.h"

namespace grasp::benchmarks {
namespace {

/// The wrench sets, by the index in the benchmark name.
enum SetIndex { kBox = 0, kPlanner = 1, kRandomYcb = 2, kRandomBox = 3 };
constexpr int kNumSets = 4;

const std::vector<WrenchSet>& Sets(int index) {
  static const std::vector<WrenchSet> random_ycb = RandomWrenchSets("006_mustard_bottle");
  static const std::vector<WrenchSet> random_box = RandomWrenchSets("box");
  switch (index) {
    case kBox:
      return BoxWrenchSets();
    case kPlanner:
      return PlannerWrenchSets();
    case kRandomYcb:
      return random_ycb;
    default:
      return random_box;
  }
}

const char* SetName(int index) {
  static const char* const kNames[] = {"box", "planner", "random_ycb", "random_box"};
  return kNames[index];
}

/// Qhull option sets: unmerged, default (Qx C-0 in 6-D), GraspIt!'s.
const char* const kQhullOptions[] = {"qhull Q0", "qhull", "qhull Pp n Qx QJ C-0.0001"};
constexpr int kNumQhullOptions = 3;

/// Scaled wrench coordinates [f ; s tau], row-major.
std::vector<double> ScaledCoordinates(const WrenchSet& set) {
  Wrenches w = set.wrenches;
  w.rightCols<3>() *= set.torque_scale;
  return std::vector<double>(w.data(), w.data() + w.size());
}

/// Raw qhull_r (qh_new_qhull, facets not read out) on every set of one collection.
void BM_HullQhull(benchmark::State& state) {
  const std::vector<WrenchSet>& sets = Sets(static_cast<int>(state.range(0)));
  const char* options = kQhullOptions[state.range(1)];
  if (sets.empty()) {
    state.SkipWithError("wrench sets unavailable (../shared absent?)");
    return;
  }
  std::vector<std::vector<double>> points;
  for (const WrenchSet& set : sets) points.push_back(ScaledCoordinates(set));
  FILE* null_file = std::fopen("/dev/null", "w");
  double facets = 0.0;
  int failures = 0;
  for (auto _ : state) {
    facets = 0.0;
    failures = 0;
    for (std::vector<double>& p : points) {
      qhT qh_storage;
      qhT* qh = &qh_storage;
      qh_zero(qh, null_file);
      char text[64];
      std::snprintf(text, sizeof(text), "%s", options);
      const int code = qh_new_qhull(qh, 6, static_cast<int>(p.size() / 6), p.data(), False, text,
                                    nullptr, null_file);
      if (code == 0) {
        facets += qh->num_facets;
      } else {
        ++failures;
      }
      qh_freeqhull(qh, !qh_ALL);
      int curlong, totlong;
      qh_memfreeshort(qh, &curlong, &totlong);
    }
  }
  std::fclose(null_file);
  state.SetLabel(std::string(SetName(static_cast<int>(state.range(0)))) + " " + options);
  state.counters["hulls"] = static_cast<double>(sets.size());
  state.counters["facets_per_hull"] = facets / sets.size();
  state.counters["failures"] = failures;
}

/// ComputeWrenchHull by method (0 Qhull, 1 structured, 2 auto), V = 1 with the 6-D volume.
void BM_HullWrapper(benchmark::State& state) {
  const std::vector<WrenchSet>& sets = Sets(static_cast<int>(state.range(0)));
  if (sets.empty()) {
    state.SkipWithError("wrench sets unavailable (../shared absent?)");
    return;
  }
  evaluator::WrenchHullParams params;
  params.method = static_cast<evaluator::WrenchHullMethod>(state.range(1) == 0   ? 2
                                                           : state.range(1) == 1 ? 1
                                                                                 : 0);
  params.compute_volume = state.range(2) != 0;
  double planes = 0.0;
  int failures = 0, structured = 0;
  for (auto _ : state) {
    planes = 0.0;
    failures = structured = 0;
    for (const WrenchSet& set : sets) {
      params.torque_scale = set.torque_scale;
      const evaluator::WrenchHull hull = evaluator::ComputeWrenchHull(set.wrenches, params);
      planes += hull.num_hyperplanes();
      failures += hull.status != evaluator::WrenchHullStatus::kOk;
      structured += hull.method == evaluator::WrenchHullMethod::kStructured;
      benchmark::DoNotOptimize(hull.volume);
    }
  }
  state.SetLabel(SetName(static_cast<int>(state.range(0))));
  state.counters["hulls"] = static_cast<double>(sets.size());
  state.counters["planes_per_hull"] = planes / sets.size();
  state.counters["failures"] = failures;
  state.counters["structured"] = structured;
}

/// ComputeStructuredHull alone on the scaled wrenches (no rank check, no copy into a
/// WrenchHull); counters per hull.
void BM_HullWalk(benchmark::State& state) {
  const std::vector<WrenchSet>& sets = Sets(static_cast<int>(state.range(0)));
  if (sets.empty()) {
    state.SkipWithError("wrench sets unavailable (../shared absent?)");
    return;
  }
  std::vector<Wrenches> scaled;
  for (const WrenchSet& set : sets) {
    scaled.push_back(set.wrenches);
    scaled.back().rightCols<3>() *= set.torque_scale;
  }
  evaluator::StructuredHullParams params;
  params.edges_per_contact = sets.front().edges;
  params.compute_volume = state.range(1) != 0;
  double planes = 0, ridges = 0, pivots = 0, dependent = 0;
  int certified = 0;
  for (auto _ : state) {
    planes = ridges = pivots = dependent = 0;
    certified = 0;
    for (const Wrenches& w : scaled) {
      const evaluator::StructuredHull hull = evaluator::ComputeStructuredHull(w, params);
      certified += hull.status == evaluator::StructuredHullStatus::kOk;
      planes += hull.offsets.size();
      ridges += hull.num_ridges;
      pivots += hull.num_pivots;
      dependent += hull.num_dependent_facets;
      benchmark::DoNotOptimize(hull.volume);
    }
  }
  const double count = static_cast<double>(sets.size());
  state.SetLabel(SetName(static_cast<int>(state.range(0))));
  state.counters["hulls"] = count;
  state.counters["certified"] = certified;
  state.counters["planes_per_hull"] = planes / count;
  state.counters["ridges_per_hull"] = ridges / count;
  state.counters["pivots_per_hull"] = pivots / count;
  state.counters["dependent_per_hull"] = dependent / count;
}
BENCHMARK(BM_HullWalk)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);

void QhullArgs(benchmark::internal::Benchmark* b) {
  for (int set = 0; set < kNumSets; ++set) {
    for (int option = 0; option < kNumQhullOptions; ++option) b->Args({set, option});
  }
}
BENCHMARK(BM_HullQhull)->Apply(QhullArgs)->Unit(benchmark::kMillisecond);

void WrapperArgs(benchmark::internal::Benchmark* b) {
  for (int set = 0; set < kNumSets; ++set) {
    for (int method = 0; method < 3; ++method) {
      for (int volume = 0; volume < 2; ++volume) b->Args({set, method, volume});
    }
  }
}
BENCHMARK(BM_HullWrapper)->Apply(WrapperArgs)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grasp::benchmarks
