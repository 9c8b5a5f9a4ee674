#include "geometry/shapes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/mass_properties.h"
#include "geometry/mesh_check.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

constexpr double kTol = 1e-12;

/// Smallest value of n . (triangle centroid - center) over the triangles, n the unit normal
/// from the winding: positive when a star-shaped mesh about `center` is wound outward.
double MinOutwardness(const TriangleMesh& mesh, const Eigen::Vector3d& center) {
  double worst = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    worst = std::min(worst, n.dot((a + b + c) / 3.0 - center));
  }
  return worst;
}

TEST_CASE("MakeBox is a closed outward box centred at the origin", "[shapes]") {
  const Eigen::Vector3d size(2.0, 3.0, 4.0);
  const TriangleMesh box = MakeBox(size);
  REQUIRE(box.num_vertices() == 8);
  REQUIRE(box.num_triangles() == 12);

  // the corners are exactly the 8 sign combinations of size / 2
  for (int v = 0; v < 8; ++v) {
    for (int k = 0; k < 3; ++k) CHECK(std::abs(box.vertices(v, k)) == 0.5 * size[k]);
  }
  CHECK_ALL_CLOSE(box.vertices.colwise().mean(), Eigen::RowVector3d::Zero(), kTol);

  const MeshTopology topology = AnalyzeTopology(box);
  CHECK(topology.closed());
  CHECK(topology.num_edges == 18);
  CHECK(MinOutwardness(box, Eigen::Vector3d::Zero()) > 0.0);

  const MassProperties mass = ComputeMassProperties(box, true);
  CHECK(mass.volume == Approx(2.0 * 3.0 * 4.0).epsilon(kTol));
  CHECK(mass.area == Approx(2.0 * (6.0 + 8.0 + 12.0)).epsilon(kTol));
}

TEST_CASE("MakeBox rejects non-positive sizes", "[shapes]") {
  CHECK_THROWS_AS(MakeBox(Eigen::Vector3d(1.0, 0.0, 1.0)), std::invalid_argument);
  CHECK_THROWS_AS(MakeBox(Eigen::Vector3d(1.0, 1.0, -2.0)), std::invalid_argument);
  CHECK_THROWS_AS(MakeBox(Eigen::Vector3d(1.0, NAN, 1.0)), std::invalid_argument);
}

TEST_CASE("MakeLShape is the union of two 3 x 10 x 2 boxes with no internal face", "[shapes]") {
  const TriangleMesh l = MakeLShape();
  const MeshTopology topology = AnalyzeTopology(l);
  REQUIRE(topology.closed());
  // Euler characteristic of a sphere
  CHECK(l.num_vertices() - topology.num_edges + l.num_triangles() == 2);

  // the first box spans [-1.5, 1.5] x [-5, 5]; the second [1.5, 11.5] x [-5, -2]
  const Eigen::RowVector3d lower = l.vertices.colwise().minCoeff();
  const Eigen::RowVector3d upper = l.vertices.colwise().maxCoeff();
  CHECK_ALL_CLOSE(lower, Eigen::RowVector3d(-1.5, -5.0, -1.0), kTol);
  CHECK_ALL_CLOSE(upper, Eigen::RowVector3d(11.5, 5.0, 1.0), kTol);

  // volume 2 * 3 * 10 * 2 and the centroid of the two box centroids (0, 0, 0), (6.5, -3.5, 0)
  const MassProperties mass = ComputeMassProperties(l, true);
  CHECK(mass.volume_centroid);
  CHECK(mass.volume == Approx(2.0 * 3.0 * 10.0 * 2.0).epsilon(kTol));
  CHECK_ALL_CLOSE(mass.centroid.transpose(), Eigen::RowVector3d(3.25, -1.75, 0.0), kTol);

  // top and bottom 2 * 60, walls 2 * perimeter 46: an internal 3 x 2 wall would add 12
  CHECK(mass.area == Approx(2.0 * 60.0 + 2.0 * 46.0).epsilon(kTol));

  // every vertex is a corner of the L (no vertex on the interface x = 1.5, y < -2)
  for (int v = 0; v < l.num_vertices(); ++v) {
    const double x = l.vertices(v, 0), y = l.vertices(v, 1);
    CHECK_FALSE((x == 1.5 && y < -2.0));
  }
}

TEST_CASE("MakeLShape scales with its size", "[shapes]") {
  const Eigen::Vector3d size(1.0, 4.0, 0.5);
  const TriangleMesh l = MakeLShape(size);
  REQUIRE(AnalyzeTopology(l).closed());
  const MassProperties mass = ComputeMassProperties(l, true);
  CHECK(mass.volume == Approx(2.0 * size.prod()).epsilon(kTol));
  // second box centred at (0.5 + 2, -2 + 0.5, 0): the centroid is half of it
  CHECK(mass.centroid.x() == Approx(1.25).epsilon(kTol));
  CHECK(mass.centroid.y() == Approx(-0.75).epsilon(kTol));
  CHECK(std::abs(mass.centroid.z()) < kTol);
}

TEST_CASE("MakeCylinder is a closed outward prism whose volume approaches pi r^2 h", "[shapes]") {
  const double radius = 0.7, height = 2.5;
  for (int segments : {3, 8, 64, 1024}) {
    INFO("segments " << segments);
    const TriangleMesh cylinder = MakeCylinder(radius, height, segments);
    CHECK(cylinder.num_vertices() == 2 * segments + 2);
    CHECK(cylinder.num_triangles() == 4 * segments);
    const MeshTopology topology = AnalyzeTopology(cylinder);
    REQUIRE(topology.closed());
    CHECK(cylinder.num_vertices() - topology.num_edges + cylinder.num_triangles() == 2);
    CHECK(MinOutwardness(cylinder, Eigen::Vector3d::Zero()) > 0.0);

    // a regular n-gon prism has volume n/2 r^2 sin(2 pi / n) h
    const MassProperties mass = ComputeMassProperties(cylinder, true);
    const double prism =
        0.5 * segments * radius * radius * std::sin(2.0 * M_PI / segments) * height;
    CHECK(mass.volume == Approx(prism).epsilon(1e-12));
    CHECK(mass.centroid.norm() < 1e-12);
  }
  const double exact = M_PI * radius * radius * height;
  CHECK(ComputeMassProperties(MakeCylinder(radius, height, 1024), true).volume ==
        Approx(exact).epsilon(1e-4));
}

TEST_CASE("MakeCylinder rejects bad arguments", "[shapes]") {
  CHECK_THROWS_AS(MakeCylinder(1.0, 1.0, 2), std::invalid_argument);
  CHECK_THROWS_AS(MakeCylinder(0.0, 1.0, 8), std::invalid_argument);
  CHECK_THROWS_AS(MakeCylinder(1.0, -1.0, 8), std::invalid_argument);
}

}  // namespace
}  // namespace grasp::geometry
