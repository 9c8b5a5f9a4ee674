#include "geometry/sphere_directions.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/mesh.h"
#include "geometry/mesh_check.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

constexpr double kTol = 1e-12;
constexpr double kDegree = M_PI / 180.0;

/// The triangulation of a direction set as a mesh on the unit sphere.
TriangleMesh AsMesh(const DirectionSet& set) {
  TriangleMesh mesh;
  mesh.vertices = set.directions;
  mesh.triangles = set.triangles;
  return mesh;
}

/// Checks the properties every direction set has: unit directions, positive weights summing to
/// 4 pi, a closed consistently oriented triangulation of genus 0, wound outward.
void CheckSphere(const DirectionSet& set) {
  REQUIRE(set.weights.size() == set.size());
  for (int d = 0; d < set.size(); ++d) {
    CHECK(set.directions.row(d).norm() == Approx(1.0).epsilon(kTol));
    CHECK(set.weights[d] > 0.0);
  }
  CHECK(set.weights.sum() == Approx(4.0 * M_PI).epsilon(kTol));

  const TriangleMesh mesh = AsMesh(set);
  const MeshTopology topology = AnalyzeTopology(mesh);
  CHECK(topology.closed());
  CHECK(mesh.num_vertices() - topology.num_edges + mesh.num_triangles() == 2);
  // every triangle is used and wound counter-clockwise seen from outside
  std::set<int> used;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose();
    CHECK((b - a).cross(c - a).dot(a + b + c) > 0.0);
    for (int k = 0; k < 3; ++k) used.insert(mesh.triangles(f, k));
  }
  CHECK(static_cast<int>(used.size()) == set.size());
  // no direction is repeated
  for (int i = 0; i < set.size(); ++i) {
    for (int j = i + 1; j < set.size(); ++j) {
      if ((set.directions.row(i) - set.directions.row(j)).norm() < 1e-9) FAIL("repeated " << i);
    }
  }
}

/// Quadrature of f over the sphere with the weights of `set`.
template <typename F>
double Integrate(const DirectionSet& set, F f) {
  double sum = 0.0;
  for (int d = 0; d < set.size(); ++d) sum += set.weights[d] * f(set.directions.row(d));
  return sum;
}

TEST_CASE("SphericalGrid(10) is the paper's 614 directions", "[sphere_directions]") {
  const DirectionSet grid = SphericalGrid(10.0);
  REQUIRE(grid.size() == 17 * 36 + 2);
  CheckSphere(grid);

  // each direction has theta and phi on multiples of 10 degrees; the poles appear once
  int poles = 0;
  for (int d = 0; d < grid.size(); ++d) {
    const Eigen::Vector3d u = grid.directions.row(d).transpose();
    const double theta = std::acos(std::clamp(u.z(), -1.0, 1.0)) / kDegree;
    CHECK(std::abs(theta - std::round(theta / 10.0) * 10.0) < 1e-9);
    if (std::abs(u.z()) > 1.0 - 1e-12) {
      ++poles;
      continue;
    }
    const double phi = std::atan2(u.y(), u.x()) / kDegree;
    CHECK(std::abs(phi - std::round(phi / 10.0) * 10.0) < 1e-9);
  }
  CHECK(poles == 2);
}

TEST_CASE("SphericalGrid weights are the solid angles of the cells", "[sphere_directions]") {
  const DirectionSet grid = SphericalGrid(30.0);
  REQUIRE(grid.size() == 5 * 12 + 2);
  CheckSphere(grid);
  for (int d = 0; d < grid.size(); ++d) {
    const double z = grid.directions(d, 2);
    const double theta = std::acos(std::clamp(z, -1.0, 1.0));
    const double half = 15.0 * kDegree;
    // a pole cap of half-angle 15 degrees, or a twelfth of the band theta +- 15 degrees
    const double expected =
        std::abs(z) > 1.0 - 1e-12
            ? 2.0 * M_PI * (1.0 - std::cos(half))
            : 2.0 * M_PI * (std::cos(theta - half) - std::cos(theta + half)) / 12.0;
    CHECK(grid.weights[d] == Approx(expected).epsilon(1e-12));
  }
}

TEST_CASE("SphericalGrid at other steps", "[sphere_directions]") {
  for (double step : {90.0, 45.0, 20.0, 5.0, 180.0 / 7.0}) {
    INFO("step " << step);
    const int n = static_cast<int>(std::round(180.0 / step));
    const DirectionSet grid = SphericalGrid(step);
    CHECK(grid.size() == (n - 1) * 2 * n + 2);
    CheckSphere(grid);
  }
}

TEST_CASE("SphericalGrid rejects steps that do not divide 180", "[sphere_directions]") {
  CHECK_THROWS_AS(SphericalGrid(7.0), std::invalid_argument);
  CHECK_THROWS_AS(SphericalGrid(0.0), std::invalid_argument);
  CHECK_THROWS_AS(SphericalGrid(-10.0), std::invalid_argument);
  CHECK_THROWS_AS(SphericalGrid(180.0), std::invalid_argument);
  CHECK_THROWS_AS(SphericalGrid(NAN), std::invalid_argument);
}

TEST_CASE("GeodesicDome has 10 * 4^level + 2 directions", "[sphere_directions]") {
  const int expected[] = {12, 42, 162, 642, 2562};
  for (int level = 0; level <= 4; ++level) {
    INFO("level " << level);
    const DirectionSet dome = GeodesicDome(level);
    CHECK(dome.size() == expected[level]);
    CHECK(dome.triangles.rows() == 20 * (1 << (2 * level)));
    CheckSphere(dome);
  }
}

TEST_CASE("GeodesicDome level 0 is the regular icosahedron", "[sphere_directions]") {
  const DirectionSet dome = GeodesicDome(0);
  // every vertex has five neighbours at the icosahedron's edge angle, equal weights
  const double edge_cos = 1.0 / std::sqrt(5.0);
  for (int i = 0; i < 12; ++i) {
    int neighbours = 0;
    for (int j = 0; j < 12; ++j) {
      if (i != j &&
          std::abs(dome.directions.row(i).dot(dome.directions.row(j)) - edge_cos) < 1e-12) {
        ++neighbours;
      }
    }
    CHECK(neighbours == 5);
    CHECK(dome.weights[i] == Approx(4.0 * M_PI / 12.0).epsilon(kTol));
  }
}

TEST_CASE("GeodesicDome rejects levels outside [0, 8]", "[sphere_directions]") {
  CHECK_THROWS_AS(GeodesicDome(-1), std::invalid_argument);
  CHECK_THROWS_AS(GeodesicDome(9), std::invalid_argument);
}

TEST_CASE("the dome integrates low degrees exactly and converges on a smooth function",
          "[sphere_directions]") {
  // an icosahedrally symmetric rule with total weight 4 pi is exact up to degree 5:
  // z^2 integrates to 4 pi / 3 and x^2 y^2 to 4 pi / 15
  auto z2 = [](const Eigen::RowVector3d& u) { return u.z() * u.z(); };
  auto x2y2 = [](const Eigen::RowVector3d& u) { return u.x() * u.x() * u.y() * u.y(); };
  for (int level = 0; level <= 4; ++level) {
    const DirectionSet dome = GeodesicDome(level);
    CHECK(Integrate(dome, z2) == Approx(4.0 * M_PI / 3.0).epsilon(kTol));
    CHECK(Integrate(dome, x2y2) == Approx(4.0 * M_PI / 15.0).epsilon(kTol));
  }

  // exp(2 a.u) with |a| = 1 integrates to 2 pi sinh(2); the error shrinks ~4x per level
  const Eigen::RowVector3d a = Eigen::RowVector3d(0.3, -0.5, 0.8).normalized();
  auto smooth = [&](const Eigen::RowVector3d& u) { return std::exp(2.0 * a.dot(u)); };
  const double exact = 2.0 * M_PI * std::sinh(2.0);
  double previous = std::abs(Integrate(GeodesicDome(2), smooth) - exact);
  for (int level = 3; level <= 6; ++level) {
    const double error = std::abs(Integrate(GeodesicDome(level), smooth) - exact);
    INFO("level " << level << " error " << error);
    CHECK(error < previous / 3.0);
    previous = error;
  }
  CHECK(previous < 1e-8 * exact);
}

TEST_CASE("the spherical grid quadrature converges with the step", "[sphere_directions]") {
  auto z2 = [](const Eigen::RowVector3d& u) { return u.z() * u.z(); };
  const double exact = 4.0 * M_PI / 3.0;
  double previous = std::numeric_limits<double>::infinity();
  for (double step : {30.0, 15.0, 10.0, 5.0, 2.0}) {
    const double error = std::abs(Integrate(SphericalGrid(step), z2) - exact);
    INFO("step " << step << " error " << error);
    CHECK(error < previous);
    previous = error;
  }
  CHECK(previous < 1e-3 * exact);
}

}  // namespace
}  // namespace grasp::geometry
