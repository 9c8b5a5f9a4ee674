#pragma once
/// @file
/// A proposed grasp and the reasons a proposal can be turned down.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "evaluator/contact.h"
#include "gripper/configuration.h"

namespace grasp::planner {

/// A grasp proposed by a sampler: a gripper pose, the gripper's configuration there (width,
/// opening, fingertips, joints: gripper::Configuration) and the contacts it makes.
struct GraspCandidate : gripper::Configuration {
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();  ///< gripper frame G in O
  std::vector<evaluator::Contact> contacts;  ///< in O, inward normals, tangents from G
  /// URDF grippers: the link (index into the tree's links) each contact lies on; else empty.
  std::vector<int> contact_links;
  /// URDF grippers: G at the start of the approach, params.standoff behind X_OG along -z_G.
  Eigen::Isometry3d X_OGPregrasp = Eigen::Isometry3d::Identity();
  int draw = -1;    ///< sampler draw that proposed it
  int variant = 0;  ///< which proposal of that draw (approach angle)
};

/// Why a sampler draw or a candidate was turned down, in pipeline order.
enum class Rejection {
  kNoOppositeSurface,    ///< antipodal: the ray into the object found no exit (open mesh)
  kTooWide,              ///< antipodal: the opposite surface is beyond the maximum opening
  kNotAntipodal,         ///< antipodal: the opposite normal is outside the friction cone
  kNotPromising,         ///< contact set: the normals do not oppose enough
  kPadInside,            ///< a pad or fingertip starts inside the object (hand too small)
  kTooFewContacts,       ///< a pad touches nothing, or fewer than 3 fingertips touch
  kSqueezeNotHeld,       ///< patch model: the jaw's squeeze itself would turn the object
  kCollisionGrasp,       ///< the gripper intersects the object at the grasp pose
  kCollisionApproach,    ///< ... on the straight approach from the standoff
  kCollisionObstacle,    ///< the gripper meets a scene obstacle (at the grasp or approaching)
  kTable,                ///< the gripper goes below the support plane
  kNotForceClosure,      ///< the wrench set does not contain the origin in its interior
  kOffsetNotResistible,  ///< force closure, but the offset wrench (gravity) is not resisted
  kEvaluationFailed,     ///< the hull failed (degenerate contacts)
};

constexpr int kNumRejections = 14;

/// snake_case names: "no_opposite_surface", ..., "evaluation_failed" (JSON keys).
const char* ToString(Rejection rejection);

/// Counts per reason.
using RejectionCounts = std::array<long, kNumRejections>;

}  // namespace grasp::planner
