#include "evaluator/contact.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "common/assert.h"
#include "evaluator/pad_contact.h"

namespace grasp::evaluator {
namespace {

/// A given tangent whose part in the tangent plane is shorter than this, relative to the
/// tangent, is ignored (it is along the normal).
constexpr double kMinTangentPart = 1e-12;
constexpr double kPi = 3.14159265358979323846;

/// `v` scaled to unit length without overflow or underflow: directly when its squared norm
/// is well inside the doubles (the same bits as Eigen's normalized()), else by its largest
/// component first; zero for a zero vector.
Eigen::Vector3d SafeNormalized(const Eigen::Vector3d& v) {
  const double scale = v.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return Eigen::Vector3d::Zero();
  if (scale > 1e-150 && scale < 1e150) return v.normalized();
  return (v / scale).normalized();
}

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
  const Eigen::Vector3d unit_n = SafeNormalized(n);
  // the axis least aligned with n, ties to the lowest index
  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(unit_n(k)) < std::abs(unit_n(axis))) axis = k;
  }
  *t1 = unit_n.cross(Eigen::Vector3d::Unit(axis)).normalized();
  *t2 = unit_n.cross(*t1);
}

int PrimitiveWrenchCount(const std::vector<Contact>& contacts, const FrictionParams& friction) {
  std::set<int> patches;
  int points = 0;
  for (const Contact& c : contacts) {
    if (c.patch < 0) {
      ++points;
    } else {
      patches.insert(c.patch);
    }
  }
  return points * friction.edges +
         static_cast<int>(patches.size()) * PatchGeneratorCount(friction.edges);
}

bool HasPatches(const std::vector<Contact>& contacts) {
  return std::any_of(contacts.begin(), contacts.end(),
                     [](const Contact& c) { return c.patch >= 0; });
}

namespace {

/// The point contacts' rows (the layout without patches).
Wrenches PointWrenches(const std::vector<Contact>& contacts, const FrictionParams& friction,
                       const Eigen::Vector3d& p_OR) {
  GRASP_ASSERT(std::all_of(contacts.begin(), contacts.end(), [](const Contact& c) {
    return c.p_OC.allFinite() && c.n_C.allFinite() && c.n_C.cwiseAbs().maxCoeff() > 0.0;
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
    const Eigen::Vector3d n = SafeNormalized(contacts[i].n_C);
    Eigen::Vector3d t1, t2;
    const Eigen::Vector3d t_unit = SafeNormalized(contacts[i].t_C);
    const Eigen::Vector3d t_given = t_unit - t_unit.dot(n) * n;
    if (t_given.norm() > kMinTangentPart) {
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

}  // namespace

Wrenches ComputePrimitiveWrenches(const std::vector<Contact>& contacts,
                                  const FrictionParams& friction, const Eigen::Vector3d& p_OR) {
  if (!HasPatches(contacts)) return PointWrenches(contacts, friction, p_OR);
  std::vector<Contact> points;
  std::map<int, std::vector<Contact>> patches;
  for (const Contact& c : contacts) {
    if (c.patch < 0) {
      points.push_back(c);
    } else {
      patches[c.patch].push_back(c);
    }
  }
  Wrenches wrenches(PrimitiveWrenchCount(contacts, friction), 6);
  const Wrenches point_rows = PointWrenches(points, friction, p_OR);
  wrenches.topRows(point_rows.rows()) = point_rows;
  Eigen::Index row = point_rows.rows();
  for (const auto& [id, elements] : patches) {
    const Wrenches g = ComputePatchGenerators(elements, friction.mu, friction.edges, p_OR);
    wrenches.middleRows(row, g.rows()) = g;
    row += g.rows();
  }
  return wrenches;
}

void ValidateFriction(const FrictionParams& friction) { ValidateFields(friction); }

void ValidateContacts(const std::vector<Contact>& contacts, const FrictionParams& friction) {
  ValidateFriction(friction);
  if (contacts.empty()) Fail("no contacts");
  if (!HasPatches(contacts) &&
      static_cast<long>(contacts.size()) * friction.edges > kMaxContactEdges) {
    Fail(std::to_string(contacts.size()) + " contacts of " + std::to_string(friction.edges) +
         " edges: at most " + std::to_string(kMaxContactEdges) +
         " friction-cone edges in all (the 6-D hull's cost grows steeply with them; 128 "
         "contacts of 8 edges take seconds)");
  }
  if (HasPatches(contacts)) {
    const long elements = std::count_if(contacts.begin(), contacts.end(),
                                        [](const Contact& c) { return c.patch >= 0; });
    if (elements > kMaxPatchElements) {
      Fail(std::to_string(elements) + " patch elements: at most " +
           std::to_string(kMaxPatchElements) + " in all");
    }
    if (PrimitiveWrenchCount(contacts, friction) > kMaxContactEdges) {
      Fail(std::to_string(PrimitiveWrenchCount(contacts, friction)) +
           " primitive wrenches (point contacts times edges plus patch generators): at most " +
           std::to_string(kMaxContactEdges));
    }
  }
  std::map<int, double> share_sums;
  for (size_t i = 0; i < contacts.size(); ++i) {
    if (!contacts[i].p_OC.allFinite()) Fail(ContactMessage(i, "point is not finite"));
    if (!contacts[i].n_C.allFinite()) Fail(ContactMessage(i, "normal is not finite"));
    if (!(contacts[i].n_C.cwiseAbs().maxCoeff() > 0.0)) {
      Fail(ContactMessage(i, "normal has zero length"));
    }
    if (!contacts[i].t_C.allFinite()) Fail(ContactMessage(i, "tangent is not finite"));
    if (contacts[i].patch < -1) Fail(ContactMessage(i, "patch must be -1 (a point) or >= 0"));
    if (contacts[i].patch >= 0) {
      const double share = contacts[i].share;
      if (!(share > 0.0 && share <= 1.0 + 1e-12)) {
        Fail(ContactMessage(i, "share must be in (0, 1] for a patch element"));
      }
      share_sums[contacts[i].patch] += share;
    }
  }
  for (const auto& [id, sum] : share_sums) {
    if (std::abs(sum - 1.0) > 1e-6) {
      Fail("patch " + std::to_string(id) + ": its elements' shares sum to " + std::to_string(sum) +
           ", not 1");
    }
  }
}

}  // namespace grasp::evaluator
