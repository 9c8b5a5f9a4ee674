#include "geometry/vertex_cones.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/mass_properties.h"
#include "geometry/mesh_check.h"
#include "geometry/shapes.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

constexpr double kTol = 1e-12;

/// A cube of side 2 centred at the origin whose faces are fans of 4 triangles about a face
/// centre: vertices 0-7 are the corners (bit k set: coordinate k is +1), 8-13 the face centres.
/// Every corner sees the same two triangles on each of its three faces.
TriangleMesh FannedCube() {
  TriangleMesh mesh;
  mesh.vertices.resize(14, 3);
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 3; ++k) mesh.vertices(i, k) = (i >> k & 1) ? 1.0 : -1.0;
  }
  // each face as its corner loop, counter-clockwise seen from outside
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  mesh.triangles.resize(24, 3);
  for (int f = 0; f < 6; ++f) {
    Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 4; ++k) centre += 0.25 * mesh.vertices.row(faces[f][k]);
    mesh.vertices.row(8 + f) = centre;
    for (int k = 0; k < 4; ++k) {
      mesh.triangles.row(4 * f + k) << 8 + f, faces[f][k], faces[f][(k + 1) % 4];
    }
  }
  return mesh;
}

/// Axis `i` of vertex `v` as a column vector.
Eigen::Vector3d Axis(const VertexCones& cones, int v, int i) {
  return cones.axes.row(cones.offsets[v] + i).transpose();
}

TEST_CASE("compressed rows cover every vertex and axes are unit", "[vertex_cones]") {
  const TriangleMesh l = MakeLShape();
  const VertexCones cones = ComputeVertexCones(l);
  REQUIRE(cones.offsets.size() == static_cast<std::size_t>(l.num_vertices() + 1));
  CHECK(cones.offsets.front() == 0);
  CHECK(cones.offsets.back() == cones.axes.rows());
  for (int v = 0; v < l.num_vertices(); ++v) {
    CHECK(cones.num_axes(v) >= 1);
    for (int i = 0; i < cones.num_axes(v); ++i) {
      CHECK(Axis(cones, v, i).norm() == Approx(1.0).epsilon(kTol));
    }
  }
}

TEST_CASE("a box corner has three inward face axes and the averaged one", "[vertex_cones]") {
  const Eigen::Vector3d size(1.0, 2.0, 3.0);
  const TriangleMesh box = MakeBox(size);
  const VertexCones cones = ComputeVertexCones(box);
  for (int v = 0; v < 8; ++v) {
    INFO("vertex " << v);
    REQUIRE(cones.num_axes(v) == 4);
    const Eigen::Vector3d corner = box.vertices.row(v).transpose();

    // the first three are -sign(corner_k) e_k, each once
    std::vector<int> seen(3, 0);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d axis = Axis(cones, v, i);
      Eigen::Index k;
      axis.cwiseAbs().maxCoeff(&k);
      Eigen::Vector3d expected = Eigen::Vector3d::Zero();
      expected[k] = corner[k] > 0.0 ? -1.0 : 1.0;
      CHECK_ALL_CLOSE(axis.transpose(), expected.transpose(), kTol);
      ++seen[k];
    }
    CHECK(seen == std::vector<int>{1, 1, 1});

    // the averaged axis weighs each face normal by the area of the corner's triangles on it
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for (int f = 0; f < box.num_triangles(); ++f) {
      const auto t = box.triangles.row(f);
      if (t[0] != v && t[1] != v && t[2] != v) continue;
      for (int k = 0; k < 3; ++k) {
        if (box.vertices(t[0], k) == corner[k] && box.vertices(t[1], k) == corner[k] &&
            box.vertices(t[2], k) == corner[k]) {
          const double area = 0.5 * size[(k + 1) % 3] * size[(k + 2) % 3];
          expected[k] -= (corner[k] > 0.0 ? 1.0 : -1.0) * area;
        }
      }
    }
    const Eigen::Vector3d average = Axis(cones, v, 3);
    CHECK_ALL_CLOSE(average.transpose(), expected.normalized().transpose(), kTol);
    // inward: strictly inside the corner's octant seen from the corner
    for (int k = 0; k < 3; ++k) CHECK(average[k] * corner[k] < 0.0);
  }
}

TEST_CASE("a symmetric cube corner averages to minus the corner direction", "[vertex_cones]") {
  const TriangleMesh cube = FannedCube();
  REQUIRE(AnalyzeTopology(cube).closed());
  REQUIRE(ComputeMassProperties(cube, true).volume == Approx(8.0));
  const VertexCones cones = ComputeVertexCones(cube);
  for (int v = 0; v < 8; ++v) {
    REQUIRE(cones.num_axes(v) == 4);
    const Eigen::Vector3d corner = cube.vertices.row(v).transpose();
    CHECK_ALL_CLOSE(Axis(cones, v, 3).transpose(), -corner.normalized().transpose(), kTol);
  }
  // a vertex inside a flat face has the one inward face normal
  for (int v = 8; v < 14; ++v) {
    REQUIRE(cones.num_axes(v) == 1);
    const Eigen::Vector3d centre = cube.vertices.row(v).transpose();
    CHECK_ALL_CLOSE(Axis(cones, v, 0).transpose(), -centre.transpose(), kTol);
  }
}

TEST_CASE("the averaged axis is minus the vertex normal", "[vertex_cones]") {
  const TriangleMesh cylinder = MakeCylinder(1.0, 2.0, 12);
  const VertexCones cones = ComputeVertexCones(cylinder);
  const Points3 normals = ComputeVertexNormals(cylinder);
  for (int v = 0; v < cylinder.num_vertices(); ++v) {
    const Eigen::Vector3d last = Axis(cones, v, cones.num_axes(v) - 1);
    // the last axis is the averaged one unless that duplicated a face normal
    if (last.dot(-normals.row(v).transpose()) > 1.0 - 1e-9) continue;
    bool duplicate = false;
    for (int i = 0; i < cones.num_axes(v); ++i) {
      duplicate = duplicate ||
                  Axis(cones, v, i).dot(-normals.row(v).transpose()) > std::cos(1.0 * M_PI / 180.0);
    }
    CHECK(duplicate);
  }
}

TEST_CASE("distinct_angle_deg decides which face normals are one", "[vertex_cones]") {
  // two triangles folded by 0.5 degrees along the edge 0-1
  const double fold = 0.5 * M_PI / 180.0;
  TriangleMesh hinge;
  hinge.vertices.resize(4, 3);
  hinge.vertices << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -std::cos(fold), std::sin(fold);
  hinge.triangles.resize(2, 3);
  hinge.triangles << 0, 1, 2, 1, 0, 3;

  // within 1 degree: one axis, -z
  const VertexCones coarse = ComputeVertexCones(hinge);
  REQUIRE(coarse.num_axes(0) == 1);
  CHECK_ALL_CLOSE(Axis(coarse, 0, 0).transpose(), Eigen::RowVector3d(0, 0, -1), kTol);
  CHECK(coarse.num_axes(2) == 1);

  // within 0.1 degrees: both face normals and their average, 0.25 degrees from each
  VertexConeParams params;
  params.distinct_angle_deg = 0.1;
  const VertexCones fine = ComputeVertexCones(hinge, params);
  REQUIRE(fine.num_axes(0) == 3);
  const double angle = std::acos(std::min(1.0, Axis(fine, 0, 2).dot(Axis(fine, 0, 0))));
  CHECK(angle * 180.0 / M_PI == Approx(0.25).epsilon(1e-6));
  // a vertex of one triangle only has that normal
  CHECK(fine.num_axes(2) == 1);
}

TEST_CASE("unused vertices get no axis, opposite faces average to nothing", "[vertex_cones]") {
  TriangleMesh sheet;
  sheet.vertices.resize(4, 3);
  sheet.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5;
  sheet.triangles.resize(2, 3);
  sheet.triangles << 0, 1, 2, 0, 2, 1;
  const VertexCones cones = ComputeVertexCones(sheet);
  CHECK(cones.num_axes(3) == 0);
  for (int v = 0; v < 3; ++v) {
    REQUIRE(cones.num_axes(v) == 2);
    CHECK_ALL_CLOSE(Axis(cones, v, 0).transpose(), Eigen::RowVector3d(0, 0, -1), kTol);
    CHECK_ALL_CLOSE(Axis(cones, v, 1).transpose(), Eigen::RowVector3d(0, 0, 1), kTol);
  }
}

TEST_CASE("zero-area triangles contribute no axis", "[vertex_cones]") {
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0;
  mesh.triangles.resize(2, 3);
  // the second triangle is collinear
  mesh.triangles << 0, 1, 2, 0, 1, 3;
  const VertexCones cones = ComputeVertexCones(mesh);
  CHECK(cones.num_axes(0) == 1);
  CHECK(cones.num_axes(3) == 0);
}

}  // namespace
}  // namespace grasp::geometry
