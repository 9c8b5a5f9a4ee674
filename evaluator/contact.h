#pragma once
/// @file
/// Point contacts with Coulomb friction and their primitive wrenches (paper eq. 1).

#include <vector>

#include <Eigen/Core>

#include "geometry/types.h"

namespace grasp::evaluator {

/// A frictional point contact on the object, in the object frame O.
struct Contact {
  Eigen::Vector3d p_OC = Eigen::Vector3d::Zero();  ///< contact point, in O
  Eigen::Vector3d n_C = Eigen::Vector3d::UnitZ();  ///< unit normal pointing **into** the object
};

/// Linearised Coulomb friction.
struct FrictionParams {
  double mu = 0.3;  ///< friction coefficient (>= 0)
  int edges = 8;    ///< pyramid edges per contact (>= 3)
};

/// A deterministic right-handed tangent basis (t1, t2) of the unit normal `n`: t1 lies along
/// n x e, e the coordinate axis least aligned with n, so axis-aligned normals get axis-aligned
/// tangents; t2 = n x t1.
void ComputeContactTangents(const Eigen::Vector3d& n, Eigen::Vector3d* t1, Eigen::Vector3d* t2);

/// Primitive wrenches w_ij = [f_ij ; (p_OC_i - p_OR) x f_ij] with
/// f_ij = n_i + mu (cos th_j t1_i + sin th_j t2_i), th_j = 2 pi j / edges: rows
/// i * edges + j. Torques are about the point `p_OR` (in O). Normals are normalised here.
/// @pre contacts validated by ValidateContacts.
Wrenches ComputePrimitiveWrenches(const std::vector<Contact>& contacts,
                                  const FrictionParams& friction, const Eigen::Vector3d& p_OR);

/// @throws std::invalid_argument naming the contact and field if a point or normal is not
///         finite, a normal is (near) zero, or the list is empty; or if mu < 0 or not finite,
///         or edges < 3.
void ValidateContacts(const std::vector<Contact>& contacts, const FrictionParams& friction);

}  // namespace grasp::evaluator
