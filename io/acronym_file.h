#pragma once
/// @file
/// A stored result as an HDF5 file in the ACRONYM layout (Eppner et al., "ACRONYM: A
/// Large-Scale Grasp Dataset Based on Simulation", ICRA 2021), the layout Contact-GraspNet and
/// GraspGen read: `grasps/transforms` (N x 4 x 4) and the object and gripper keys, with our
/// scores under `grasps/qualities/disturbance/` (README.md, "ACRONYM export").
///
/// Frames: ACRONYM stores the pose of the gripper's root frame H in the object frame O. For the
/// Panda, H is the hand frame: fingers along x_H, approach along +z_H, the TCP kPandaTcpOffset
/// ahead of the origin along z_H. Here H has x_H = y_G (the closing direction), y_H = -x_G,
/// z_H = z_G, and its origin tcp_offset behind the TCP (G's origin) along z_G: for a URDF
/// gripper the root link's distance behind G along z_G (0.1034 m for the Franka hand's
/// panda_hand, so its H is ACRONYM's), else kPandaTcpOffset for the gripper named "panda" and 0
/// for the others (H is then G turned about z_G).

#include <string>

#include <Eigen/Geometry>

#include "database/grasp_database.h"
#include "gripper/gripper.h"

namespace grasp::io {

/// m, the Panda hand's TCP ahead of its root frame along z (franka_description's
/// panda_hand_tcp; ACRONYM's finger markers span z_H 0.066 to 0.112 around it).
constexpr double kPandaTcpOffset = 0.1034;

/// m, the distance from H's origin to the TCP along z_H for the gripper named `gripper_name`.
double AcronymTcpOffset(const std::string& gripper_name);

/// m, the same for a gripper: a URDF gripper's root link distance behind G along z_G, else by
/// name.
double AcronymTcpOffset(const gripper::Gripper& gripper);

/// X_GH: the ACRONYM root frame H in the gripper frame G for a gripper with this TCP offset.
Eigen::Isometry3d AcronymRootFrame(double tcp_offset);

/// The bytes of the HDF5 file of `stored` (its grasps as filtered, by rank):
/// - `grasps/transforms` (N, 4, 4) float64 X_OH; `grasps/tcp_transforms` (N, 4, 4) X_OG;
///   `grasps/widths`, `grasps/openings` (NaN for hands), `grasps/scores` (N) float64;
///   `grasps/ranks`, `grasps/draws`, `grasps/num_contacts` (N) int64;
/// - URDF grippers: `grasps/root_transforms` (N, 4, 4) the URDF root link in O,
///   `grasps/joints` and `grasps/open_joints` (N, J) float64 in the order of
///   `gripper/joint_names` (J strings);
/// - `grasps/qualities/disturbance/{min_radius_exact, min_radius, volume, epsilon,
///   gws_volume}` (N) float64 (+inf where S is open) and `.../force_closure` (N) int8;
/// - where any grasp has a stored validation (`grasp validate --db`):
///   `grasps/qualities/mujoco/object_in_gripper` (N) int8 (1 held through lift and shake, 0 not,
///   -1 not simulated), `.../breaking_force` (N) float64 N (+inf: no slip up to the push limit,
///   NaN: no push ran), `.../predicted_force` and `.../force_ratio` (N) float64 (NaN: none);
/// - `grasps/contacts/{positions, normals, tangents}` (N, K, 3) float64 in O, K the most
///   contacts of a grasp, rows past a grasp's num_contacts NaN;
/// - `object/file` (the mesh path), `object/name`, `object/scale` (meters per mesh unit),
///   `object/volume` (m^3, when known); `gripper/type` (its name, as ACRONYM's "panda"),
///   `gripper/kind` ("parallel_jaw", "multi_finger"), `gripper/tcp_offset` (m),
///   `gripper/yaml`. Strings are variable-length UTF-8 scalars.
/// @throws InputError naming the object if its stored JSON is malformed or HDF5 fails.
std::string AcronymFile(const database::StoredResult& stored);

}  // namespace grasp::io
