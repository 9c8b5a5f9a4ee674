#include "evaluator/contact.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "test_common.h"

/// CHECKs AllClose(a, b, tol) and reports the first failing index.
namespace grasp::evaluator {
namespace {

constexpr double kTol = 1e-12;
constexpr double kPi = 3.14159265358979323846;

/// Unit vectors drawn uniformly on the sphere with a fixed seed.
std::vector<Eigen::Vector3d> RandomUnitVectors(int count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss;
  std::vector<Eigen::Vector3d> out;
  while (static_cast<int>(out.size()) < count) {
    const Eigen::Vector3d v(gauss(rng), gauss(rng), gauss(rng));
    if (v.norm() > 1e-3) out.push_back(v.normalized());
  }
  return out;
}

/// Cross product written out by components, independent of Eigen's.
Eigen::Vector3d Cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
          a.x() * b.y() - a.y() * b.x()};
}

TEST_CASE("tangents are orthonormal and right-handed for random normals", "[contact]") {
  for (const Eigen::Vector3d& n : RandomUnitVectors(1000, 11)) {
    Eigen::Vector3d t1, t2;
    ComputeContactTangents(n, &t1, &t2);
    CHECK(std::abs(t1.norm() - 1.0) < kTol);
    CHECK(std::abs(t2.norm() - 1.0) < kTol);
    CHECK(std::abs(t1.dot(n)) < kTol);
    CHECK(std::abs(t2.dot(n)) < kTol);
    CHECK(std::abs(t1.dot(t2)) < kTol);
    CHECK_ALL_CLOSE(Cross(t1, t2), n, kTol);
  }
}

TEST_CASE("tangents follow the smallest-component rule", "[contact]") {
  // t1 = normalize(n x e), e the axis of the smallest |n| component, ties to the lowest index
  const std::vector<Eigen::Vector3d> normals = {
      Eigen::Vector3d(1, 2, 3).normalized(),  Eigen::Vector3d(3, -1, 2).normalized(),
      Eigen::Vector3d(2, 3, -1).normalized(), Eigen::Vector3d(1, 1, 2).normalized(),
      Eigen::Vector3d(2, 1, 1).normalized(),  Eigen::Vector3d(1, 1, 1).normalized()};
  const std::vector<int> axes = {0, 1, 2, 0, 1, 0};
  for (size_t i = 0; i < normals.size(); ++i) {
    Eigen::Vector3d t1, t2;
    ComputeContactTangents(normals[i], &t1, &t2);
    const Eigen::Vector3d expected_t1 =
        Cross(normals[i], Eigen::Vector3d::Unit(axes[i])).normalized();
    INFO("normal " << i);
    CHECK_ALL_CLOSE(t1, expected_t1, kTol);
    CHECK_ALL_CLOSE(t2, Cross(normals[i], t1), kTol);
  }
}

TEST_CASE("axis-aligned normals give axis-aligned tangents", "[contact]") {
  struct Case {
    Eigen::Vector3d n, t1, t2;
  };
  const std::vector<Case> cases = {
      {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()},
      {-Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY()},
      {Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX()},
      {-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitX()},
      {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX()},
      {-Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX()},
  };
  for (const Case& c : cases) {
    Eigen::Vector3d t1, t2;
    ComputeContactTangents(c.n, &t1, &t2);
    INFO("n = " << c.n.transpose());
    // exact: no rounding for axis-aligned input
    CHECK(t1 == c.t1);
    CHECK(t2 == c.t2);
  }
}

TEST_CASE("primitive wrenches: unit normal force, friction of length mu, torque arm", "[contact]") {
  const std::vector<Eigen::Vector3d> normals = RandomUnitVectors(5, 23);
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  std::vector<Contact> contacts;
  for (const Eigen::Vector3d& n : normals) {
    Contact c;
    c.p_OC = Eigen::Vector3d(coord(rng), coord(rng), coord(rng));
    c.n_C = 3.0 * n;  // not unit: normalised by ComputePrimitiveWrenches
    contacts.push_back(c);
  }
  const Eigen::Vector3d p_OR(0.3, -0.2, 0.5);
  for (const FrictionParams friction :
       {FrictionParams{0.3, 8}, FrictionParams{0.7, 5}, FrictionParams{0.0, 3}}) {
    const Wrenches w = ComputePrimitiveWrenches(contacts, friction, p_OR);
    REQUIRE(w.rows() == static_cast<Eigen::Index>(contacts.size()) * friction.edges);
    for (size_t i = 0; i < contacts.size(); ++i) {
      const Eigen::Vector3d n = normals[i];
      Eigen::Vector3d t1, t2;
      ComputeContactTangents(n, &t1, &t2);
      for (int j = 0; j < friction.edges; ++j) {
        INFO("contact " << i << " edge " << j << " mu " << friction.mu);
        const Eigen::Index row = static_cast<Eigen::Index>(i) * friction.edges + j;
        const Eigen::Vector3d f = w.block<1, 3>(row, 0).transpose();
        const Eigen::Vector3d tau = w.block<1, 3>(row, 3).transpose();
        CHECK(std::abs(f.dot(n) - 1.0) < kTol);
        const Eigen::Vector3d tangential = f - n;
        CHECK(std::abs(tangential.norm() - friction.mu) < kTol);
        // angle th_j = 2 pi j / m, measured from t1 towards t2
        const double th = 2.0 * kPi * j / friction.edges;
        CHECK(std::abs(tangential.dot(t1) - friction.mu * std::cos(th)) < kTol);
        CHECK(std::abs(tangential.dot(t2) - friction.mu * std::sin(th)) < kTol);
        CHECK_ALL_CLOSE(tau, Cross(contacts[i].p_OC - p_OR, f), kTol);
      }
    }
  }
}

TEST_CASE("edge 0 lies along t1", "[contact]") {
  Contact c;
  c.p_OC = Eigen::Vector3d(1, 0, 0);
  c.n_C = Eigen::Vector3d(-1, 0, 0);
  const Wrenches w = ComputePrimitiveWrenches({c}, FrictionParams{0.5, 8}, Eigen::Vector3d::Zero());
  // n = -x: t1 = -z, so f_0 = (-1, 0, -0.5) and tau_0 = x x f_0 = (0, 0.5, 0)
  Vector6d expected;
  expected << -1, 0, -0.5, 0, 0.5, 0;
  CHECK_ALL_CLOSE(w.row(0).transpose(), expected, kTol);
}

TEST_CASE("ValidateContacts names the contact and field", "[contact]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Contact> contacts(3);
  contacts[0].n_C = Eigen::Vector3d(0, 0, 2);
  contacts[1].p_OC = Eigen::Vector3d(1, 2, 3);
  const FrictionParams friction;
  CHECK_NOTHROW(ValidateContacts(contacts, friction));

  SECTION("normal not finite") {
    contacts[2].n_C.x() = nan;
    CHECK_THROWS_WITH(ValidateContacts(contacts, friction), "contact 2: normal is not finite");
  }
  SECTION("normal of zero length") {
    contacts[0].n_C.setZero();
    CHECK_THROWS_WITH(ValidateContacts(contacts, friction), "contact 0: normal has zero length");
  }
  SECTION("point not finite") {
    contacts[1].p_OC.z() = inf;
    CHECK_THROWS_WITH(ValidateContacts(contacts, friction), "contact 1: point is not finite");
  }
  SECTION("negative mu") {
    CHECK_THROWS_WITH(ValidateContacts(contacts, FrictionParams{-1.0, 8}),
                      "mu -1: must be a finite number between 0 and 1000");
  }
  SECTION("mu not finite") {
    CHECK_THROWS_AS(ValidateContacts(contacts, FrictionParams{nan, 8}), std::invalid_argument);
  }
  SECTION("too few edges") {
    CHECK_THROWS_WITH(ValidateContacts(contacts, FrictionParams{0.3, 2}),
                      "edges 2: must be between 3 and 64");
  }
  SECTION("no contacts") { CHECK_THROWS_WITH(ValidateContacts({}, friction), "no contacts"); }
  SECTION("too many friction edges in all") {
    std::vector<Contact> many(129, contacts[0]);
    CHECK_THROWS_WITH(ValidateContacts(many, friction),
                      Catch::Contains("at most 1024 friction-cone edges"));
    many.resize(128);
    CHECK_NOTHROW(ValidateContacts(many, friction));
  }
}

TEST_CASE("normals and tangents of any length give the same wrenches") {
  const FrictionParams friction{0.3, 8};
  const std::vector<Contact> unit = {{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
                                      Eigen::Vector3d(0, 1, 1)},
                                     {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0)}};
  const Wrenches expected = ComputePrimitiveWrenches(unit, friction, Eigen::Vector3d::Zero());
  for (double scale : {1e-200, 1e-20, 1e20, 1e300}) {
    INFO("scale " << scale);
    std::vector<Contact> scaled = unit;
    for (Contact& c : scaled) {
      c.n_C *= scale;
      c.t_C *= scale;
    }
    CHECK_NOTHROW(ValidateContacts(scaled, friction));
    const Wrenches w = ComputePrimitiveWrenches(scaled, friction, Eigen::Vector3d::Zero());
    CHECK((w - expected).cwiseAbs().maxCoeff() < 1e-12);
  }
}

}  // namespace
}  // namespace grasp::evaluator
