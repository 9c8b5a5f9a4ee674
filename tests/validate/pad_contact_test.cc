// The simulation's pad contacts against the closed forms of the Winkler (elastic-foundation)
// pad model, with the default trial settings (docs/simulation-model.md): a flat pad on a flat
// face, a pad on a cylinder along it (a line contact) and on a sphere (a small patch), and no
// creep under a steady push below the breaking force. The Panda squeezes N = 35 N per pad.

#include <cmath>

#include <catch2/catch.hpp>

#include "evaluator/pad_material.h"
#include "io/object_loader.h"
#include "gripper/gripper.h"
#include "test_common.h"
#include "validate/validate.h"

namespace {

using grasp::validate::GraspValidation;
using grasp::validate::SimGrasp;
using grasp::validate::SimObject;
using grasp::validate::SimPush;
using grasp::validate::ValidateParams;
using grasp::validate::ValidateRequest;

/// The trials' physics at their defaults; the hold trial only lifts (it is not checked here).
ValidateParams DefaultPhysics() {
  ValidateParams p;
  p.shake_cycles = 0;
  p.lift_height = 0.0;
  p.lift_time = 0.01;
  return p;
}

/// The Panda from above (approach -z_O), closing along x_O, x_G along y_O, the pads centred
/// on O's origin; its worst push along y_O through O's origin (pure tangential translation).
SimGrasp TopGrasp(double opening) {
  SimGrasp g;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitY();
  R.col(1) = Eigen::Vector3d::UnitX();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  g.X_OG.linear() = R;
  g.opening = opening;
  g.worst_direction = Eigen::Vector3d::UnitY();
  g.has_worst = true;
  return g;
}

/// A couple about the pads' normal x_O (the closing axis).
SimPush Spin() {
  SimPush s;
  s.direction = Eigen::Vector3d::UnitX();
  s.couple = true;
  return s;
}

GraspValidation Run(const grasp::geometry::TriangleMesh& mesh, const SimGrasp& grasp,
                    const ValidateParams& p) {
  SimObject object;
  object.mesh = mesh;
  ValidateRequest request;
  request.object = &object;
  request.gripper = grasp::gripper::MakePandaHand();
  request.grasps = {grasp};
  request.params = p;
  request.params.threads = 1;
  const GraspValidation v = grasp::validate::Validate(request).validations.at(0);
  INFO("status " << grasp::validate::ToString(v.status) << " " << v.message);
  // ok, or only the further pushes (no worst push: has_worst false)
  REQUIRE(v.status == (grasp.has_worst ? grasp::validate::SimStatus::kOk
                                       : grasp::validate::SimStatus::kNoPrediction));
  return v;
}

/// A closed sphere of radius r about the origin: `rings` latitude bands of `segments` quads.
grasp::geometry::TriangleMesh Sphere(double r, int rings, int segments) {
  grasp::geometry::TriangleMesh m;
  const int n = 2 + (rings - 1) * segments;
  m.vertices.resize(n, 3);
  m.vertices.row(0) << 0, 0, r;
  m.vertices.row(n - 1) << 0, 0, -r;
  for (int i = 1; i < rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * M_PI * j / segments;
      m.vertices.row(1 + (i - 1) * segments + j) << r * std::sin(theta) * std::cos(phi),
          r * std::sin(theta) * std::sin(phi), r * std::cos(theta);
    }
  }
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  std::vector<Eigen::Vector3i> t;
  for (int j = 0; j < segments; ++j) {
    t.emplace_back(0, at(1, j), at(1, j + 1));
    t.emplace_back(n - 1, at(rings - 1, j + 1), at(rings - 1, j));
    for (int i = 1; i + 1 < rings; ++i) {
      t.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      t.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  m.triangles.resize(static_cast<int>(t.size()), 3);
  for (std::size_t k = 0; k < t.size(); ++k) m.triangles.row(k) = t[k].transpose();
  return m;
}

/// A closed cylinder of radius r along y about the origin, `length` long, `segments` sides.
grasp::geometry::TriangleMesh CylinderY(double r, double length, int segments) {
  grasp::geometry::TriangleMesh m;
  m.vertices.resize(2 * segments + 2, 3);
  for (int j = 0; j < segments; ++j) {
    const double phi = 2.0 * M_PI * j / segments;
    m.vertices.row(j) << r * std::cos(phi), -0.5 * length, r * std::sin(phi);
    m.vertices.row(segments + j) << r * std::cos(phi), 0.5 * length, r * std::sin(phi);
  }
  const int a = 2 * segments, b = a + 1;  // the caps' centres
  m.vertices.row(a) << 0, -0.5 * length, 0;
  m.vertices.row(b) << 0, 0.5 * length, 0;
  std::vector<Eigen::Vector3i> t;
  for (int j = 0; j < segments; ++j) {
    const int k = (j + 1) % segments;
    t.emplace_back(j, segments + k, k);
    t.emplace_back(j, segments + j, segments + k);
    t.emplace_back(a, j, k);
    t.emplace_back(b, segments + k, segments + j);
  }
  m.triangles.resize(static_cast<int>(t.size()), 3);
  for (std::size_t k = 0; k < t.size(); ++k) m.triangles.row(k) = t[k].transpose();
  return m;
}

/// The paper's 2 x 2 x 5 box in metres: 20 x 20 x 50 mm.
grasp::geometry::TriangleMesh PaperBox() {
  grasp::io::ObjectLoadParams load;
  load.meters = true;
  load.units = grasp::io::LengthUnit::kCentimeters;
  return grasp::io::LoadObject(grasp::testing::SourceFile("data/box_2x2x5.obj"), load).model.mesh;
}

constexpr double kSqueeze = 35.0;  ///< N per pad: the Panda's 70 N over its two fingers

/// The distances along the pad's width and height from the pad's centre to the nearest
/// element centre of the default grid (an even grid has no element at the centre): the
/// deepest element of a patch centred on the pad presses there.
Eigen::Vector2d NearestElement(const grasp::gripper::Gripper& gripper) {
  const int n = ValidateParams().pad_grid;
  const auto offset = [n](double extent) { return n % 2 == 0 ? 0.5 * extent / n : 0.0; };
  return {offset(gripper.jaw.pad_width), offset(gripper.jaw.pad_height)};
}

}  // namespace

TEST_CASE("Pad contact, flat: translation breaks at mu N (3 %), spin at mu N RectangleMeanRadius "
          "(10 %), the penetration is N / (k A)",
          "[validate][physics][analytic]") {
  const ValidateParams p = DefaultPhysics();
  const grasp::gripper::Gripper panda = grasp::gripper::MakePandaHand();
  const double w = panda.jaw.pad_width, h = panda.jaw.pad_height;
  SimGrasp g = TopGrasp(0.04);
  g.min_radius = p.mu;
  g.pushes = {Spin()};
  const GraspValidation v = Run(PaperBox(), g, p);
  // both pads: 2 mu N along the pads, 2 mu N Rmean about their normal
  const double force = 2.0 * p.mu * kSqueeze;
  const double torque = 2.0 * p.mu * kSqueeze * grasp::evaluator::RectangleMeanRadius(w, h);
  const double penetration = kSqueeze / (p.pad.foundation() * w * h);
  INFO("breaking force " << v.breaking_force.value_or(-1) << " N (" << force << "), torque "
                         << (v.pushes.empty() ? -1 : v.pushes[0].breaking_force.value_or(-1))
                         << " N m (" << torque << "), penetration " << v.settle_penetration
                         << " m (" << penetration << "), wall " << v.wall_seconds << " s");
  REQUIRE(v.breaking_force);
  CHECK(*v.breaking_force == Approx(force).epsilon(0.03));
  REQUIRE(v.pushes.size() == 1);
  REQUIRE(v.pushes[0].breaking_force);
  CHECK(*v.pushes[0].breaking_force == Approx(torque).epsilon(0.10));
  // the Winkler springs: MuJoCo's static contact is the derived stiffness
  CHECK(v.settle_penetration == Approx(penetration).epsilon(0.05));
  CHECK(v.settle_normal_force == Approx(2.0 * kSqueeze).epsilon(0.02));
}

TEST_CASE("Pad contact, flat, under the weight: a push along gravity breaks at 2 mu N - m g, "
          "against it at 2 mu N + m g (3 %)",
          "[validate][physics][analytic]") {
  // a plan ranked with the object's weight predicts the margin beyond it: the disturbance
  // trial then pushes under gravity (SimGrasp::push_under_gravity)
  ValidateParams p = DefaultPhysics();
  p.mass = 1.0;
  const double weight = p.mass * 9.81;
  const double friction = 2.0 * p.mu * kSqueeze;
  for (const double sign : {-1.0, 1.0}) {
    SimGrasp g = TopGrasp(0.04);
    g.worst_direction = sign * Eigen::Vector3d::UnitZ();  // along the pads, down or up
    g.min_radius = p.mu;
    g.push_under_gravity = true;
    const GraspValidation v = Run(PaperBox(), g, p);
    const double expected = friction + sign * weight;
    INFO("push along " << sign << " z: breaking force " << v.breaking_force.value_or(-1)
                       << " N (" << expected << ")");
    REQUIRE(v.breaking_force);
    CHECK(*v.breaking_force == Approx(expected).epsilon(0.03));
  }
}

TEST_CASE("Pad contact, sphere: penetration a^2 / (2 R) and spin mu N 8 a / 15 with "
          "N = k pi a^4 / (4 R) (10 %)",
          "[validate][physics][analytic]") {
  const ValidateParams p = DefaultPhysics();
  const double R = 0.035;
  const double k = p.pad.foundation();
  const double a = std::pow(4.0 * R * kSqueeze / (M_PI * k), 0.25);
  // the indentation at the deepest element: a^2 / (2 R) less r^2 / (2 R) at its centre
  const double r2 = NearestElement(grasp::gripper::MakePandaHand()).squaredNorm();
  const double deepest = (a * a - r2) / (2.0 * R);
  SimGrasp g = TopGrasp(2.0 * R + 0.008);
  g.has_worst = false;  // the spin only
  g.pushes = {Spin()};
  const GraspValidation v = Run(Sphere(R, 60, 120), g, p);
  const double torque = 2.0 * p.mu * kSqueeze * 8.0 * a / 15.0;
  INFO("a " << a << " m; torque " << v.pushes.at(0).breaking_force.value_or(-1) << " N m ("
            << torque << "), penetration " << v.settle_penetration << " m (" << deepest
            << "; at the centre " << a * a / (2.0 * R) << "), wall " << v.wall_seconds << " s");
  CHECK(v.settle_penetration == Approx(deepest).epsilon(0.10));
  REQUIRE(v.pushes.at(0).breaking_force);
  CHECK(*v.pushes[0].breaking_force == Approx(torque).epsilon(0.10));
}

TEST_CASE("Pad contact, cylinder along the pad: penetration b^2 / (2 R) with N = 2 w k b^3 / (3 R) "
          "and spin mu times the parabolic pressure's integral of |r| (10 %)",
          "[validate][physics][analytic]") {
  const ValidateParams p = DefaultPhysics();
  const grasp::gripper::Gripper panda = grasp::gripper::MakePandaHand();
  const double w = panda.jaw.pad_width;  // the pad along the cylinder's axis (x_G = y_O)
  const double R = 0.02;
  const double k = p.pad.foundation();
  // pressure k (b^2 - z^2) / (2 R) across (|z| < b), uniform along the pad's width w
  const double b = std::cbrt(3.0 * R * kSqueeze / (2.0 * w * k));
  // the spin's resistance per pad: mu times the integral of p |r| over the patch (midpoints)
  const int n = 400;
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * w + (i + 0.5) * w / n;
    for (int j = 0; j < n; ++j) {
      const double z = -b + (j + 0.5) * 2.0 * b / n;
      integral += k * (b * b - z * z) / (2.0 * R) * std::hypot(x, z) * (w / n) * (2.0 * b / n);
    }
  }
  const double torque = 2.0 * p.mu * integral;
  // the indentation at the deepest element, off the strip's centre line by its half height
  const double z = NearestElement(panda).y();
  const double deepest = (b * b - z * z) / (2.0 * R);
  SimGrasp g = TopGrasp(2.0 * R + 0.008);
  g.has_worst = false;  // the spin only
  g.pushes = {Spin()};
  const GraspValidation v = Run(CylinderY(R, 0.06, 360), g, p);
  INFO("b " << b << " m; torque " << v.pushes.at(0).breaking_force.value_or(-1) << " N m ("
            << torque << "), penetration " << v.settle_penetration << " m (" << deepest
            << "; at the centre line " << b * b / (2.0 * R) << "), wall " << v.wall_seconds
            << " s");
  CHECK(v.settle_penetration == Approx(deepest).epsilon(0.10));
  REQUIRE(v.pushes.at(0).breaking_force);
  CHECK(*v.pushes[0].breaking_force == Approx(torque).epsilon(0.10));
}

TEST_CASE("Pad contact: no creep: held at 80 % of mu N for 5 s the box stays put",
          "[validate][physics][analytic]") {
  const ValidateParams p = DefaultPhysics();
  SimGrasp g = TopGrasp(0.04);
  g.has_worst = false;  // the held push only
  SimPush hold;
  hold.direction = Eigen::Vector3d::UnitY();
  hold.hold_force = 0.8 * 2.0 * p.mu * kSqueeze;
  hold.hold_time = 5.0;
  g.pushes = {hold};
  const GraspValidation v = Run(PaperBox(), g, p);
  REQUIRE(v.pushes.size() == 1);
  INFO("moved " << v.pushes[0].slip_distance << " m, " << v.pushes[0].slip_angle << " deg");
  CHECK(!v.pushes[0].breaking_force);
  CHECK(v.pushes[0].slip_distance < p.slip_distance);
  CHECK(v.pushes[0].slip_angle < p.slip_angle);
}
