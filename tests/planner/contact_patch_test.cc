// Contact patches (planner/contact_patch.h): hull corners of face-plane points, and a face's ray
// grid on a box.

#include "planner/contact_patch.h"

#include <catch2/catch.hpp>

#include "geometry/shapes.h"
#include "planner_fixtures.h"
#include "test_common.h"

namespace grasp::planner {
namespace {

PatchHit Hit(double x, double y) {
  PatchHit h;
  h.q = Eigen::Vector2d(x, y);
  h.contact.p_OC = Eigen::Vector3d(x, y, 0.0);
  return h;
}

TEST_CASE("patch corners: the hull of a grid, thinned by the least area lost") {
  std::vector<PatchHit> grid;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) grid.push_back(Hit(i, j));
  }
  CHECK(PatchCorners(grid, 1e-9, 16).size() == 4);  // the square's corners
  CHECK(PatchCorners(grid, 1e-9, 3).size() == 3);
  // collinear hits: the two ends
  const std::vector<evaluator::Contact> line =
      PatchCorners({Hit(0, 0), Hit(1, 0), Hit(2, 0), Hit(3, 0)}, 1e-9, 8);
  REQUIRE(line.size() == 2);
  CHECK(line[0].p_OC.x() == 0.0);
  CHECK(line[1].p_OC.x() == 3.0);
  // coincident hits count once
  CHECK(PatchCorners({Hit(0, 0), Hit(0, 0)}, 1e-9, 8).size() == 1);
}

TEST_CASE("a face's ray grid on a box: the face's corners, the first touch, inside") {
  const geometry::TriangleMesh box = geometry::MakeBox({0.04, 0.06, 0.10});
  const RayCaster rays(box);
  // a 10 x 10 mm face 5 mm off the box's +x side, looking at it (y_F = -x)
  Eigen::Isometry3d X_OF = Eigen::Isometry3d::Identity();
  X_OF.linear().col(0) = Eigen::Vector3d::UnitY();
  X_OF.linear().col(1) = -Eigen::Vector3d::UnitX();
  X_OF.linear().col(2) = X_OF.linear().col(0).cross(X_OF.linear().col(1));
  X_OF.translation() = Eigen::Vector3d(0.025, 0.0, 0.0);
  const FacePatch patch = CastFacePatch(rays, X_OF, Eigen::Vector2d(0.005, 0.005), 5, 0.0, 0.02,
                                        0.001, 8, Eigen::Vector3d::UnitY());
  CHECK_FALSE(patch.inside);
  CHECK(patch.touch == Approx(0.005).margin(1e-12));
  REQUIRE(patch.contacts.size() == 4);
  for (const evaluator::Contact& c : patch.contacts) {
    CHECK(c.p_OC.x() == Approx(0.02).margin(1e-12));
    CHECK(std::abs(c.p_OC.y()) == Approx(0.005).margin(1e-12));
    CHECK_ALL_CLOSE(c.n_C, -Eigen::Vector3d::UnitX(), 1e-12);
    CHECK_ALL_CLOSE(c.t_C, Eigen::Vector3d::UnitY(), 1e-12);
  }
  // too short to reach: no contact
  CHECK(CastFacePatch(rays, X_OF, Eigen::Vector2d(0.005, 0.005), 5, 0.0, 0.004, 0.001, 8,
                      Eigen::Vector3d::UnitY())
            .contacts.empty());
  // a face inside the box
  X_OF.translation() = Eigen::Vector3d(0.015, 0.0, 0.0);
  CHECK(CastFacePatch(rays, X_OF, Eigen::Vector2d(0.005, 0.005), 5, 0.0, 0.05, 0.001, 8,
                      Eigen::Vector3d::UnitY())
            .inside);
}

}  // namespace
}  // namespace grasp::planner
