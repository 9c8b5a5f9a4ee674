#pragma once
/// @file
/// The trials of one grasp in MuJoCo (internal to validate/): close and settle, hold (lift and
/// shake under gravity), and the disturbance pushes (docs/commands/validate.md, "The trials").

#include "validate/mjcf_scene.h"
#include "validate/validate.h"

namespace grasp::validate {

/// s, a constant push of the bisection rises smoothly from 0 over this time, then is held.
constexpr double kPushRise = 0.02;

/// The three trials of one grasp on the scene `scene` (the object's pieces and inertia, the
/// gripper at the grasp), the prediction from `grasp`, pushes limited at max_push x grip_force.
/// Deterministic. @throws std::runtime_error for a MuJoCo error.
GraspValidation SimulateGrasp(const SceneInput& scene, const SimGrasp& grasp, double grip_force);

}  // namespace grasp::validate
