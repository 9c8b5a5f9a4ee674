#include "geometry/convex_hull.h"

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/mesh_check.h"
#include "test_common.h"

namespace grasp::geometry {
namespace {

constexpr double kTol = 1e-12;

/// The hull as a mesh over the input points.
TriangleMesh AsMesh(const Points3& points, const ConvexHull3& hull) {
  TriangleMesh mesh;
  mesh.vertices = points;
  mesh.triangles = hull.triangles;
  return mesh;
}

/// Largest signed distance of a point above a hull triangle's plane (<= 0 when every point is
/// on the inner side of every triangle), relative to the extent of the points.
double MaxOutsideDistance(const Points3& points, const ConvexHull3& hull) {
  double worst = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < hull.triangles.rows(); ++f) {
    const Eigen::Vector3d a = points.row(hull.triangles(f, 0)).transpose();
    const Eigen::Vector3d b = points.row(hull.triangles(f, 1)).transpose();
    const Eigen::Vector3d c = points.row(hull.triangles(f, 2)).transpose();
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    for (int i = 0; i < points.rows(); ++i) {
      worst = std::max(worst, n.dot(points.row(i).transpose() - a));
    }
  }
  return worst;
}

/// Points with normal coordinates from a fixed seed.
Points3 GaussianCloud(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Points3 points(count, 3);
  for (int i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) points(i, k) = normal(rng);
  }
  return points;
}

TEST_CASE("hull of a cube with interior and face points is its 8 corners", "[convex_hull]") {
  // corners of [-1, 1]^3 at rows 3, 5, ...; interior, face-centre and edge points in between
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> inside(-0.9, 0.9);
  std::vector<Eigen::Vector3d> rows;
  std::vector<int> corners;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 2; ++j) rows.emplace_back(inside(rng), inside(rng), inside(rng));
    corners.push_back(static_cast<int>(rows.size()));
    rows.emplace_back(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0);
  }
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    centre[k] = 1.0;
    rows.push_back(centre);
    rows.push_back(-centre);
  }
  rows.emplace_back(1.0, 1.0, 0.0);
  Points3 points(static_cast<int>(rows.size()), 3);
  for (std::size_t i = 0; i < rows.size(); ++i) points.row(i) = rows[i].transpose();

  std::string error;
  const auto hull = ComputeConvexHull(points, &error);
  REQUIRE(hull);
  CHECK(error.empty());
  CHECK(hull->vertex_indices == corners);
  CHECK(hull->volume == Approx(8.0).epsilon(kTol));
  CHECK(hull->area == Approx(24.0).epsilon(kTol));
  CHECK(hull->triangles.rows() == 12);
  CHECK(AnalyzeTopology(AsMesh(points, *hull)).closed());
  CHECK(MaxOutsideDistance(points, *hull) < kTol);

  // every corner is joined to its three cube neighbours (and maybe face diagonals)
  REQUIRE(hull->neighbors.size() == 8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = points.row(hull->vertex_indices[i]).transpose();
    int cube_edges = 0;
    for (int j : hull->neighbors[i]) {
      const double d = (points.row(hull->vertex_indices[j]).transpose() - p).norm();
      CHECK((std::abs(d - 2.0) < kTol || std::abs(d - 2.0 * std::sqrt(2.0)) < kTol));
      if (std::abs(d - 2.0) < kTol) ++cube_edges;
    }
    CHECK(cube_edges == 3);
  }
}

TEST_CASE("hull of a random cloud contains every point", "[convex_hull]") {
  const Points3 points = GaussianCloud(500, 11);
  const auto hull = ComputeConvexHull(points);
  REQUIRE(hull);
  const TriangleMesh mesh = AsMesh(points, *hull);
  const MeshTopology topology = AnalyzeTopology(mesh);
  CHECK(topology.closed());
  const int num_vertices = static_cast<int>(hull->vertex_indices.size());
  CHECK(num_vertices - topology.num_edges + mesh.num_triangles() == 2);
  CHECK(MaxOutsideDistance(points, *hull) < 1e-9);

  // vertex indices ascending and distinct; neighbours symmetric, one per edge end
  for (int i = 1; i < num_vertices; ++i) {
    CHECK(hull->vertex_indices[i - 1] < hull->vertex_indices[i]);
  }
  int adjacency = 0;
  for (int i = 0; i < num_vertices; ++i) {
    for (int j : hull->neighbors[i]) {
      const auto& back = hull->neighbors[j];
      CHECK(std::find(back.begin(), back.end(), i) != back.end());
      ++adjacency;
    }
  }
  CHECK(adjacency == 2 * topology.num_edges);

  // the support point in any direction is a hull vertex
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d d(normal(rng), normal(rng), normal(rng));
    Eigen::Index best;
    (points * d).maxCoeff(&best);
    CHECK(std::binary_search(hull->vertex_indices.begin(), hull->vertex_indices.end(),
                             static_cast<int>(best)));
  }

  // volume by Monte Carlo: the fraction of uniform samples of the box inside all planes
  const Eigen::Vector3d lower = points.colwise().minCoeff().transpose();
  const Eigen::Vector3d upper = points.colwise().maxCoeff().transpose();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int samples = 200000;
  int inside = 0;
  std::vector<Eigen::Vector3d> normals, origins;
  for (int f = 0; f < hull->triangles.rows(); ++f) {
    const Eigen::Vector3d a = points.row(hull->triangles(f, 0)).transpose();
    const Eigen::Vector3d b = points.row(hull->triangles(f, 1)).transpose();
    const Eigen::Vector3d c = points.row(hull->triangles(f, 2)).transpose();
    normals.push_back((b - a).cross(c - a));
    origins.push_back(a);
  }
  for (int s = 0; s < samples; ++s) {
    const Eigen::Vector3d p =
        lower + (upper - lower).cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    bool in = true;
    for (std::size_t f = 0; f < normals.size() && in; ++f) in = normals[f].dot(p - origins[f]) <= 0;
    inside += in;
  }
  const double box = (upper - lower).prod();
  const double fraction = static_cast<double>(inside) / samples;
  // four standard deviations of the estimate
  const double sigma = box * std::sqrt(fraction * (1.0 - fraction) / samples);
  CHECK(std::abs(hull->volume - fraction * box) < 4.0 * sigma);

  // the area sums the triangles
  double area = 0.0;
  for (const auto& n : normals) area += 0.5 * n.norm();
  CHECK(hull->area == Approx(area).epsilon(1e-12));
}

TEST_CASE("hull is invariant under a rigid motion", "[convex_hull]") {
  const Points3 points = GaussianCloud(200, 13);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() << 10.0, -20.0, 30.0;
  Points3 moved(points.rows(), 3);
  for (int i = 0; i < points.rows(); ++i)
    moved.row(i) = (X * points.row(i).transpose()).transpose();
  const auto a = ComputeConvexHull(points);
  const auto b = ComputeConvexHull(moved);
  REQUIRE(a);
  REQUIRE(b);
  CHECK(a->vertex_indices == b->vertex_indices);
  CHECK(b->volume == Approx(a->volume).epsilon(1e-10));
  CHECK(b->area == Approx(a->area).epsilon(1e-10));
}

TEST_CASE("hull of unusable input is nullopt with a message and prints nothing", "[convex_hull]") {
  std::string error;
  SECTION("flat") {
    Points3 flat(5, 3);
    flat << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0.3, 0.2, 0;
    std::optional<ConvexHull3> hull;
    const std::string printed =
        testing::CaptureOutput([&] { hull = ComputeConvexHull(flat, &error); });
    CHECK_FALSE(hull);
    CHECK(printed.empty());
    CHECK_THAT(error, Catch::Matchers::Contains("three dimensions"));
  }
  SECTION("collinear") {
    Points3 line(4, 3);
    line << 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3;
    std::optional<ConvexHull3> hull;
    const std::string printed =
        testing::CaptureOutput([&] { hull = ComputeConvexHull(line, &error); });
    CHECK_FALSE(hull);
    CHECK(printed.empty());
    CHECK_FALSE(error.empty());
  }
  SECTION("too few") {
    Points3 three(3, 3);
    three << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    CHECK_FALSE(ComputeConvexHull(three, &error));
    CHECK_THAT(error, Catch::Matchers::Contains("at least 4"));
  }
  SECTION("not finite") {
    Points3 cloud = GaussianCloud(10, 1);
    cloud(4, 1) = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(ComputeConvexHull(cloud, &error));
    CHECK_THAT(error, Catch::Matchers::Contains("point 4"));
  }
  SECTION("no error pointer") {
    Points3 three(3, 3);
    three.setZero();
    CHECK_FALSE(ComputeConvexHull(three));
  }
}

TEST_CASE("duplicate points give one hull vertex each", "[convex_hull]") {
  Points3 points(16, 3);
  for (int i = 0; i < 16; ++i) {
    const int c = i % 8;
    points.row(i) << (c & 1 ? 1.0 : 0.0), (c & 2 ? 1.0 : 0.0), (c & 4 ? 1.0 : 0.0);
  }
  const auto hull = ComputeConvexHull(points);
  REQUIRE(hull);
  CHECK(hull->vertex_indices.size() == 8);
  CHECK(hull->volume == Approx(1.0).epsilon(kTol));
}

}  // namespace
}  // namespace grasp::geometry
