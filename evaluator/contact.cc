#include "evaluator/contact.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "common/assert.h"

namespace grasp::evaluator {
namespace {

/// Normals shorter than this are rejected as zero.
constexpr double kMinNormalLength = 1e-12;
constexpr double kPi = 3.14159265358979323846;

/// Throws std::invalid_argument with `what`.
[[noreturn]] void Fail(const std::string& what) { throw std::invalid_argument(what); }

/// "contact <i>: <what>".
std::string ContactMessage(size_t i, const std::string& what) {
  std::ostringstream out;
  out << "contact " << i << ": " << what;
  return out.str();
}

}  // namespace

void ComputeContactTangents(const Eigen::Vector3d& n, Eigen::Vector3d* t1, Eigen::Vector3d* t2) {
  const Eigen::Vector3d unit_n = n.normalized();
  // the axis least aligned with n, ties to the lowest index
  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(unit_n(k)) < std::abs(unit_n(axis))) axis = k;
  }
  *t1 = unit_n.cross(Eigen::Vector3d::Unit(axis)).normalized();
  *t2 = unit_n.cross(*t1);
}

Wrenches ComputePrimitiveWrenches(const std::vector<Contact>& contacts,
                                  const FrictionParams& friction, const Eigen::Vector3d& p_OR) {
  GRASP_ASSERT(std::all_of(contacts.begin(), contacts.end(), [](const Contact& c) {
    return c.p_OC.allFinite() && c.n_C.allFinite() && c.n_C.norm() > kMinNormalLength;
  }));
  const int m = friction.edges;
  Wrenches wrenches(static_cast<Eigen::Index>(contacts.size()) * m, 6);
  // edge directions in the tangent plane, shared by every contact
  Eigen::VectorXd cos_th(m), sin_th(m);
  for (int j = 0; j < m; ++j) {
    const double th = 2.0 * kPi * j / m;
    cos_th(j) = std::cos(th);
    sin_th(j) = std::sin(th);
  }
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Eigen::Vector3d n = contacts[i].n_C.normalized();
    Eigen::Vector3d t1, t2;
    const Eigen::Vector3d t_given = contacts[i].t_C - contacts[i].t_C.dot(n) * n;
    if (t_given.norm() > kMinNormalLength) {
      t1 = t_given.normalized();
      t2 = n.cross(t1);
    } else {
      ComputeContactTangents(n, &t1, &t2);
    }
    const Eigen::Vector3d r = contacts[i].p_OC - p_OR;
    for (int j = 0; j < m; ++j) {
      const Eigen::Vector3d f = n + friction.mu * (cos_th(j) * t1 + sin_th(j) * t2);
      const Eigen::Index row = static_cast<Eigen::Index>(i) * m + j;
      wrenches.block<1, 3>(row, 0) = f.transpose();
      wrenches.block<1, 3>(row, 3) = r.cross(f).transpose();
    }
  }
  return wrenches;
}

void ValidateFriction(const FrictionParams& friction) { ValidateFields(friction); }

void ValidateContacts(const std::vector<Contact>& contacts, const FrictionParams& friction) {
  ValidateFriction(friction);
  if (contacts.empty()) Fail("no contacts");
  for (size_t i = 0; i < contacts.size(); ++i) {
    if (!contacts[i].p_OC.allFinite()) Fail(ContactMessage(i, "point is not finite"));
    if (!contacts[i].n_C.allFinite()) Fail(ContactMessage(i, "normal is not finite"));
    if (!(contacts[i].n_C.norm() > kMinNormalLength)) {
      Fail(ContactMessage(i, "normal has zero length"));
    }
    if (!contacts[i].t_C.allFinite()) Fail(ContactMessage(i, "tangent is not finite"));
  }
}

}  // namespace grasp::evaluator
