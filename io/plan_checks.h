#pragma once
/// @file
/// Checks of a plan document read back for simulation (`grasp validate`): what a plan may
/// hold when it was written by `grasp plan` and not edited since, so that a hand-edited or
/// stale plan is refused with one line instead of simulated.

#include <string>

#include "gripper/gripper.h"
#include "io/json.h"
#include "io/object_loader.h"
#include "planner/plan.h"

namespace grasp::io {

/// Tolerance of a plan's rotation matrices: max |R^T R - I| entry and |det R - 1| (the plan
/// writes 17 digits, so a rotation it wrote is off by round-off only).
constexpr double kPlanRotationTolerance = 1e-6;
/// Tolerance of a plan's joint values beyond their limits, rad or m.
constexpr double kPlanJointTolerance = 1e-6;

/// Checks that `X` is a rigid motion: finite, its rotation part orthonormal with determinant
/// +1 within kPlanRotationTolerance, its bottom row exactly 0 0 0 1.
/// @throws InputError "WHERE: not a rigid motion: ..." naming what is wrong (scaled, skewed,
///         mirrored, the bottom row).
void CheckRigidPose(const Eigen::Isometry3d& X, const std::string& where);

/// Checks one grasp of a plan before it is simulated: its poses rigid (CheckRigidPose), its
/// actuated joint values (URDF grippers) within the limits of `gripper`'s tree (mimic joints
/// follow them and are not checked), its min_radius scores
/// not negative nor NaN. `where` names the grasp ("plan.json: grasps[3]").
/// @throws InputError naming the grasp and the field.
void CheckPlannedGrasp(const planner::PlannedGrasp& grasp, const gripper::Gripper& gripper,
                       const std::string& where);

/// Checks that the object a plan is validated on is the one it was planned on: the plan's
/// `object.mesh` block (`recorded`, as MeshToJson wrote it) against `object` loaded again,
/// by its units (known, and those `object` was loaded with) and its vertex and triangle counts
/// (the keys the plan has).
/// @throws InputError "WHERE: ..." for unknown units or counts that differ.
void CheckPlanObject(const Json& recorded, const LoadedObject& object, const std::string& where);

}  // namespace grasp::io
