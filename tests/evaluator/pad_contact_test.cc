#include "evaluator/pad_contact.h"

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "evaluator/contact.h"
#include "evaluator/pad_material.h"
#include "test_common.h"

namespace grasp::evaluator {
namespace {

constexpr double kTol = 1e-12;

/// A w x h pad of n x n cells (centres), in the plane z = 0 of O, pressing along +z (inward
/// normal +z), every element carrying the same share.
std::vector<Contact> UniformPad(double w, double h, int n) {
  std::vector<Contact> out;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      Contact c;
      c.p_OC = Eigen::Vector3d(w * ((i + 0.5) / n - 0.5), h * ((j + 0.5) / n - 0.5), 0.0);
      c.n_C = Eigen::Vector3d::UnitZ();
      c.t_C = Eigen::Vector3d::UnitX();
      c.patch = 0;
      c.share = 1.0 / (n * n);
      out.push_back(c);
    }
  }
  return out;
}

/// The approach of SolveFoundation by bisection on the total force (the naive reference).
double ApproachByBisection(const FoundationRequest& r) {
  double lo = *std::min_element(r.gap.begin(), r.gap.end());
  double hi = lo + r.load / (r.stiffness * r.area[0]) + 1.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    double force = 0.0;
    for (std::size_t i = 0; i < r.gap.size(); ++i) {
      force += r.stiffness * r.area[i] * std::max(mid - r.gap[i], 0.0);
    }
    (force < r.load ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST_CASE("SolveFoundation: a flat indenter presses uniformly") {
  FoundationRequest r;
  r.gap.assign(16, 0.0);
  r.area.assign(16, 1e-5);
  r.stiffness = 1e9;
  r.load = 32.0;
  const FoundationResult out = SolveFoundation(r);
  CHECK(out.approach == Approx(32.0 / (1e9 * 16e-5)).epsilon(kTol));
  for (double f : out.force) CHECK(f == Approx(2.0).epsilon(kTol));
}

TEST_CASE("SolveFoundation agrees with bisection on random gaps, and its forces sum to the load") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> gap(0.0, 1e-4), area(1e-6, 4e-6);
  for (int trial = 0; trial < 50; ++trial) {
    FoundationRequest r;
    const int n = 1 + trial % 30;
    for (int i = 0; i < n; ++i) {
      r.gap.push_back(gap(rng));
      r.area.push_back(area(rng));
    }
    r.stiffness = 1e9;
    r.load = 1.0 + trial;
    const FoundationResult out = SolveFoundation(r);
    CHECK(out.approach == Approx(ApproachByBisection(r)).epsilon(1e-9));
    double sum = 0.0;
    for (double f : out.force) sum += f;
    CHECK(sum == Approx(r.load).epsilon(1e-9));
  }
}

TEST_CASE("SolveFoundation: a sphere on the foundation makes the closed-form patch") {
  // gaps r^2 / 2R: the patch radius a follows N = k pi a^4 / (4 R)
  const double R = 0.05, k = 1e9, N = 20.0, cell = 2e-5;
  FoundationRequest r;
  r.stiffness = k;
  r.load = N;
  std::vector<double> radius;
  for (int i = -400; i <= 400; ++i) {
    for (int j = -400; j <= 400; ++j) {
      const double x = i * cell, y = j * cell, rr = std::hypot(x, y);
      if (rr > 0.008) continue;
      r.gap.push_back(rr * rr / (2.0 * R));
      r.area.push_back(cell * cell);
      radius.push_back(rr);
    }
  }
  const FoundationResult out = SolveFoundation(r);
  const double a = std::pow(4.0 * R * N / (k * M_PI), 0.25);
  double reach = 0.0, moment = 0.0;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    if (out.force[i] > 0.0) reach = std::max(reach, radius[i]);
    moment += out.force[i] * radius[i];
  }
  CHECK(reach == Approx(a).epsilon(0.01));
  // the mean lever arm of the paraboloid pressure: 8 a / 15
  CHECK(moment / N == Approx(8.0 * a / 15.0).epsilon(0.01));
}

TEST_CASE("Patch generators of a uniformly pressed flat pad: force mu N, torsion mu N r_mean") {
  const double w = 0.02, h = 0.01, mu = 0.4;
  const std::vector<Contact> pad = UniformPad(w, h, 80);
  const Wrenches g = ComputePatchGenerators(pad, mu, 8, Eigen::Vector3d::Zero());
  REQUIRE(g.rows() == PatchGeneratorCount(8));
  REQUIRE(g.rows() == 26);
  double torsion = 0.0, tangential = 0.0;
  for (int k = 0; k < g.rows(); ++k) {
    // every generator presses with the patch's unit normal force
    CHECK(g(k, 2) == Approx(1.0).epsilon(kTol));
    torsion = std::max(torsion, std::abs(g(k, 5)));
    tangential = std::max(tangential, std::hypot(g(k, 0), g(k, 1)));
  }
  // the translations reach mu; the pure spin reaches mu times the mean radius
  CHECK(tangential == Approx(mu).epsilon(1e-12));
  CHECK(torsion == Approx(mu * RectangleMeanRadius(w, h)).epsilon(1e-3));
  // the first translation is along t_C and has no moment about the centre
  CHECK(g(0, 0) == Approx(mu).epsilon(kTol));
  CHECK(std::abs(g(0, 5)) < 1e-12);
}

TEST_CASE("Patch generators: the pressure centre shifts to the pad's edges, N times the half "
          "extent of moment, without friction") {
  // a uniformly pressed w x h pad in the z = 0 plane, normal +z, centred at the origin
  const double w = 0.02, h = 0.01, mu = 0.4;
  const int grid = 41;
  const std::vector<Contact> pad = UniformPad(w, h, grid);
  const Wrenches g = ComputePatchGenerators(pad, mu, 8, Eigen::Vector3d::Zero());
  // the hull's reach in a pure moment about y (the normal force at x = +-w/2) and about x
  // (at y = -+h/2): the largest over the generators of a linear function is at one of them
  double about_y = 0.0, about_x = 0.0;
  for (int k = 0; k < g.rows(); ++k) {
    CHECK(g(k, 2) == Approx(1.0).epsilon(kTol));  // every generator presses with N = 1
    about_x = std::max(about_x, std::abs(g(k, 3)));
    about_y = std::max(about_y, std::abs(g(k, 4)));
  }
  // by hand: the whole force on the edge row, the grid's outer cell centres, at the half extent
  // less half a cell (the rigid-pad limit)
  const double edge = 1.0 - 1.0 / grid;
  CHECK(about_y == Approx(edge * w / 2).epsilon(1e-9));
  CHECK(about_x == Approx(edge * h / 2).epsilon(1e-9));
  // the shift rows: no tangential force, moment N times the edge row's lever, the row's centre
  // on the pad's axis for the directions along its sides
  const int first = PatchGeneratorCount(8) - 8;
  for (int j = 0; j < 8; ++j) {
    INFO("shift " << j);
    CHECK(std::hypot(g(first + j, 0), g(first + j, 1)) < 1e-12);
    CHECK(std::abs(g(first + j, 5)) < 1e-12);
  }
  CHECK(g(first, 4) == Approx(-edge * w / 2).epsilon(1e-9));  // along +x (t_C): r x n = -x y
  CHECK(std::abs(g(first, 3)) < 1e-12);
  // a uniform pad's other rows keep their moments about the centre within the pad's torsion
  for (int k = 0; k < first; ++k) {
    CHECK(std::abs(g(k, 3)) < 1e-12);
    CHECK(std::abs(g(k, 4)) < 1e-12);
  }
}

TEST_CASE("Patch generators turn and move with the patch (rigid motion)") {
  std::vector<Contact> pad = UniformPad(0.02, 0.02, 6);
  // a curved patch: heights and normals vary, shares unequal
  double sum = 0.0;
  for (std::size_t i = 0; i < pad.size(); ++i) {
    const Eigen::Vector3d p = pad[i].p_OC;
    pad[i].p_OC.z() = 10.0 * p.squaredNorm();
    pad[i].n_C = Eigen::Vector3d(-20.0 * p.x(), -20.0 * p.y(), 1.0).normalized();
    pad[i].share = 1.0 + 0.1 * static_cast<double>(i % 5);
    sum += pad[i].share;
  }
  for (Contact& c : pad) c.share /= sum;
  const Eigen::Vector3d p_OR(0.01, -0.02, 0.03);
  const Wrenches g = ComputePatchGenerators(pad, 0.5, 8, p_OR);
  Eigen::Isometry3d X;
  X = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized());
  X.translation() = Eigen::Vector3d(0.3, -0.1, 0.2);
  std::vector<Contact> moved = pad;
  for (Contact& c : moved) {
    c.p_OC = X * c.p_OC;
    c.n_C = X.linear() * c.n_C;
    c.t_C = X.linear() * c.t_C;
  }
  const Wrenches gm = ComputePatchGenerators(moved, 0.5, 8, X * p_OR);
  Wrenches expected(g.rows(), 6);
  for (int k = 0; k < g.rows(); ++k) {
    expected.block<1, 3>(k, 0) = (X.linear() * g.block<1, 3>(k, 0).transpose()).transpose();
    expected.block<1, 3>(k, 3) = (X.linear() * g.block<1, 3>(k, 3).transpose()).transpose();
  }
  CHECK_ALL_CLOSE(gm, expected, 1e-9);
}

TEST_CASE("ComputePrimitiveWrenches: point rows first, then each patch's generators") {
  std::vector<Contact> contacts = UniformPad(0.01, 0.01, 3);
  for (Contact& c : contacts) c.patch = 4;
  Contact point;
  point.p_OC = Eigen::Vector3d(0.0, 0.0, 0.05);
  point.n_C = -Eigen::Vector3d::UnitZ();
  contacts.insert(contacts.begin() + 2, point);
  FrictionParams friction;
  friction.mu = 0.3;
  friction.edges = 8;
  REQUIRE(PrimitiveWrenchCount(contacts, friction) == 8 + 26);
  REQUIRE(HasPatches(contacts));
  const Wrenches w = ComputePrimitiveWrenches(contacts, friction, Eigen::Vector3d::Zero());
  REQUIRE(w.rows() == 34);
  const Wrenches point_rows = ComputePrimitiveWrenches({point}, friction, Eigen::Vector3d::Zero());
  CHECK_ALL_CLOSE(Wrenches(w.topRows(8)), point_rows, kTol);
  std::vector<Contact> pad(contacts);
  pad.erase(pad.begin() + 2);
  CHECK_ALL_CLOSE(Wrenches(w.bottomRows(26)),
                  ComputePatchGenerators(pad, 0.3, 8, Eigen::Vector3d::Zero()), kTol);
  ValidateContacts(contacts, friction);
}

TEST_CASE("ValidateContacts rejects bad patch shares") {
  FrictionParams friction;
  std::vector<Contact> pad = UniformPad(0.01, 0.01, 2);
  pad[0].share = 0.5;  // sums to 1.25
  CHECK_THROWS_WITH(ValidateContacts(pad, friction),
                    Catch::Contains("patch 0") && Catch::Contains("sum to"));
  pad = UniformPad(0.01, 0.01, 2);
  pad[1].share = 0.0;
  CHECK_THROWS_WITH(ValidateContacts(pad, friction), Catch::Contains("contact 1: share"));
  pad = UniformPad(0.01, 0.01, 2);
  pad[2].patch = -3;
  CHECK_THROWS_WITH(ValidateContacts(pad, friction), Catch::Contains("contact 2: patch"));
}

/// A flat pad's elements on the face y = y0 of the object, pushing along `e`.
JawPad FlatJawPad(double y0, double e, double slope, int n, double size) {
  JawPad pad;
  pad.e_O = Eigen::Vector3d(0.0, e, 0.0);
  const double cell = size / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = size * ((i + 0.5) / n - 0.5), z = size * ((j + 0.5) / n - 0.5);
      pad.p_OC.push_back(Eigen::Vector3d(x, y0, z));
      pad.n_C.push_back(Eigen::Vector3d(0.0, e, 0.0));
      pad.gap.push_back(slope * (x + 0.5 * size));  // the face leans away along +x
      pad.area.push_back(cell * cell);
    }
  }
  return pad;
}

TEST_CASE("PressJaw: a face leaning by alpha makes the object turn by alpha / 2") {
  // pad 0 meets a face square to it, pad 1 one leaning by alpha about z: with both pads in full
  // contact (linear foundation) and equal, the moments balance at half the lean
  const double alpha = 1e-3, size = 0.02, k = 1e9, load = 30.0;
  const std::array<JawPad, 2> pads = {FlatJawPad(-0.02, 1.0, 0.0, 20, size),
                                      FlatJawPad(0.02, -1.0, alpha, 20, size)};
  const JawPress out = PressJaw(pads, k, load);
  REQUIRE(out.balanced);
  CHECK(out.tilt_angle == Approx(alpha / 2.0).epsilon(1e-3));
  CHECK(std::abs(out.tilt.z()) == Approx(alpha / 2.0).epsilon(1e-3));
  // balanced: the two pads' pressure centres on one line along the closing axis
  double centre[2];
  for (int side = 0; side < 2; ++side) {
    double f = 0.0, fx = 0.0;
    for (std::size_t i = 0; i < pads[side].p_OC.size(); ++i) {
      f += out.force[side][i];
      fx += out.force[side][i] * pads[side].p_OC[i].x();
    }
    CHECK(f == Approx(load).epsilon(1e-9));
    centre[side] = fx / f;
  }
  CHECK(std::abs(centre[0] - centre[1]) < 1e-6 * size);
  // and off the middle: the pressure is no longer uniform on either pad
  CHECK(std::abs(centre[0]) > 1e-3 * size);
}

TEST_CASE("PressJaw: square faces need no turn") {
  const std::array<JawPad, 2> pads = {FlatJawPad(-0.02, 1.0, 0.0, 10, 0.02),
                                      FlatJawPad(0.02, -1.0, 0.0, 10, 0.02)};
  const JawPress out = PressJaw(pads, 1e9, 30.0);
  CHECK(out.balanced);
  CHECK(out.tilt_angle < 1e-12);
  for (double f : out.force[0]) CHECK(f == Approx(0.3).epsilon(1e-9));
}

}  // namespace
}  // namespace grasp::evaluator
