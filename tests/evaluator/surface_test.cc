// The three surface algorithms agree on every input; lambda* matches its definition.

#include "evaluator/surface.h"

#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "evaluator/evaluate.h"
#include "evaluator_fixtures.h"
#include "geometry/mass_properties.h"
#include "geometry/mesh_io.h"
#include "geometry/sphere_directions.h"
#include "test_common.h"

namespace grasp::evaluator {
namespace {

constexpr double kAgreeTol = 1e-9;

/// The worst points of two runs of the fast algorithm (buckets, tree) are the same, or tie:
/// the bucket run's point attains the tree run's S(u) too.
void CheckSameWorstPoints(const ObjectModel& model, const EvalRequest& request,
                          double torque_scale, const Surface& buckets, const Surface& tree) {
  REQUIRE(buckets.worst_point.size() == tree.worst_point.size());
  const DisturbanceSet set = BuildDisturbanceSet(model, request.params.disturbance);
  const Points3& directions = request.directions->directions;
  WrenchHullParams hull_params;
  hull_params.torque_scale = torque_scale;
  const WrenchHull hull = ComputeWrenchHull(
      ComputePrimitiveWrenches(request.contacts, request.params.friction, model.p_OR),
      hull_params);
  const Hyperplanes planes = ShiftHyperplanes(hull, request.params.offset_wrench);
  int ties = 0;
  for (int d = 0; d < directions.rows(); ++d) {
    const int a = buckets.worst_point[d], b = tree.worst_point[d];
    REQUIRE((a < 0) == (b < 0));
    if (a == b) continue;
    ++ties;
    const Eigen::Vector3d u = directions.row(d).transpose();
    CHECK(set.Eligible(b, u));
    CHECK(ComputeLambda(planes, u, set.p_RV.row(a).transpose()) ==
          Approx(tree.radius(d)).epsilon(1e-12));
    CHECK(ComputeLambda(planes, u, set.p_RV.row(b).transpose()) ==
          Approx(tree.radius(d)).epsilon(1e-12));
  }
  INFO(ties << " ties of " << directions.rows() << " directions");
  CHECK(ties <= directions.rows() / 4);
}

/// Evaluates with each algorithm and checks the radii agree direction by direction.
int CheckAgreement(const ObjectModel& model, const EvalRequest& base) {
  EvalWorkspace workspace;
  EvalRequest request = base;
  request.params.compute_exact = false;
  request.params.compute_volume = false;
  request.params.surface.algorithm = SurfaceAlgorithm::kNaive;
  const EvalResult naive = Evaluate(model, workspace, request);
  if (naive.status != EvalStatus::kOk) return 0;
  for (int buckets : {0, 1, 5, 16, 100}) {
    request.params.surface.algorithm = SurfaceAlgorithm::kPaper;
    request.params.surface.buckets = buckets;
    const EvalResult paper = Evaluate(model, workspace, request);
    INFO("paper, buckets " << buckets);
    CHECK_ALL_CLOSE(paper.surface.radius, naive.surface.radius, kAgreeTol);
  }
  // fast, visiting the points by torque-arm bucket
  request.params.surface.algorithm = SurfaceAlgorithm::kFast;
  request.params.surface.tree_min_points = std::numeric_limits<int>::max();
  const EvalResult fast = Evaluate(model, workspace, request);
  INFO("fast");
  CHECK_ALL_CLOSE(fast.surface.radius, naive.surface.radius, kAgreeTol);
  // fast, by branch and bound over the set's tree (the default)
  request.params.surface.tree_min_points = 0;
  const EvalResult tree = Evaluate(model, workspace, request);
  INFO("fast over the tree");
  CHECK_ALL_CLOSE(tree.surface.radius, naive.surface.radius, kAgreeTol);
  CheckSameWorstPoints(model, request, fast.torque_scale, fast.surface, tree.surface);
  request.params.surface.tree_min_points = std::numeric_limits<int>::max();
  // the same, bit for bit, with the object's direction cache
  const DisturbanceSet set = BuildDisturbanceSet(model, request.params.disturbance);
  const DirectionCache cache = BuildDirectionCache(set, request.directions->directions);
  CHECK(cache.empty() == (set.unrestricted || set.size() <= 64));
  request.direction_cache = &cache;
  const EvalResult cached = Evaluate(model, set, workspace, request);
  CHECK(cached.surface.radius == fast.surface.radius);
  CHECK(cached.surface.worst_point == fast.surface.worst_point);
  request.direction_cache = nullptr;
  // the reported worst point attains S(u)
  const Points3& directions = request.directions->directions;
  for (int d = 0; d < directions.rows(); d += 7) {
    if (fast.surface.worst_point[d] < 0) continue;
    const Eigen::Vector3d u = directions.row(d).transpose();
    const int i = fast.surface.worst_point[d];
    CHECK(set.Eligible(i, u));
    WrenchHullParams hull_params;
    hull_params.torque_scale = fast.torque_scale;
    const WrenchHull hull = ComputeWrenchHull(
        ComputePrimitiveWrenches(request.contacts, request.params.friction, model.p_OR),
        hull_params);
    const Hyperplanes planes = ShiftHyperplanes(hull, request.params.offset_wrench);
    CHECK(ComputeLambda(planes, u, set.p_RV.row(i).transpose()) ==
          Approx(fast.surface.radius(d)).epsilon(kAgreeTol));
  }
  return 1;
}

TEST_CASE("naive, paper and fast agree on the paper's box grasps", "[surface]") {
  const ObjectModel box = testing::PaperBox();
  const geometry::DirectionSet grid = geometry::SphericalGrid(10.0);
  for (double mu_d : {1.5, 0.5, std::numeric_limits<double>::infinity()}) {
    for (double gravity : {0.0, -0.1, -0.25}) {
      for (bool five : {false, true}) {
        INFO("mu_d " << mu_d << " gravity " << gravity << " five contacts " << five);
        EvalRequest request = testing::PaperRequest(
            five ? testing::PaperBoxFiveContacts() : testing::PaperBoxContacts(), grid);
        request.params.disturbance.mu_d = mu_d;
        request.params.offset_wrench(2) = gravity;
        CHECK(CheckAgreement(box, request) == 1);
      }
    }
  }
}

TEST_CASE("naive, paper and fast agree on random grasps of several shapes", "[surface]") {
  std::mt19937_64 rng(20061206);
  const geometry::DirectionSet dome = geometry::GeodesicDome(2);
  const std::vector<ObjectModel> models = {
      BuildObjectModel(geometry::MakeLShape(), "lshape"),
      // 82 vertices: more than the fast algorithm's large-set threshold
      BuildObjectModel(geometry::MakeCylinder(1.0, 3.0, 40), "cylinder"), testing::PaperBox()};
  int evaluated = 0;
  for (const ObjectModel& model : models) {
    for (int trial = 0; trial < 24; ++trial) {
      EvalRequest request =
          testing::PaperRequest(testing::RandomContacts(model, 3 + trial % 3, rng), dome);
      request.params.friction.mu = 0.2 + 0.1 * (trial % 4);
      request.params.disturbance.mu_d =
          trial % 3 == 0 ? std::numeric_limits<double>::infinity() : 0.8 + 0.2 * (trial % 5);
      request.params.offset_wrench(2) = -0.05 * (trial % 2);
      if (trial % 4 == 1) {
        // a task region: a sphere about a random vertex
        request.params.disturbance.region.kind = TaskRegion::Kind::kSphere;
        request.params.disturbance.region.center =
            model.mesh.vertices.row(trial % model.mesh.num_vertices()).transpose();
        request.params.disturbance.region.radius = 2.0;
      }
      evaluated += CheckAgreement(model, request);
    }
  }
  // most random grasps with 3 to 5 contacts on these shapes are force closure
  CHECK(evaluated >= 12);
}

TEST_CASE("the direction cache gives the scan's S bit for bit on a whole YCB object",
          "[surface][shared]") {
  GRASP_REQUIRE_SHARED(path, "meshes/ycb/006_mustard_bottle/textured.obj");
  const ObjectModel model = BuildObjectModel(geometry::LoadMesh(path).mesh, path);
  const geometry::DirectionSet grid = geometry::SphericalGrid(10.0);
  std::mt19937_64 rng(12);
  int evaluated = 0;
  for (const double mu_d : {1.5, 0.3}) {
    EvalRequest request = testing::PaperRequest({}, grid);
    request.params.disturbance.mu_d = mu_d;
    request.params.compute_exact = request.params.compute_volume = false;
    request.params.friction.mu = 0.5;
    // the bucket scan, which the cache replaces (the tree needs no cache)
    request.params.surface.tree_min_points = std::numeric_limits<int>::max();
    const DisturbanceSet set = BuildDisturbanceSet(model, request.params.disturbance);
    const DirectionCache cache = BuildDirectionCache(set, grid.directions);
    REQUIRE(!cache.empty());
    REQUIRE(cache.offsets.size() == static_cast<size_t>(grid.size()) + 1);
    EvalWorkspace workspace;
    for (int trial = 0; trial < 30 && evaluated < 5 * (mu_d < 1.0 ? 2 : 1); ++trial) {
      request.contacts = testing::RandomContacts(model, 4 + trial % 3, rng);
      request.direction_cache = nullptr;
      const EvalResult scanned = Evaluate(model, set, workspace, request);
      if (scanned.status != EvalStatus::kOk) continue;
      request.direction_cache = &cache;
      const EvalResult cached = Evaluate(model, set, workspace, request);
      CHECK(cached.surface.radius == scanned.surface.radius);
      CHECK(cached.surface.worst_point == scanned.surface.worst_point);
      ++evaluated;
    }
  }
  CHECK(evaluated == 10);
}

TEST_CASE("fast: the tree and the buckets agree on a sphere of 163842 vertices", "[surface]") {
  // every vertex on the hull and at one distance from R: the buckets' worst case
  const geometry::DirectionSet dome = geometry::GeodesicDome(7);
  geometry::TriangleMesh sphere;
  sphere.vertices = 0.03 * dome.directions;
  sphere.triangles = dome.triangles;
  const ObjectModel model = BuildObjectModel(sphere, "sphere");
  const geometry::DirectionSet directions = geometry::GeodesicDome(2);
  std::mt19937_64 rng(5);
  EvalWorkspace workspace;
  int evaluated = 0;
  for (int trial = 0; trial < 12 && evaluated < 3; ++trial) {
    EvalRequest request =
        testing::PaperRequest(testing::RandomContacts(model, 4 + trial % 2, rng), directions);
    request.params.compute_exact = request.params.compute_volume = false;
    request.params.friction.mu = 0.5;
    const EvalResult tree = Evaluate(model, workspace, request);
    if (tree.status != EvalStatus::kOk) continue;
    request.params.surface.tree_min_points = std::numeric_limits<int>::max();
    const EvalResult buckets = Evaluate(model, workspace, request);
    REQUIRE(buckets.status == EvalStatus::kOk);
    CHECK_ALL_CLOSE(tree.surface.radius, buckets.surface.radius, 1e-12);
    CheckSameWorstPoints(model, request, tree.torque_scale, buckets.surface, tree.surface);
    ++evaluated;
  }
  CHECK(evaluated == 3);
}

TEST_CASE("a direction cache of other directions or another set is refused", "[surface]") {
  const ObjectModel model = BuildObjectModel(geometry::MakeCylinder(1.0, 3.0, 40), "cylinder");
  const geometry::DirectionSet dome = geometry::GeodesicDome(1);
  const geometry::DirectionSet other = geometry::GeodesicDome(2);
  std::mt19937_64 rng(3);
  EvalRequest request = testing::PaperRequest({}, dome);
  const DisturbanceSet set = BuildDisturbanceSet(model, request.params.disturbance);
  const DirectionCache wrong = BuildDirectionCache(set, other.directions);
  REQUIRE(!wrong.empty());
  EvalWorkspace workspace;
  for (int trial = 0; trial < 20; ++trial) {
    request.contacts = testing::RandomContacts(model, 4, rng);
    request.direction_cache = nullptr;
    if (Evaluate(model, set, workspace, request).status != EvalStatus::kOk) continue;
    request.direction_cache = &wrong;
    CHECK_THROWS_WITH(Evaluate(model, set, workspace, request),
                      Catch::Matchers::Contains("built for other directions"));
    // every point eligible: no cache
    DisturbanceParams all;
    all.mu_d = std::numeric_limits<double>::infinity();
    CHECK(BuildDirectionCache(BuildDisturbanceSet(model, all), dome.directions).empty());
    return;
  }
  FAIL("no grasp of the cylinder was force closure");
}

TEST_CASE("S is bounded by sqrt(1 + mu^2) without an offset", "[surface]") {
  std::mt19937_64 rng(7);
  const ObjectModel model = BuildObjectModel(geometry::MakeCylinder(1.0, 2.0, 10), "cylinder");
  const geometry::DirectionSet dome = geometry::GeodesicDome(2);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial) {
    EvalRequest request =
        testing::PaperRequest(testing::RandomContacts(model, 4 + trial % 2, rng), dome);
    request.params.friction.mu = 0.1 * (1 + trial % 6);
    EvalWorkspace workspace;
    const EvalResult result = Evaluate(model, workspace, request);
    if (result.status != EvalStatus::kOk) continue;
    ++checked;
    const double bound = std::sqrt(1.0 + std::pow(request.params.friction.mu, 2));
    CHECK(result.surface.radius.maxCoeff() <= bound * (1.0 + 1e-12));
    CHECK(result.min_radius_exact <= bound * (1.0 + 1e-12));
  }
  CHECK(checked >= 5);
}

TEST_CASE("lambda* puts the disturbed wrench on the boundary of P", "[surface]") {
  const ObjectModel box = testing::PaperBox();
  const auto contacts = testing::PaperBoxContacts();
  FrictionParams friction;
  const Wrenches wrenches = ComputePrimitiveWrenches(contacts, friction, box.p_OR);
  const WrenchHull hull = ComputeWrenchHull(wrenches);
  REQUIRE(hull.status == WrenchHullStatus::kOk);
  Vector6d offset = Vector6d::Zero();
  offset(2) = -0.1;
  const Hyperplanes planes = ShiftHyperplanes(hull, offset);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d p = box.mesh.vertices.row(trial % 8).transpose() - box.p_OR;
    const double lambda = ComputeLambda(planes, u, p);
    REQUIRE(std::isfinite(lambda));
    Vector6d d;
    d << u, p.cross(u);
    // -(w_o + lambda d) lies on the boundary: max_k (a_k . w - beta_k) = 0
    const Vector6d w = -(offset + lambda * d);
    Vector6d w_scaled = w;
    w_scaled.tail<3>() *= hull.torque_scale;
    const Eigen::VectorXd slack = hull.normals * w_scaled - hull.offsets;
    CHECK(std::abs(slack.maxCoeff()) < 1e-12);
    // a slightly smaller disturbance is strictly inside
    Vector6d inside = -(offset + 0.999 * lambda * d);
    inside.tail<3>() *= hull.torque_scale;
    CHECK((hull.normals * inside - hull.offsets).maxCoeff() < 0.0);
  }
}

}  // namespace
}  // namespace grasp::evaluator

namespace grasp::evaluator {
namespace {

TEST_CASE("naive, paper and fast agree on a scanned YCB object", "[surface][shared]") {
  GRASP_REQUIRE_SHARED(path, "meshes/ycb/035_power_drill/textured.obj");
  const ObjectModel model = BuildObjectModel(geometry::LoadMesh(path).mesh, path);
  std::mt19937_64 rng(5);
  const geometry::DirectionSet dome = geometry::GeodesicDome(2);
  int evaluated = 0;
  for (int trial = 0; trial < 40 && evaluated < 3; ++trial) {
    EvalRequest request = testing::PaperRequest(testing::RandomContacts(model, 4, rng), dome);
    request.params.friction.mu = 0.5;
    request.params.disturbance.mu_d =
        evaluated % 2 == 0 ? 1.5 : std::numeric_limits<double>::infinity();
    // a sphere about a contact keeps the naive loop short (a few hundred vertices)
    request.params.disturbance.region.kind = TaskRegion::Kind::kSphere;
    request.params.disturbance.region.center = request.contacts[0].p_OC;
    request.params.disturbance.region.radius = 0.03;
    evaluated += CheckAgreement(model, request);
  }
  CHECK(evaluated == 3);
}

}  // namespace
}  // namespace grasp::evaluator
