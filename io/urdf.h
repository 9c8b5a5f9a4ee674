#pragma once
/// @file
/// Reading a URDF file (liburdfdom) into a gripper::KinematicTree, with its meshes loaded.
///
/// What is read: links with their collision and visual geometry (box, cylinder, sphere, mesh
/// with scale, each with its origin), joints (revolute, continuous, prismatic, fixed) with
/// origin, axis, limits and mimic. Inertia, materials, transmissions and the rest are ignored.
/// Meshes: `package://NAME/PATH`, `file://PATH`, absolute and relative paths
/// (UrdfResourceCandidates), read with assimp (geometry::LoadMesh) and converted to meters:
/// vertices = URDF scale * COLLADA <unit meter> * file coordinates, the COLLADA <up_axis> not
/// applied (the ROS convention; see gripper/KINEMATICS.md). Every file and scale is read once
/// and the mesh shared. Nothing is printed: urdfdom's console_bridge messages are captured
/// and end up in the error message.

#include <cstddef>
#include <string>
#include <vector>

#include "gripper/kinematic_tree.h"
#include "io/input_error.h"

namespace grasp::io {

/// Deepest nesting of XML elements in a URDF (a URDF needs 5: robot, link, collision, geometry,
/// mesh).
constexpr int kMaxUrdfDepth = 100;
/// Largest URDF file, in bytes (16 MiB).
constexpr std::size_t kMaxUrdfBytes = 16u << 20;

/// What to read besides the kinematics and the collision geometry.
struct UrdfReadParams {
  /// Read the visual meshes (for reports); false keeps their entries with their resolved
  /// path and a null mesh (the files must still exist).
  bool visual_meshes = true;
};

/// Reads the URDF file at `path` and builds its tree (gripper::BuildKinematicTree); the
/// tree's source is `path` as given.
/// @throws InputError with a one-line message naming the file, and where it applies the line
///         and the element: a missing or unreadable file (CheckInputFile: a FIFO, a device or
///         a file over kMaxUrdfBytes too), elements nested deeper than kMaxUrdfDepth, XML
///         that does not parse (with line
///         and column), a URDF that urdfdom rejects or reports errors in (its messages,
///         joined), an unsupported joint type (planar, floating), a mesh that cannot be found
///         or read, and every check of gripper::BuildKinematicTree (a link or joint the URDF
///         lacks, a mimic of a missing joint, a loop in the kinematic tree, bad axes, ...).
gripper::KinematicTree ReadUrdf(const std::string& path, const UrdfReadParams& params = {});

/// The files a URDF mesh reference may mean, in order of preference (ReadUrdf takes the first
/// that exists), for a URDF in the folder `urdf_dir`:
/// - `package://NAME/PATH`: ANCESTOR/PATH for the nearest ancestor folder of urdf_dir (itself
///   included) named NAME (the URDF is inside its package), then urdf_dir/NAME/PATH (the
///   package beside the URDF), then urdf_dir/PATH (the package's content beside the URDF, as
///   in ../shared/grippers);
/// - `file://PATH`: PATH (relative to urdf_dir when relative);
/// - a path without a scheme: itself if absolute, else urdf_dir/PATH.
/// Paths are lexically normalised. Empty for another scheme (e.g. "model://", "http://"), an
/// empty reference or a package reference without a path.
std::vector<std::string> UrdfResourceCandidates(const std::string& uri,
                                                const std::string& urdf_dir);

}  // namespace grasp::io
