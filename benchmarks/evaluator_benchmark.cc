// Timing of the surface algorithms, the exact scores and full evaluations.
// See benchmarks/README.md for what each benchmark measures and the latest results.

#include <benchmark/benchmark.h>

#include "fixtures.h"

namespace grasp::benchmarks {
namespace {

using evaluator::SurfaceAlgorithm;

/// Gravity loads of the paper's Fig. 4, as benchmark arguments in hundredths.
double Load(const benchmark::State& state) { return state.range(0) / 100.0; }

const PreparedGrasp& Box(double gravity) {
  static auto g0 = PaperBox(0.0), g1 = PaperBox(0.1), g2 = PaperBox(0.2);
  return gravity == 0.0 ? *g0 : gravity == 0.1 ? *g1 : *g2;
}

void RunSurface(benchmark::State& state, const PreparedGrasp& grasp, SurfaceAlgorithm algorithm,
                int buckets) {
  evaluator::SurfaceParams params;
  params.algorithm = algorithm;
  params.buckets = buckets;
  evaluator::SurfaceWorkspace workspace;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator::ComputeSurface(grasp.planes, grasp.set,
                                                       grasp.grid.directions, params, workspace));
  }
  state.counters["hyperplanes"] = grasp.planes.size();
  state.counters["vertices"] = grasp.set.size();
  state.counters["directions"] = grasp.grid.size();
}

// the box of Fig. 5a: 8 vertices, 416 hyperplanes, 614 directions (grid:10), mu_d 1.5
void BM_BoxSurfaceNaive(benchmark::State& state) {
  RunSurface(state, Box(Load(state)), SurfaceAlgorithm::kNaive, 0);
}
void BM_BoxSurfacePaper(benchmark::State& state) {
  RunSurface(state, Box(Load(state)), SurfaceAlgorithm::kPaper, static_cast<int>(state.range(1)));
}
void BM_BoxSurfaceFast(benchmark::State& state) {
  RunSurface(state, Box(Load(state)), SurfaceAlgorithm::kFast, 0);
}
BENCHMARK(BM_BoxSurfaceNaive)->Arg(0)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxSurfacePaper)
    ->ArgsProduct({{0, 10, 20}, {0, 1, 2, 4, 8, 16, 32, 64, 128, 256}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxSurfaceFast)->Arg(0)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

// exact minimum radius against the grid surface it replaces
void BM_BoxExactMinRadius(benchmark::State& state) {
  const PreparedGrasp& grasp = Box(Load(state));
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator::ComputeExactMinRadius(grasp.planes, grasp.set));
  }
}
BENCHMARK(BM_BoxExactMinRadius)->Arg(0)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

// a full evaluation of the box grasp: hull, exact minimum, surface, volume
void BM_BoxFullEvaluate(benchmark::State& state) {
  const PreparedGrasp& grasp = Box(Load(state));
  evaluator::EvalRequest request;
  request.contacts = grasp.contacts;
  request.params = grasp.params;
  request.directions = &grasp.grid;
  evaluator::EvalWorkspace workspace;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator::Evaluate(grasp.model, grasp.set, workspace, request));
  }
}
BENCHMARK(BM_BoxFullEvaluate)->Arg(0)->Arg(10)->Unit(benchmark::kMicrosecond);

// a 16k-triangle YCB mesh (../shared/meshes/ycb/006_mustard_bottle), every vertex eligible
// (mu_d = inf) or with the paper's cones (mu_d = 1.5)
const PreparedGrasp* Ycb(bool cones) {
  static auto unrestricted =
      YcbGrasp("006_mustard_bottle", std::numeric_limits<double>::infinity());
  static auto restricted = YcbGrasp("006_mustard_bottle", 1.5);
  return cones ? restricted.get() : unrestricted.get();
}

void YcbSurface(benchmark::State& state, SurfaceAlgorithm algorithm) {
  const PreparedGrasp* grasp = Ycb(state.range(0) != 0);
  if (grasp == nullptr) {
    state.SkipWithError("../shared/meshes/ycb is absent");
    return;
  }
  RunSurface(state, *grasp, algorithm, 16);
}
void BM_YcbSurfaceNaive(benchmark::State& state) { YcbSurface(state, SurfaceAlgorithm::kNaive); }
void BM_YcbSurfacePaper(benchmark::State& state) { YcbSurface(state, SurfaceAlgorithm::kPaper); }
void BM_YcbSurfaceFast(benchmark::State& state) { YcbSurface(state, SurfaceAlgorithm::kFast); }
BENCHMARK(BM_YcbSurfaceNaive)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_YcbSurfacePaper)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_YcbSurfaceFast)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_YcbExactMinRadius(benchmark::State& state) {
  const PreparedGrasp* grasp = Ycb(state.range(0) != 0);
  if (grasp == nullptr) {
    state.SkipWithError("../shared/meshes/ycb is absent");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator::ComputeExactMinRadius(grasp->planes, grasp->set));
  }
}
BENCHMARK(BM_YcbExactMinRadius)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// the full evaluation the issue budgets at 20 ms: hull, exact minimum, grid:10 surface
// (range 1 adds the exact volume)
void BM_YcbFullEvaluate(benchmark::State& state) {
  const PreparedGrasp* grasp = Ycb(state.range(0) != 0);
  if (grasp == nullptr) {
    state.SkipWithError("../shared/meshes/ycb is absent");
    return;
  }
  evaluator::EvalRequest request;
  request.contacts = grasp->contacts;
  request.params = grasp->params;
  request.params.compute_volume = state.range(1) != 0;
  request.directions = &grasp->grid;
  evaluator::EvalWorkspace workspace;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator::Evaluate(grasp->model, grasp->set, workspace, request));
  }
  state.counters["hull_vertices"] = grasp->set.hull.size();
  state.counters["hyperplanes"] = grasp->planes.size();
}
BENCHMARK(BM_YcbFullEvaluate)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grasp::benchmarks
