// Qhull build time of the 6-D wrench hull by option set, and our wrapper around it.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "fixtures.h"

namespace grasp::benchmarks {
namespace {

/// The 32 primitive wrenches of the box grasp, torques scaled by 1 / r_max.
const std::vector<double>& BoxWrenches() {
  static const std::vector<double> coordinates = [] {
    const auto grasp = PaperBox(0.0);
    Wrenches w = evaluator::ComputePrimitiveWrenches(grasp->contacts, grasp->params.friction,
                                                     grasp->model.p_OR);
    w.rightCols<3>() /= grasp->model.r_max;
    return std::vector<double>(w.data(), w.data() + w.size());
  }();
  return coordinates;
}

const char* const kOptionSets[] = {
    "qhull",           // default: pre-merging of coplanar facets (Qx, C-0 for 6-D)
    "qhull FA",        // plus total volume
    "qhull Qt",        // triangulated output
    "qhull QJ",        // joggled input: simplicial facets, no merging
    "qhull Qx C-0 Qs",  // search all points for the initial simplex
    "qhull Q0",         // no merging: simplicial facets (our merge joins them to 416)
    "qhull Q0 FA",      // the same plus volume
};

void BM_QhullOptions(benchmark::State& state) {
  const char* options = kOptionSets[state.range(0)];
  std::vector<double> points = BoxWrenches();
  FILE* null_file = std::fopen("/dev/null", "w");
  int facets = 0;
  for (auto _ : state) {
    qhT qh_storage;
    qhT* qh = &qh_storage;
    qh_zero(qh, null_file);
    const int code = qh_new_qhull(qh, 6, static_cast<int>(points.size() / 6), points.data(), False,
                                  const_cast<char*>(options), nullptr, null_file);
    if (code == 0) {
      facets = qh->num_facets;
      benchmark::DoNotOptimize(qh->totvol);
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
  }
  std::fclose(null_file);
  state.SetLabel(options);
  state.counters["facets"] = facets;
}
BENCHMARK(BM_QhullOptions)->DenseRange(0, 6)->Unit(benchmark::kMicrosecond);

// our wrapper: merged hyperplanes, dual graph, with and without the 6-D volume
void BM_WrenchHull(benchmark::State& state) {
  const auto grasp = PaperBox(0.0);
  const Wrenches wrenches = evaluator::ComputePrimitiveWrenches(
      grasp->contacts, grasp->params.friction, grasp->model.p_OR);
  evaluator::WrenchHullParams params;
  params.torque_scale = 1.0 / grasp->model.r_max;
  params.compute_volume = state.range(0) != 0;
  int hyperplanes = 0;
  for (auto _ : state) {
    const evaluator::WrenchHull hull = evaluator::ComputeWrenchHull(wrenches, params);
    hyperplanes = hull.num_hyperplanes();
    benchmark::DoNotOptimize(hull.volume);
  }
  state.counters["hyperplanes"] = hyperplanes;
}
BENCHMARK(BM_WrenchHull)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace grasp::benchmarks
