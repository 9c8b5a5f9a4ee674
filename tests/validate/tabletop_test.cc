// Tabletop arrangements (issue 24, `grasp scene generate`): deterministic for a seed, at rest
// (checked by simulating on), above the table, distinct objects.

#include "validate/tabletop.h"

#include <catch2/catch.hpp>

#include "geometry/shapes.h"

namespace {

using grasp::geometry::TriangleMesh;
using grasp::validate::TabletopArrangement;
using grasp::validate::TabletopParams;

struct Objects {
  std::vector<TriangleMesh> meshes = {
      grasp::geometry::MakeBox(Eigen::Vector3d(0.05, 0.07, 0.1)),
      grasp::geometry::MakeCylinder(0.03, 0.1, 24),
      grasp::geometry::MakeBox(Eigen::Vector3d(0.12, 0.08, 0.03))};
  std::vector<const TriangleMesh*> pointers() const {
    std::vector<const TriangleMesh*> out;
    for (const TriangleMesh& m : meshes) out.push_back(&m);
    return out;
  }
};

/// m, the farthest any vertex of `mesh` moves from pose X0 to X1.
double LargestMotion(const TriangleMesh& mesh, const Eigen::Isometry3d& X0,
                     const Eigen::Isometry3d& X1) {
  double most = 0.0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.row(v).transpose();
    most = std::max(most, (X1 * p - X0 * p).norm());
  }
  return most;
}

}  // namespace

TEST_CASE("Tabletops: the same seed gives the same arrangements, another seed others",
          "[validate][scene]") {
  const Objects objects;
  TabletopParams params;
  params.count = 3;
  params.seed = 7;
  params.max_objects = 3;
  const auto a = grasp::validate::GenerateTabletops(objects.pointers(), params);
  const auto b = grasp::validate::GenerateTabletops(objects.pointers(), params);
  REQUIRE(a.size() == 3);
  REQUIRE(b.size() == 3);
  for (std::size_t k = 0; k < a.size(); ++k) {
    CHECK(a[k].objects == b[k].objects);
    for (std::size_t i = 0; i < a[k].X_WO.size(); ++i) {
      CHECK(a[k].X_WO[i].matrix() == b[k].X_WO[i].matrix());
    }
  }
  params.seed = 8;
  const auto c = grasp::validate::GenerateTabletops(objects.pointers(), params);
  bool differs = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    differs = differs || a[k].objects != c[k].objects ||
              !a[k].X_WO[0].matrix().isApprox(c[k].X_WO[0].matrix(), 1e-6);
  }
  CHECK(differs);
}

TEST_CASE("Tabletops: each arrangement rests on the table: 1 s more moves no object 1 mm",
          "[validate][scene]") {
  const Objects objects;
  TabletopParams params;
  params.count = 4;
  params.seed = 3;
  const auto arrangements = grasp::validate::GenerateTabletops(objects.pointers(), params);
  REQUIRE(arrangements.size() == 4);
  for (const TabletopArrangement& a : arrangements) {
    INFO("objects " << a.objects.size() << ", settled in " << a.sim_seconds << " s");
    CHECK(a.objects.size() >= 2);
    CHECK(a.objects.size() <= 3);
    std::vector<int> sorted = a.objects;
    std::sort(sorted.begin(), sorted.end());
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
    grasp::validate::SettleRequest again;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      const TriangleMesh& mesh = objects.meshes[a.objects[i]];
      again.meshes.push_back(&mesh);
      again.X_WO.push_back(a.X_WO[i]);
      // above the table (lifted out of MuJoCo's microns of sinking), and on it or on another
      const Eigen::VectorXd z =
          (mesh.vertices * a.X_WO[i].linear().transpose()).col(2).array() +
          a.X_WO[i].translation().z();
      CHECK(z.minCoeff() >= -1e-12);
      CHECK(z.minCoeff() < 0.2);
    }
    again.params.stop_at_rest = false;
    again.params.max_time = 1.0;
    const grasp::validate::SettleResult after = grasp::validate::Settle(again);
    CHECK(after.sim_seconds == Approx(1.0).margin(0.003));
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      CHECK(LargestMotion(objects.meshes[a.objects[i]], a.X_WO[i], after.X_WO[i]) < 0.001);
    }
  }
}

TEST_CASE("Tabletops: a dropped object falls onto the table and comes to rest",
          "[validate][scene]") {
  // a box dropped flat from 10 cm lands on its face: its centre at half its height
  const TriangleMesh box = grasp::geometry::MakeBox(Eigen::Vector3d(0.1, 0.08, 0.04));
  grasp::validate::SettleRequest request;
  request.meshes = {&box};
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.translation() = Eigen::Vector3d(0.0, 0.0, 0.1);
  request.X_WO = {X_WO};
  const grasp::validate::SettleResult result = grasp::validate::Settle(request);
  CHECK(result.at_rest);
  CHECK(result.X_WO[0].translation().z() == Approx(0.02).margin(2e-4));
  CHECK(result.X_WO[0].translation().head<2>().norm() < 1e-4);
}

TEST_CASE("Tabletops: bad requests are refused", "[validate][scene]") {
  const Objects objects;
  TabletopParams params;
  params.min_objects = 3;
  params.max_objects = 2;
  CHECK_THROWS_WITH(grasp::validate::GenerateTabletops(objects.pointers(), params),
                    Catch::Contains("min_objects 3 is more than max_objects 2"));
  CHECK_THROWS_WITH(grasp::validate::GenerateTabletops({}, TabletopParams{}),
                    Catch::Contains("no objects"));
  params = TabletopParams{};
  params.count = 0;
  CHECK_THROWS(grasp::validate::GenerateTabletops(objects.pointers(), params));
}
