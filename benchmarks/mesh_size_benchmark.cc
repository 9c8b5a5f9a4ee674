// Cost of the exact minimum radius against mesh size (issue: a 1M-triangle object at most 5
// times a 16k-triangle one per candidate): procedural spheres, every vertex on the hull, and
// the YCB mustard bottle subdivided, each with the branch and bound over the disturbance
// points' tree against the scan it replaces.

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "evaluator/exact_scores.h"
#include "evaluator/surface.h"
#include "fixtures.h"

namespace grasp::benchmarks {
namespace {

/// Each triangle into four at its edges' midpoints (flat: the surface does not change).
geometry::TriangleMesh Subdivide(const geometry::TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> midpoints;
  std::vector<Eigen::Vector3d> vertices;
  for (int i = 0; i < mesh.num_vertices(); ++i) vertices.push_back(mesh.vertices.row(i));
  auto midpoint = [&](int a, int b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    const auto found = midpoints.find(key);
    if (found != midpoints.end()) return found->second;
    vertices.push_back(0.5 * (vertices[a] + vertices[b]));
    return midpoints[key] = static_cast<int>(vertices.size()) - 1;
  };
  std::vector<Eigen::Vector3i> triangles;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const int a = mesh.triangles(f, 0), b = mesh.triangles(f, 1), c = mesh.triangles(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    triangles.insert(triangles.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
  }
  geometry::TriangleMesh out;
  out.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) out.vertices.row(i) = vertices[i];
  out.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) out.triangles.row(f) = triangles[f];
  return out;
}

/// A sphere of radius 35 mm (a geodesic dome: 20 * 4^level triangles) held by two pads of
/// three contacts each across x, as the planner's parallel jaws hold it.
std::unique_ptr<PreparedGrasp> SphereGrasp(int level, double mu_d) {
  const geometry::DirectionSet dome = geometry::GeodesicDome(level);
  geometry::TriangleMesh sphere;
  sphere.vertices = 0.035 * dome.directions;
  sphere.triangles = dome.triangles;
  std::vector<evaluator::Contact> contacts;
  for (const double side : {1.0, -1.0}) {
    for (int i = 0; i < 3; ++i) {
      const double t = 2.0 * M_PI * i / 3.0 + (side > 0 ? 0.0 : 0.5);
      const Eigen::Vector3d p =
          Eigen::Vector3d(side, 0.12 * std::cos(t), 0.12 * std::sin(t)).normalized();
      contacts.push_back({0.035 * p, -p});
    }
  }
  return Prepare(evaluator::BuildObjectModel(sphere, "sphere"), std::move(contacts), mu_d, 0.0);
}

/// The mustard bottle's fixed four-contact grasp (YcbGrasp) on its mesh subdivided `times`.
std::unique_ptr<PreparedGrasp> MustardGrasp(int times, double mu_d) {
  std::unique_ptr<PreparedGrasp> base = YcbGrasp("006_mustard_bottle", mu_d);
  if (!base || times == 0) return base;
  geometry::TriangleMesh mesh = base->model.mesh;
  for (int i = 0; i < times; ++i) mesh = Subdivide(mesh);
  return Prepare(evaluator::BuildObjectModel(mesh, "mustard"), base->contacts, mu_d, 0.0);
}

/// range(0): the mesh (0-3 spheres of level 5-8, 4-7 the mustard subdivided 0-3 times);
/// range(1): 1 cones (mu_d 1.5), 0 none; range(2): 1 tree, 0 scan.
const PreparedGrasp* Grasp(int mesh, bool cones) {
  static std::map<std::pair<int, bool>, std::unique_ptr<PreparedGrasp>> cache;
  auto& slot = cache[{mesh, cones}];
  if (!slot) {
    const double mu_d = cones ? 1.5 : std::numeric_limits<double>::infinity();
    slot = mesh < 4 ? SphereGrasp(5 + mesh, mu_d) : MustardGrasp(mesh - 4, mu_d);
  }
  return slot.get();
}

void BM_ExactMinBySize(benchmark::State& state) {
  const PreparedGrasp* grasp = Grasp(static_cast<int>(state.range(0)), state.range(1) != 0);
  if (grasp == nullptr) {
    state.SkipWithError("../shared/meshes/ycb is absent");
    return;
  }
  const evaluator::ExactMinStrategy strategy =
      state.range(2) ? evaluator::ExactMinStrategy::kTree : evaluator::ExactMinStrategy::kScan;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator::ComputeExactMinRadius(grasp->planes, grasp->set, strategy));
  }
  state.counters["triangles"] = grasp->model.mesh.num_triangles();
  state.counters["points"] = grasp->set.unrestricted ? grasp->set.hull.size() : grasp->set.size();
  state.counters["hyperplanes"] = grasp->planes.size();
}
BENCHMARK(BM_ExactMinBySize)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7}, {1, 0}, {1, 0}})
    ->Unit(benchmark::kMicrosecond);

/// S with cones on the 10-degree grid (issue 22, item 2): range(0) the mesh as above;
/// range(1): 1 the tree search (SurfaceParams::tree_min_points 0), 0 the torque-arm buckets.
void BM_SurfaceConesBySize(benchmark::State& state) {
  const PreparedGrasp* grasp = Grasp(static_cast<int>(state.range(0)), true);
  if (grasp == nullptr) {
    state.SkipWithError("../shared/meshes/ycb is absent");
    return;
  }
  evaluator::SurfaceParams params;
  params.tree_min_points = state.range(1) ? 0 : std::numeric_limits<int>::max();
  evaluator::SurfaceWorkspace workspace;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluator::ComputeSurface(grasp->planes, grasp->set,
                                                       grasp->grid.directions, params, workspace));
  }
  state.counters["triangles"] = grasp->model.mesh.num_triangles();
  state.counters["points"] = grasp->set.size();
  state.counters["hyperplanes"] = grasp->planes.size();
}
BENCHMARK(BM_SurfaceConesBySize)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace grasp::benchmarks
