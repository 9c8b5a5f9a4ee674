#pragma once
/// @file
/// The MuJoCo scene of one grasp as MJCF text: the object as a free body of convex pieces, the
/// gripper's palm as a free body welded to a mocap target at the grasp pose, and its fingers on
/// slide joints driven by motors. README.md, "Physics validation", documents every constant.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/mesh.h"
#include "planner/gripper.h"
#include "validate/validate_params.h"

namespace grasp::validate {

/// Mass, centroid and inertia of a solid of uniform density.
struct RigidInertia {
  double volume = 0.0;                              ///< m^3
  double mass = 0.0;                                ///< kg
  Eigen::Vector3d p_OCm = Eigen::Vector3d::Zero();  ///< centre of mass, in O
  Eigen::Matrix3d I_Cm = Eigen::Matrix3d::Zero();   ///< kg m^2, about p_OCm, axes of O
};

/// The inertia of the closed, outward-oriented `mesh` (divergence theorem over its signed
/// tetrahedra) with `density` kg/m^3, or scaled to `mass` when mass > 0.
/// @throws std::invalid_argument if the enclosed volume is not positive.
RigidInertia ComputeRigidInertia(const geometry::TriangleMesh& mesh, double density,
                                 double mass = 0.0);

/// Masses of the simulated gripper (kg): a palm heavy enough to stay where the weld holds it,
/// light fingers.
constexpr double kPalmMass = 1.0;
constexpr double kFingerMass = 0.05;

/// What the scene is made of.
struct SceneInput {
  /// Convex collision pieces of the object, their points in O (MuJoCo collides each piece
  /// by its convex hull).
  std::vector<Points3> parts;
  RigidInertia inertia;
  planner::Gripper gripper;  ///< a box parallel jaw
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
  double opening = 0.0;  ///< m, parallel jaw: initial distance between the pad faces
  /// Hand: fingertip centres in G the fingers start from (one per finger); a finger starting
  /// at its closed end is fixed there (it touched nothing when planned).
  std::vector<Eigen::Vector3d> p_GTips;
  /// URDF jaw: the full joint vector at the grasp (pads backed off by the clearance) and at
  /// the open end; the links that move between them ride on the left or right slide joint.
  Eigen::VectorXd q;
  Eigen::VectorXd q_open;
  double squeeze = 0.0;  ///< N, each finger's closing force (sets the joint damping)
  ValidateParams params;
};

/// Names in the scene, for looking up ids.
inline constexpr const char* kObjectBody = "object";
inline constexpr const char* kPalmBody = "palm";
inline constexpr const char* kLeftBody = "left_finger";
inline constexpr const char* kRightBody = "right_finger";
inline constexpr const char* kTargetBody = "target";
/// Hand fingertip body i is "finger" + i (its joint and motor too).
inline constexpr const char* kFingerPrefix = "finger";

/// True when a hand finger starting at `p_GTip` can move (it is not at its closed end).
bool FingerMoves(const planner::FingerParams& finger, const Eigen::Vector3d& p_GTip);

/// The MJCF document. World = O; gravity is off (the trials switch it on).
/// @pre the gripper is a box parallel jaw (no collision meshes), a URDF parallel jaw with q and
///      q_open of the tree's joint count, or a built-in hand with p_GTips.size() == its fingers.
std::string BuildSceneMjcf(const SceneInput& input);

}  // namespace grasp::validate
