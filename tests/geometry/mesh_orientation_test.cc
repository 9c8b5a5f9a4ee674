#include "geometry/mesh_orientation.h"

#include <random>

#include <catch2/catch.hpp>

#include "geometry/mass_properties.h"
#include "geometry/mesh_check.h"
#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

/// The mesh with the triangles `reversed` turned around.
TriangleMesh Reversed(TriangleMesh mesh, const std::vector<int>& reversed) {
  for (int f : reversed) std::swap(mesh.triangles(f, 1), mesh.triangles(f, 2));
  return mesh;
}

std::vector<int> All(const TriangleMesh& mesh) {
  std::vector<int> faces(mesh.num_triangles());
  for (int f = 0; f < mesh.num_triangles(); ++f) faces[f] = f;
  return faces;
}

/// True when every triangle has the winding of `expected`.
bool SameWindings(const TriangleMesh& mesh, const TriangleMesh& expected) {
  return mesh.triangles == expected.triangles;
}

TEST_CASE("orientation: inside-out boxes and cylinders are turned outward") {
  for (const TriangleMesh& solid :
       {MakeBox(Eigen::Vector3d(0.04, 0.06, 0.1)), MakeCylinder(0.03, 0.1, 32), MakeLShape()}) {
    TriangleMesh mesh = Reversed(solid, All(solid));
    REQUIRE(ComputeMassProperties(mesh, true).volume < 0.0);
    const OrientationReport report = OrientOutward(&mesh);
    CHECK(report.inverted_components == 1);
    CHECK(report.flipped_triangles == solid.num_triangles());
    CHECK(report.conflicting_triangles == 0);
    CHECK(SameWindings(mesh, solid));
    CHECK(ComputeMassProperties(mesh, true).volume > 0.0);
    CHECK(AnalyzeTopology(mesh).closed());
  }
}

TEST_CASE("orientation: scattered reversed triangles are turned back by propagation") {
  const TriangleMesh solid = MakeCylinder(0.03, 0.1, 48);
  std::mt19937_64 rng(3);
  std::vector<int> some;
  for (int f = 0; f < solid.num_triangles(); ++f) {
    if (rng() % 4 == 0) some.push_back(f);
  }
  TriangleMesh mesh = Reversed(solid, some);
  REQUIRE(AnalyzeTopology(mesh).inconsistent_edges > 0);
  const OrientationReport report = OrientOutward(&mesh);
  CHECK(report.inverted_components == 0);
  CHECK(report.flipped_triangles == static_cast<int>(some.size()));
  CHECK(SameWindings(mesh, solid));
  CHECK(AnalyzeTopology(mesh).inconsistent_edges == 0);
}

TEST_CASE("orientation: pieces are oriented each on its own; a consistent mesh is untouched") {
  // two boxes apart, one inside out
  const TriangleMesh a = MakeBox(Eigen::Vector3d(1, 1, 1));
  TriangleMesh both = a;
  const int n = a.num_vertices(), m = a.num_triangles();
  both.vertices.conservativeResize(2 * n, 3);
  both.vertices.bottomRows(n) = a.vertices.rowwise() + Eigen::RowVector3d(5, 0, 0);
  both.triangles.conservativeResize(2 * m, 3);
  both.triangles.bottomRows(m) = a.triangles.array() + n;
  std::vector<int> second;
  for (int f = m; f < 2 * m; ++f) second.push_back(f);
  TriangleMesh mesh = Reversed(both, second);
  const OrientationReport report = OrientOutward(&mesh);
  CHECK(report.inverted_components == 1);
  CHECK(report.flipped_triangles == m);
  CHECK(SameWindings(mesh, both));
  TriangleMesh consistent = both;
  const OrientationReport none = OrientOutward(&consistent);
  CHECK(none.flipped_triangles == 0);
  CHECK(none.inverted_components == 0);
}

TEST_CASE("orientation: an open mesh keeps the winding most of its triangles have") {
  // a box without its top: 10 triangles, one reversed
  const TriangleMesh box = MakeBox(Eigen::Vector3d(1, 1, 1));
  TriangleMesh open;
  open.vertices = box.vertices;
  std::vector<int> kept;
  for (int f = 0; f < box.num_triangles(); ++f) {
    double z = 0;
    for (int k = 0; k < 3; ++k) z += box.vertices(box.triangles(f, k), 2);
    if (z < 1.5 - 1e-9) kept.push_back(f);
  }
  open.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) open.triangles.row(i) = box.triangles.row(kept[i]);
  TriangleMesh mesh = Reversed(open, {3});
  const OrientationReport report = OrientOutward(&mesh);
  CHECK(report.flipped_triangles == 1);
  CHECK(SameWindings(mesh, open));
}

TEST_CASE("orientation: a Moebius strip cannot be oriented, and says so") {
  // a strip of 8 quads whose ends are joined with a half twist
  constexpr int kSegments = 8;
  TriangleMesh strip;
  strip.vertices.resize(2 * kSegments, 3);
  for (int i = 0; i < kSegments; ++i) {
    const double t = 2.0 * M_PI * i / kSegments, w = 0.5 * t;
    for (int s = 0; s < 2; ++s) {
      const double r = 1.0 + (s ? 0.3 : -0.3) * std::cos(w);
      strip.vertices.row(2 * i + s) << r * std::cos(t), r * std::sin(t),
          (s ? 0.3 : -0.3) * std::sin(w);
    }
  }
  strip.triangles.resize(2 * kSegments, 3);
  for (int i = 0; i < kSegments; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    // the last quad joins the ends with the sides swapped
    const int c = i + 1 < kSegments ? 2 * (i + 1) : 1, d = i + 1 < kSegments ? 2 * (i + 1) + 1 : 0;
    strip.triangles.row(2 * i) << a, b, d;
    strip.triangles.row(2 * i + 1) << a, d, c;
  }
  const OrientationReport report = OrientOutward(&strip);
  CHECK(report.conflicting_triangles > 0);
}

TEST_CASE("orientation: every YCB object turned inside out comes back as it was loaded",
          "[shared]") {
  // the scans' pieces meet along non-manifold edges: the whole mesh is turned back
  for (const char* name : {"003_cracker_box", "005_tomato_soup_can", "011_banana", "025_mug"}) {
    GRASP_REQUIRE_SHARED(path, std::string("meshes/ycb/") + name + "/textured.obj");
    INFO(name);
    const LoadedMesh loaded = LoadMesh(path);
    TriangleMesh flipped = Reversed(loaded.mesh, All(loaded.mesh));
    const OrientationReport report = OrientOutward(&flipped);
    CHECK(report.flipped_triangles == loaded.mesh.num_triangles());
    CHECK(SameWindings(flipped, loaded.mesh));
  }
}

}  // namespace
}  // namespace grasp::geometry
