// Cost of each stage between a mesh file and a planner model (issue 22, item 1: loading and
// model building bounded by reading the file): geodesic spheres of radius 30 mm written as
// binary PLY files, read, cleaned and oriented (LoadMesh), then each of the models the planner
// builds from the mesh. Every vertex of a sphere is on its hull, the convex hull's worst case.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "evaluator/object_model.h"
#include "geometry/convex_hull.h"
#include "geometry/mesh_io.h"
#include "geometry/sphere_directions.h"
#include "gripper/collision.h"
#include "io/object_loader.h"
#include "planner/ray_caster.h"

namespace grasp::benchmarks {
namespace {

/// A binary little-endian PLY of the dome of `level` (20 * 4^level triangles), written once
/// per level into the temporary directory.
const std::string& SpherePly(int level) {
  static std::map<int, std::string> paths;
  auto found = paths.find(level);
  if (found != paths.end()) return found->second;
  const geometry::DirectionSet dome = geometry::GeodesicDome(level);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("grasp_bench_sphere_" + std::to_string(level) + ".ply"))
                               .string();
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << dome.directions.rows()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
      << dome.triangles.rows() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < dome.directions.rows(); ++v) {
    for (int k = 0; k < 3; ++k) {
      const float x = static_cast<float>(0.03 * dome.directions(v, k));
      out.write(reinterpret_cast<const char*>(&x), 4);
    }
  }
  for (int f = 0; f < dome.triangles.rows(); ++f) {
    const std::uint8_t three = 3;
    out.write(reinterpret_cast<const char*>(&three), 1);
    for (int k = 0; k < 3; ++k) {
      const std::int32_t index = dome.triangles(f, k);
      out.write(reinterpret_cast<const char*>(&index), 4);
    }
  }
  return paths[level] = path;
}

void SetLabel(benchmark::State& state, const geometry::TriangleMesh& mesh) {
  state.SetLabel(std::to_string(mesh.num_triangles()) + " triangles");
}

void BM_LoadMesh(benchmark::State& state) {
  const std::string& path = SpherePly(static_cast<int>(state.range(0)));
  geometry::TriangleMesh mesh;
  for (auto _ : state) {
    mesh = geometry::LoadMesh(path).mesh;
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  SetLabel(state, mesh);
}

void BM_ConvexHull(benchmark::State& state) {
  const geometry::TriangleMesh mesh = geometry::LoadMesh(SpherePly(state.range(0))).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(geometry::ComputeConvexHull(mesh.vertices));
  SetLabel(state, mesh);
}

void BM_ObjectModel(benchmark::State& state) {
  const geometry::TriangleMesh mesh = geometry::LoadMesh(SpherePly(state.range(0))).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(evaluator::BuildObjectModel(mesh, "sphere"));
  SetLabel(state, mesh);
}

void BM_NarrowestWidth(benchmark::State& state) {
  const geometry::TriangleMesh mesh = geometry::LoadMesh(SpherePly(state.range(0))).mesh;
  const evaluator::ObjectModel model = evaluator::BuildObjectModel(mesh, "sphere");
  for (auto _ : state) benchmark::DoNotOptimize(io::NarrowestWidth(model));
  SetLabel(state, mesh);
}

void BM_RayCaster(benchmark::State& state) {
  const geometry::TriangleMesh mesh = geometry::LoadMesh(SpherePly(state.range(0))).mesh;
  for (auto _ : state) planner::RayCaster rays(mesh);
  SetLabel(state, mesh);
}

void BM_ObjectCollider(benchmark::State& state) {
  const geometry::TriangleMesh mesh = geometry::LoadMesh(SpherePly(state.range(0))).mesh;
  for (auto _ : state) gripper::ObjectCollider collider(mesh);
  SetLabel(state, mesh);
}

// levels 5 and 8: 20,480 and 1,310,720 triangles
#define GRASP_LOAD_STAGE(name) \
  BENCHMARK(name)->Arg(5)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(3)
GRASP_LOAD_STAGE(BM_LoadMesh);
GRASP_LOAD_STAGE(BM_ConvexHull);
GRASP_LOAD_STAGE(BM_ObjectModel);
GRASP_LOAD_STAGE(BM_NarrowestWidth);
GRASP_LOAD_STAGE(BM_RayCaster);
GRASP_LOAD_STAGE(BM_ObjectCollider);

}  // namespace
}  // namespace grasp::benchmarks
