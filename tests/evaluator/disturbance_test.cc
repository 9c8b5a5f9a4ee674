// Disturbance sets: task regions and cone eligibility.

#include "evaluator/disturbance.h"

#include "evaluator_fixtures.h"
#include "test_common.h"

namespace grasp::evaluator {
namespace {

TEST_CASE("task regions select the vertices inside them", "[disturbance]") {
  const ObjectModel box = testing::PaperBox();
  DisturbanceParams params;
  CHECK(BuildDisturbanceSet(box, params).size() == 8);

  params.region.kind = TaskRegion::Kind::kBox;
  params.region.box_min = Eigen::Vector3d(-5, -5, 0);
  params.region.box_max = Eigen::Vector3d(5, 5, 5);
  const DisturbanceSet top = BuildDisturbanceSet(box, params);
  CHECK(top.size() == 4);
  for (int v : top.mesh_vertex) CHECK(box.mesh.vertices(v, 2) > 0.0);
  // four coplanar points have no 3-D hull: every point is kept for the support function
  CHECK(top.hull.size() == 4);

  params.region.kind = TaskRegion::Kind::kSphere;
  params.region.center = Eigen::Vector3d(1, 1, 2.5);
  params.region.radius = 0.1;
  const DisturbanceSet corner = BuildDisturbanceSet(box, params);
  REQUIRE(corner.size() == 1);
  CHECK((box.mesh.vertices.row(corner.mesh_vertex[0]).transpose() - Eigen::Vector3d(1, 1, 2.5))
            .norm() < 1e-12);

  params.region.kind = TaskRegion::Kind::kVertices;
  params.region.vertices = {3, 1, 3};
  CHECK(BuildDisturbanceSet(box, params).mesh_vertex == std::vector<int>{1, 3});
  params.region.vertices = {8};
  CHECK_THROWS_WITH(BuildDisturbanceSet(box, params), Catch::Contains("out of range"));

  params.region.kind = TaskRegion::Kind::kBox;
  params.region.box_min = Eigen::Vector3d(1, 0, 0);
  params.region.box_max = Eigen::Vector3d(0, 1, 1);
  CHECK_THROWS_AS(BuildDisturbanceSet(box, params), std::invalid_argument);
}

TEST_CASE("cone eligibility follows the half-angle atan(mu_d)", "[disturbance]") {
  const ObjectModel box = testing::PaperBox();
  DisturbanceParams params;
  params.mu_d = 1.0;  // 45 degrees
  const DisturbanceSet set = BuildDisturbanceSet(box, params);
  // the corner (1, 1, 2.5): inward axes -x, -y, -z and the averaged normal
  int corner = -1;
  for (int i = 0; i < set.size(); ++i) {
    if ((box.mesh.vertices.row(set.mesh_vertex[i]) - Eigen::RowVector3d(1, 1, 2.5)).norm() < 1e-12)
      corner = i;
  }
  REQUIRE(corner >= 0);
  CHECK(set.Eligible(corner, Eigen::Vector3d(-1, 0, 0)));
  CHECK(set.Eligible(corner, Eigen::Vector3d(-1, 0, -1).normalized()));  // 45 deg off -x
  CHECK_FALSE(set.Eligible(corner, Eigen::Vector3d(1, 0, 0)));           // pulling, not pushing
  CHECK_FALSE(set.Eligible(corner, Eigen::Vector3d(0.2, 1, 0).normalized()));
  params.mu_d = std::numeric_limits<double>::infinity();
  const DisturbanceSet all = BuildDisturbanceSet(box, params);
  CHECK(all.unrestricted);
  CHECK(all.Eligible(corner, Eigen::Vector3d(1, 0, 0)));
  CHECK(all.hull.size() == 8);
  CHECK(all.r_max == Approx(std::sqrt(2.0 + 6.25)));
}

}  // namespace
}  // namespace grasp::evaluator
