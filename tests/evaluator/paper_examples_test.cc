// The paper's examples (Strandberg & Wahlberg 2006, Figs. 5 to 8; math note section 4) as
// assertions on the qualitative facts the paper reports.

#include <cmath>

#include <Eigen/Geometry>

#include "evaluator/evaluate.h"
#include "evaluator_fixtures.h"
#include "geometry/sphere_directions.h"
#include "test_common.h"

namespace grasp::evaluator {
namespace {

constexpr double kSymmetryTol = 1e-9;

/// S on `directions` for a request (exact scores and volume too).
EvalResult Run(const ObjectModel& model, const EvalRequest& request) {
  EvalWorkspace workspace;
  return Evaluate(model, workspace, request);
}

/// A direction set holding the given unit vectors (weights and triangles unused).
geometry::DirectionSet Directions(const Points3& directions) {
  geometry::DirectionSet set;
  set.directions = directions;
  set.weights = Eigen::VectorXd::Constant(directions.rows(), 4.0 * M_PI / directions.rows());
  return set;
}

TEST_CASE("box grasp of Fig. 5a: 416 hyperplanes, force closure", "[paper]") {
  const ObjectModel box = testing::PaperBox();
  const geometry::DirectionSet grid = geometry::SphericalGrid(10.0);
  const EvalResult result = Run(box, testing::PaperRequest(testing::PaperBoxContacts(), grid));
  CHECK(result.status == EvalStatus::kOk);
  CHECK(result.num_hyperplanes == 416);
  CHECK(result.force_closure);
  CHECK(result.offset_resistible);
  CHECK(result.epsilon > 0.0);
  CHECK(result.num_vertices == 8);
  CHECK(result.num_directions == 614);
  CHECK(result.closed);
  CHECK(result.volume_method == VolumeMethod::kQuadrature);
  CHECK(result.volume > 0.0);
  CHECK(result.min_radius >= result.min_radius_exact);
}

TEST_CASE("without gravity S has the symmetries of the box grasp", "[paper]") {
  const ObjectModel box = testing::PaperBox();
  const geometry::DirectionSet dome = geometry::GeodesicDome(2);
  const Points3& u = dome.directions;
  // reflections x -> -x, y -> -y, z -> -z and the swap x <-> y map the grasp to itself
  std::vector<Eigen::Matrix3d> maps;
  maps.push_back(Eigen::Vector3d(-1, 1, 1).asDiagonal());
  maps.push_back(Eigen::Vector3d(1, -1, 1).asDiagonal());
  maps.push_back(Eigen::Vector3d(1, 1, -1).asDiagonal());
  Eigen::Matrix3d swap;
  swap << 0, 1, 0, 1, 0, 0, 0, 0, 1;
  maps.push_back(swap);
  const EvalResult base = Run(box, testing::PaperRequest(testing::PaperBoxContacts(), dome));
  for (const Eigen::Matrix3d& map : maps) {
    const geometry::DirectionSet mapped = Directions(u * map.transpose());
    const EvalResult image = Run(box, testing::PaperRequest(testing::PaperBoxContacts(), mapped));
    CHECK_ALL_CLOSE(image.surface.radius, base.surface.radius, kSymmetryTol);
  }
}

TEST_CASE("gravity moves S up and shrinks it (Fig. 6)", "[paper]") {
  const ObjectModel box = testing::PaperBox();
  const geometry::DirectionSet grid = geometry::SphericalGrid(10.0);
  EvalRequest request = testing::PaperRequest(testing::PaperBoxContacts(), grid);
  const EvalResult free = Run(box, request);
  request.params.offset_wrench(2) = -0.1;  // weight 0.1 along -z
  const EvalResult loaded = Run(box, request);
  REQUIRE(loaded.status == EvalStatus::kOk);

  // directions 0 and last of the grid are the poles +z and -z
  const int up = 0, down = grid.size() - 1;
  REQUIRE(grid.directions(up, 2) == Approx(1.0));
  REQUIRE(grid.directions(down, 2) == Approx(-1.0));
  CHECK(free.surface.radius(up) == Approx(free.surface.radius(down)).epsilon(1e-9));
  CHECK(loaded.surface.radius(up) > free.surface.radius(up));
  CHECK(loaded.surface.radius(down) < free.surface.radius(down));
  // the centre of S (mean of r u) moves up; its volume shrinks
  Eigen::Vector3d free_centre = Eigen::Vector3d::Zero(), loaded_centre = Eigen::Vector3d::Zero();
  for (int d = 0; d < grid.size(); ++d) {
    free_centre += grid.weights(d) * free.surface.radius(d) * grid.directions.row(d).transpose();
    loaded_centre +=
        grid.weights(d) * loaded.surface.radius(d) * grid.directions.row(d).transpose();
  }
  CHECK(std::abs(free_centre.z()) < 1e-9);
  CHECK(loaded_centre.z() > 0.01);
  CHECK(loaded.volume < free.volume);
  CHECK(loaded.min_radius_exact < free.min_radius_exact);

  // the limit load: every friction edge pointing up resists a weight of mu = 0.3 (our
  // convention; the paper states 0.15, see README)
  request.params.offset_wrench(2) = -0.29;
  CHECK(Run(box, request).offset_resistible);
  request.params.offset_wrench(2) = -0.31;
  const EvalResult too_heavy = Run(box, request);
  CHECK_FALSE(too_heavy.offset_resistible);
  CHECK(too_heavy.status == EvalStatus::kOffsetNotResistible);
  CHECK(too_heavy.min_radius == 0.0);
}

TEST_CASE("a fifth contact under the box expands S, most in -z (Fig. 7)", "[paper]") {
  const ObjectModel box = testing::PaperBox();
  const geometry::DirectionSet grid = geometry::SphericalGrid(10.0);
  EvalRequest four = testing::PaperRequest(testing::PaperBoxContacts(), grid);
  EvalRequest five = testing::PaperRequest(testing::PaperBoxFiveContacts(), grid);
  four.params.offset_wrench(2) = five.params.offset_wrench(2) = -0.1;
  const EvalResult s4 = Run(box, four);
  const EvalResult s5 = Run(box, five);
  REQUIRE(s5.status == EvalStatus::kOk);
  // P grows with the contact set, so S can only grow; it grows most straight down, and
  // hardly at all straight up
  Eigen::VectorXd gain = s5.surface.radius - s4.surface.radius;
  CHECK(gain.minCoeff() >= -1e-12);
  Eigen::Index most;
  gain.maxCoeff(&most);
  CHECK(grid.directions(most, 2) < -0.9);
  const int up = 0;
  CHECK(gain(up) < 0.1 * gain(most));
  // it expands horizontally too: friction at the fifth contact has a long torque arm
  int horizontal_gains = 0, horizontal = 0;
  for (int d = 0; d < grid.size(); ++d) {
    if (std::abs(grid.directions(d, 2)) < 1e-9) {
      ++horizontal;
      horizontal_gains += gain(d) > 1e-6;
    }
  }
  CHECK(horizontal_gains == horizontal);
  CHECK(s5.volume > s4.volume);
}

TEST_CASE("the same parallel-jaw grasp on the L-shape is weaker (Fig. 8)", "[paper]") {
  const ObjectModel bar = BuildObjectModel(geometry::MakeBox(Eigen::Vector3d(3, 10, 2)), "bar");
  const ObjectModel ell = BuildObjectModel(geometry::MakeLShape(), "lshape");
  const geometry::DirectionSet grid = geometry::SphericalGrid(5.0);
  const auto contacts = testing::ParallelJawContacts(1.5, 0.5);
  EvalRequest request = testing::PaperRequest(contacts, grid);

  SECTION("every vertex eligible: conv(L) contains the bar, so S can only shrink") {
    request.params.disturbance.mu_d = std::numeric_limits<double>::infinity();
    const EvalResult s_bar = Run(bar, request);
    const EvalResult s_ell = Run(ell, request);
    REQUIRE(s_ell.status == EvalStatus::kOk);
    CHECK((s_ell.surface.radius - s_bar.surface.radius).maxCoeff() <= 1e-12);
    CHECK(s_ell.volume < 0.8 * s_bar.volume);
  }

  SECTION("the paper's cones: smaller almost everywhere, worst at the far corner") {
    const EvalResult s_bar = Run(bar, request);
    const EvalResult s_ell = Run(ell, request);
    REQUIRE(s_bar.status == EvalStatus::kOk);
    REQUIRE(s_ell.status == EvalStatus::kOk);
    // contact-only metrics cannot tell the two apart
    CHECK(s_bar.num_hyperplanes == s_ell.num_hyperplanes);
    int smaller = 0;
    for (int d = 0; d < grid.size(); ++d) {
      smaller += s_ell.surface.radius(d) < s_bar.surface.radius(d);
    }
    CHECK(smaller > 0.8 * grid.size());
    CHECK(s_ell.min_radius_exact < 0.8 * s_bar.min_radius_exact);
    CHECK(s_ell.volume < 0.8 * s_bar.volume);
    // the worst vertex is the outer corner of the added arm ("lower-right" in the paper)
    const Eigen::Vector3d worst = ell.mesh.vertices.row(s_ell.worst_vertex).transpose();
    CHECK(worst.x() == Approx(11.5));
    CHECK(worst.y() == Approx(-5.0));
    // in the xy-plane the weakest direction is diagonal, not along an axis (the paper finds
    // about 45 degrees for its figure; our reconstruction of it gives 70)
    double weakest = std::numeric_limits<double>::infinity();
    Eigen::Vector3d weakest_u = Eigen::Vector3d::Zero();
    for (int d = 0; d < grid.size(); ++d) {
      if (std::abs(grid.directions(d, 2)) > 1e-9) continue;
      if (s_ell.surface.radius(d) < weakest) {
        weakest = s_ell.surface.radius(d);
        weakest_u = grid.directions.row(d).transpose();
      }
    }
    const double angle =
        std::fmod(std::atan2(weakest_u.y(), weakest_u.x()) * 180.0 / M_PI + 360.0, 90.0);
    INFO("weakest xy direction " << weakest_u.transpose() << ", angle mod 90 = " << angle);
    CHECK(angle >= 15.0);
    CHECK(angle <= 75.0);
  }
}

}  // namespace
}  // namespace grasp::evaluator
