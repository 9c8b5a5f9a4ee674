#pragma once
/// @file
/// Objects dropped onto a table in MuJoCo until they are at rest: the physics of `grasp scene
/// generate`'s tabletop arrangements (docs/commands/scene.md).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/mesh.h"

namespace grasp::validate {

/// The settling's settings.
struct SettleParams {
  double density = 500.0;  ///< kg/m^3, every object
  double mu = 0.5;         ///< friction between objects and with the table
  double timestep = 0.002;     ///< s
  double max_time = 10.0;      ///< s, simulated at most
  /// At rest: every object's centre of mass slower than rest_speed (m/s) and its rotation
  /// slower than rest_spin (rad/s) for rest_time (s) in a row.
  double rest_speed = 0.0005;
  double rest_spin = 0.01;
  double rest_time = 0.25;
  /// false: simulate max_time whatever the motion (the tests' check of rest)
  bool stop_at_rest = true;
};

/// Objects on the table z = 0 of the world W, under gravity along -z of W.
struct SettleRequest {
  /// Each object's mesh in its frame O (closed, outward; collided as its convex hull).
  std::vector<const geometry::TriangleMesh*> meshes;
  std::vector<Eigen::Isometry3d> X_WO;  ///< each object's start, above the table
  SettleParams params;
};

struct SettleResult {
  std::vector<Eigen::Isometry3d> X_WO;  ///< each object's pose at the end
  double sim_seconds = 0.0;
  bool at_rest = false;  ///< the rest criterion held at the end
};

/// Simulates the objects falling and settling on the table. Deterministic.
/// @throws std::invalid_argument for mismatched sizes, a mesh without volume or a flat hull;
///         std::runtime_error for a MuJoCo error ("MuJoCo: ...").
SettleResult Settle(const SettleRequest& request);

}  // namespace grasp::validate
