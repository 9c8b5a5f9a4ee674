#include "geometry/mass_properties.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "geometry/mesh_check.h"
#include "geometry/mesh_io.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

constexpr double kTol = 1e-12;

/// `mesh` moved by the rigid motion X (vertices p -> X p).
TriangleMesh Transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& X) {
  TriangleMesh out = mesh;
  for (int v = 0; v < out.num_vertices(); ++v) {
    out.vertices.row(v) = (X * mesh.vertices.row(v).transpose()).transpose();
  }
  return out;
}

/// `mesh` without its triangles listed in `drop`.
TriangleMesh WithoutTriangles(const TriangleMesh& mesh, std::vector<int> drop) {
  TriangleMesh out;
  out.vertices = mesh.vertices;
  out.triangles.resize(mesh.num_triangles() - static_cast<int>(drop.size()), 3);
  int row = 0;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    if (std::find(drop.begin(), drop.end(), f) == drop.end()) {
      out.triangles.row(row++) = mesh.triangles.row(f);
    }
  }
  return out;
}

TEST_CASE("box volume, area and centroid are analytic", "[mass_properties]") {
  const TriangleMesh box = MakeBox(Eigen::Vector3d(2.0, 3.0, 5.0));
  const MassProperties mass = ComputeMassProperties(box, true);
  CHECK(mass.volume == Approx(30.0).epsilon(kTol));
  CHECK(mass.area == Approx(2.0 * (6.0 + 10.0 + 15.0)).epsilon(kTol));
  CHECK(mass.volume_centroid);
  CHECK(mass.centroid.norm() < kTol);
}

TEST_CASE("centroid follows a rigid motion, volume and area do not change", "[mass_properties]") {
  const TriangleMesh l = MakeLShape();
  const Eigen::Vector3d centroid_O(3.25, -1.75, 0.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng))
                     .normalized()
                     .toRotationMatrix();
    // far from the origin, where a naive divergence sum loses digits
    X.translation() = 1e4 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    const MassProperties mass = ComputeMassProperties(Transformed(l, X), true);
    CHECK(mass.volume == Approx(120.0).epsilon(1e-9));
    CHECK(mass.area == Approx(212.0).epsilon(1e-9));
    CHECK_ALL_CLOSE(mass.centroid.transpose(), (X * centroid_O).transpose(), 1e-9);
  }
}

TEST_CASE("open mesh gets the area centroid", "[mass_properties]") {
  // a 2 x 2 x 2 cube without its +z face: five unit faces of area 4, only -z off the plane z=0
  const TriangleMesh box = MakeBox(Eigen::Vector3d(2.0, 2.0, 2.0));
  std::vector<int> top;
  for (int f = 0; f < box.num_triangles(); ++f) {
    bool on_top = true;
    for (int k = 0; k < 3; ++k) on_top = on_top && box.vertices(box.triangles(f, k), 2) > 0.0;
    if (on_top) top.push_back(f);
  }
  REQUIRE(top.size() == 2);
  const TriangleMesh open = WithoutTriangles(box, top);
  const MeshTopology topology = AnalyzeTopology(open);
  REQUIRE(topology.boundary_edges == 4);

  const MassProperties mass = ComputeMassProperties(open, topology.closed());
  CHECK_FALSE(mass.volume_centroid);
  CHECK(mass.area == Approx(20.0).epsilon(kTol));
  CHECK_ALL_CLOSE(mass.centroid.transpose(), Eigen::RowVector3d(0.0, 0.0, -4.0 / 20.0), kTol);
}

TEST_CASE("inside-out mesh has negative volume and falls back to the area centroid",
          "[mass_properties]") {
  TriangleMesh box = Transformed(MakeBox(Eigen::Vector3d(1.0, 2.0, 3.0)),
                                 Eigen::Isometry3d(Eigen::Translation3d(1.0, 2.0, 3.0)));
  box.triangles.col(1).swap(box.triangles.col(2));
  const MassProperties mass = ComputeMassProperties(box, true);
  CHECK(mass.volume == Approx(-6.0).epsilon(kTol));
  CHECK_FALSE(mass.volume_centroid);
  // the surface of a box is symmetric about its centre too
  CHECK_ALL_CLOSE(mass.centroid.transpose(), Eigen::RowVector3d(1.0, 2.0, 3.0), kTol);
}

TEST_CASE("face normals are unit, outward, and zero for zero-area triangles", "[mass_properties]") {
  TriangleMesh box = MakeBox(Eigen::Vector3d(1.0, 2.0, 3.0));
  const Points3 normals = ComputeFaceNormals(box);
  REQUIRE(normals.rows() == 12);
  for (int f = 0; f < 12; ++f) {
    // a box face normal is the axis on which the three corners agree, with their sign
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double a = box.vertices(box.triangles(f, 0), k);
      if (a == box.vertices(box.triangles(f, 1), k) && a == box.vertices(box.triangles(f, 2), k)) {
        expected[k] = a > 0.0 ? 1.0 : -1.0;
      }
    }
    CHECK_ALL_CLOSE(normals.row(f), expected.transpose(), kTol);
  }

  // a triangle with a repeated corner
  TriangleMesh degenerate = box;
  degenerate.triangles.conservativeResize(13, 3);
  degenerate.triangles.row(12) << 0, 1, 0;
  CHECK(ComputeFaceNormals(degenerate).row(12).isZero());
}

TEST_CASE("vertex normals of a box point away from the centre", "[mass_properties]") {
  const TriangleMesh box = MakeBox(Eigen::Vector3d(1.0, 1.0, 1.0));
  const Points3 normals = ComputeVertexNormals(box);
  REQUIRE(normals.rows() == 8);
  for (int v = 0; v < 8; ++v) {
    CHECK(normals.row(v).norm() == Approx(1.0).epsilon(kTol));
    // inside the octant of the corner
    for (int k = 0; k < 3; ++k) CHECK(normals(v, k) * box.vertices(v, k) > 0.0);
  }
}

TEST_CASE("vertex normal of a symmetric fan is the axis", "[mass_properties]") {
  // a pyramid apex over a square: the four faces are equal, their average is +z
  TriangleMesh pyramid;
  pyramid.vertices.resize(5, 3);
  pyramid.vertices << 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0, 0, 1;
  pyramid.triangles.resize(4, 3);
  pyramid.triangles << 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
  CHECK_ALL_CLOSE(ComputeVertexNormals(pyramid).row(4), Eigen::RowVector3d(0, 0, 1), kTol);
}

TEST_CASE("ComputeMaxDistance", "[mass_properties]") {
  Points3 points(3, 3);
  points << 1, 0, 0, 0, -3, 0, 0, 0, 2;
  CHECK(ComputeMaxDistance(points, Eigen::Vector3d::Zero()) == Approx(3.0));
  CHECK(ComputeMaxDistance(points, Eigen::Vector3d(0, 1, 0)) == Approx(4.0));
  CHECK(ComputeMaxDistance(Points3(0, 3), Eigen::Vector3d::Zero()) == 0.0);
}

TEST_CASE("closed YCB mug has a positive volume centroid inside its bounding box",
          "[mass_properties][shared]") {
  GRASP_REQUIRE_SHARED(path, "meshes/ycb/025_mug/textured.obj");
  const TriangleMesh mug = LoadMesh(path).mesh;
  const MassProperties mass = ComputeMassProperties(mug, true);
  CHECK(mass.volume > 0.0);
  CHECK(mass.volume_centroid);
  const Eigen::Vector3d lower = mug.vertices.colwise().minCoeff().transpose();
  const Eigen::Vector3d upper = mug.vertices.colwise().maxCoeff().transpose();
  CHECK((mass.centroid.array() > lower.array()).all());
  CHECK((mass.centroid.array() < upper.array()).all());
  // the volume is below that of the bounding box
  CHECK(mass.volume < (upper - lower).prod());
}

}  // namespace
}  // namespace grasp::geometry
