#include "planner/surface_sampler.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "geometry/shapes.h"
#include "planner/random.h"
#include "planner_fixtures.h"
#include "test_common.h"

namespace grasp::planner {
namespace {

TEST_CASE("surface_sampler: points lie on their triangle with its outward normal") {
  const geometry::TriangleMesh mesh = testing::SmallCylinder();
  const SurfaceSampler sampler(mesh);
  std::mt19937_64 rng = DrawEngine(5, 0);
  for (int i = 0; i < 500; ++i) {
    const SurfacePoint s = sampler.Draw(rng);
    REQUIRE(s.triangle >= 0);
    REQUIRE(s.triangle < mesh.num_triangles());
    const testing::NearestSurface nearest = testing::NearestOnMesh(mesh, s.p_OS);
    CHECK(nearest.distance < 1e-12);
    CHECK((s.n_O - testing::FaceNormal(mesh, s.triangle)).norm() < 1e-12);
  }
}

TEST_CASE("surface_sampler: the box's faces are hit in proportion to their area") {
  // 40 x 60 x 100 mm: the faces normal to x, y and z have areas 6000, 4000 and 2400 mm^2 each
  const geometry::TriangleMesh mesh = testing::SmallBox();
  const SurfaceSampler sampler(mesh);
  CHECK(sampler.area() == Approx(2 * (0.04 * 0.06 + 0.04 * 0.10 + 0.06 * 0.10)).epsilon(1e-12));
  std::mt19937_64 rng = DrawEngine(5, 1);
  constexpr int kCount = 60000;
  Eigen::Vector3d counts = Eigen::Vector3d::Zero();
  for (int i = 0; i < kCount; ++i) {
    const SurfacePoint s = sampler.Draw(rng);
    int axis = 0;
    s.n_O.cwiseAbs().maxCoeff(&axis);
    counts(axis) += 1.0;
  }
  const Eigen::Vector3d expected =
      Eigen::Vector3d(0.06 * 0.10, 0.04 * 0.10, 0.04 * 0.06) / (0.5 * sampler.area());
  for (int k = 0; k < 3; ++k) {
    INFO("axis " << k);
    CHECK(std::abs(counts(k) / kCount - expected(k)) < 0.01);
  }
}

TEST_CASE("surface_sampler: a mesh without area is refused") {
  geometry::TriangleMesh flat;
  flat.vertices.resize(3, 3);
  flat.vertices << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  flat.triangles.resize(1, 3);
  flat.triangles << 0, 1, 2;
  CHECK_THROWS_AS(SurfaceSampler(flat), std::invalid_argument);
}

}  // namespace
}  // namespace grasp::planner
