// The object model: reference point, extent, hull and cones of a mesh.

#include "evaluator/object_model.h"

#include <array>
#include <map>

#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::evaluator {
namespace {

constexpr double kTol = 1e-12;

/// Two unit cubes touching along the edge x = y = 1: watertight but not manifold there.
geometry::TriangleMesh CubesSharingAnEdge() {
  geometry::TriangleMesh out;
  std::map<std::array<double, 3>, int> index;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  for (const Eigen::Vector3d& centre :
       {Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(1.5, 1.5, 0.5)}) {
    const geometry::TriangleMesh cube = geometry::MakeBox(Eigen::Vector3d::Ones());
    for (int f = 0; f < cube.num_triangles(); ++f) {
      Eigen::Vector3i triangle;
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d p = cube.vertices.row(cube.triangles(f, c)).transpose() + centre;
        const auto [it, added] =
            index.insert({{p.x(), p.y(), p.z()}, static_cast<int>(vertices.size())});
        if (added) vertices.push_back(p);
        triangle(c) = it->second;
      }
      triangles.push_back(triangle);
    }
  }
  out.vertices.resize(vertices.size(), 3);
  for (size_t v = 0; v < vertices.size(); ++v) out.vertices.row(v) = vertices[v].transpose();
  out.triangles.resize(triangles.size(), 3);
  for (size_t f = 0; f < triangles.size(); ++f) out.triangles.row(f) = triangles[f].transpose();
  return out;
}

TEST_CASE("the model of a box", "[object_model]") {
  const ObjectModel box = BuildObjectModel(geometry::MakeBox(Eigen::Vector3d(2, 4, 6)), "box");
  CHECK(box.closed());
  CHECK(box.mass.volume_centroid);
  CHECK(box.p_OR.norm() < kTol);
  CHECK(box.r_max == Approx(std::sqrt(1.0 + 4.0 + 9.0)));
  CHECK(box.hull_vertices.size() == 8);
  CHECK(box.hull_triangles.rows() == 12);
  CHECK(box.cones.offsets.size() == 9);
}

TEST_CASE("a watertight non-manifold mesh keeps its volume centroid", "[object_model]") {
  const ObjectModel model = BuildObjectModel(CubesSharingAnEdge(), "two cubes");
  CHECK(model.topology.non_manifold_edges == 1);
  CHECK(model.topology.boundary_edges == 0);
  CHECK_FALSE(model.closed());
  CHECK(model.topology.watertight());
  CHECK(model.mass.volume_centroid);
  CHECK(model.mass.volume == Approx(2.0));
  CHECK_ALL_CLOSE(model.p_OR, Eigen::Vector3d(1.0, 1.0, 0.5), kTol);
}

TEST_CASE("an unusable mesh is refused with its name", "[object_model]") {
  geometry::TriangleMesh empty;
  CHECK_THROWS_WITH(BuildObjectModel(empty, "nothing.obj"), Catch::Contains("nothing.obj"));
  geometry::TriangleMesh flat = geometry::MakeBox(Eigen::Vector3d(1, 1, 1));
  flat.vertices.col(2).setZero();
  CHECK_THROWS_AS(BuildObjectModel(flat, "flat.obj"), geometry::MeshError);
}

}  // namespace
}  // namespace grasp::evaluator
