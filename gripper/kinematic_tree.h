#pragma once
/// @file
/// A kinematic tree of rigid links and joints (a gripper read from a URDF): a plain model,
/// built and validated once by BuildKinematicTree, never mutated by algorithms.
///
/// Frames (URDF semantics, gripper/KINEMATICS.md): every link L has its frame; the root link's
/// frame R is the tree's reference. A joint connects a parent link P to a child link C; X_PJ
/// places the joint frame J in P, and at joint value q the child's frame is
/// X_PC = X_PJ * M(q), where M(q) rotates by q about the unit axis a_J (revolute, continuous),
/// translates by q * a_J (prismatic) or is the identity (fixed). Lengths are in meters, angles
/// in radians.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/mesh.h"

namespace grasp::gripper {

/// The joint types a gripper uses (URDF's planar and floating joints are not supported).
enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

/// "fixed", "revolute", "continuous", "prismatic" (the URDF spellings).
const char* ToString(JointType type);

/// The kinds of link geometry (URDF's box, cylinder, sphere and mesh).
enum class GeometryKind { kBox, kCylinder, kSphere, kMesh };

/// "box", "cylinder", "sphere", "mesh".
const char* ToString(GeometryKind kind);

/// One piece of a link's collision or visual geometry, in its geometry frame S.
struct LinkGeometry {
  GeometryKind kind = GeometryKind::kBox;
  /// kBox: full extents along S's x, y, z; kSphere: the radius in x; kCylinder: the radius in
  /// x and the length in y (the cylinder's axis is S's z, centred on S's origin). Meters;
  /// unused for kMesh.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  ///< geometry frame S in link frame L
  /// kMesh: the triangles in S, in meters (the file's units, its COLLADA unit and `scale`
  /// applied); one mesh is shared by every geometry that reads the same file at the same scale.
  /// Required for collision geometry; a visual mesh may be null (not loaded).
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  std::string source;  ///< kMesh: the file the mesh was read from
  /// kMesh: the per-axis scale (the URDF's `scale` attribute) already applied to `mesh`.
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

/// A rigid link: its name and geometry.
struct Link {
  std::string name;
  std::vector<LinkGeometry> collisions;  ///< collision geometry, in L
  std::vector<LinkGeometry> visuals;     ///< visual geometry, in L (for reports)
  int line = 0;  ///< line of the link's element in the source file, 0 if unknown (for messages)
  /// Set by BuildKinematicTree: the joint whose child this link is, -1 for the root.
  int parent_joint = -1;
};

/// A joint that follows another: value = multiplier * value(joint) + offset.
struct JointMimic {
  std::string joint;        ///< name of the joint followed (may itself be a mimic)
  double multiplier = 1.0;  ///< dimensionless (rad/rad, m/m, or mixed units between types)
  double offset = 0.0;      ///< rad or m, in the mimic joint's units
  int index = -1;           ///< set by BuildKinematicTree: `joint`'s index in the joints
};

/// A joint between a parent and a child link.
struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  std::string parent_link;                                 ///< name of the parent link P
  std::string child_link;                                  ///< name of the child link C
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame J in P (C at q = 0)
  /// Motion axis in J: the rotation axis (revolute, continuous) or the direction of
  /// translation (prismatic); unused for fixed joints. BuildKinematicTree normalises it.
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitX();
  /// Joint limits, rad (revolute) or m (prismatic). BuildKinematicTree sets them to -inf and
  /// +inf for a continuous joint and to 0 for a fixed one.
  double lower = 0.0;
  double upper = 0.0;
  std::optional<JointMimic> mimic;  ///< set: the joint is not actuated, it follows another
  int line = 0;     ///< line of the joint's element in the source file, 0 if unknown
  int parent = -1;  ///< set by BuildKinematicTree: index of the parent link
  int child = -1;   ///< set by BuildKinematicTree: index of the child link
};

/// A validated kinematic tree. Build it with BuildKinematicTree; the derived fields (indices,
/// orders) are only meaningful after that.
///
/// Joint vectors: `q` has one value per joint, in `joints` order (fixed joints 0, mimic joints
/// derived from the joints they follow); the actuated vector `q_a` has one value per entry of
/// `actuated` (the joints one commands: neither fixed nor mimic).
struct KinematicTree {
  std::string name;    ///< the robot's name
  std::string source;  ///< the file it was read from: the prefix of every message
  std::vector<Link> links;
  std::vector<Joint> joints;

  int root = -1;                 ///< the link that is no joint's child
  std::vector<int> joint_order;  ///< every joint once, each after the joint of its parent link
  std::vector<int> actuated;     ///< the joints of q_a: neither fixed nor mimic, joints order
  std::vector<int> mimic_order;  ///< the mimic joints, each after the joint it follows

  int num_links() const { return static_cast<int>(links.size()); }
  int num_joints() const { return static_cast<int>(joints.size()); }
  int num_actuated() const { return static_cast<int>(actuated.size()); }
};

/// Largest magnitude of a length in a tree, in m: origin translations, geometry sizes, mesh
/// vertices, prismatic limits and the bounded travel of prismatic mimics; also of revolute limits
/// (rad) and mimic offsets. Numbers beyond it are a mistake (1e20 aborted inside Embree).
constexpr double kMaxTreeLength = 1e3;
/// Largest magnitude of a mimic multiplier.
constexpr double kMaxMimicMultiplier = 1e6;
/// Most links in a tree (and so joints): a hand has tens. One bound for `gripper check`, `plan`
/// and `validate` (a 20,000-link tree planned slowly, then overflowed MuJoCo's compiler).
constexpr int kMaxTreeLinks = 256;
/// Most joints between the root and any link (a hand's finger has a few; MuJoCo's XML reader
/// refuses bodies nested about 100 deep).
constexpr int kMaxTreeDepth = 64;

/// Validates `tree` and fills its derived fields (link and joint indices, root, orders, the
/// actuated joints), normalises the joint axes and sets the limits of continuous (-inf, +inf)
/// and fixed (0, 0) joints.
/// Checks: at least one link; non-empty, unique link and joint names; each joint's parent and
/// child are links of the tree and differ; a tree (one root link, every other link the child
/// of exactly one joint and reachable from the root: no loop); finite poses with rotation
/// matrices; finite, non-zero axes for moving joints; finite limits lower <= upper for
/// revolute and prismatic joints; a mimic follows an existing, non-fixed joint other than
/// itself, with finite multiplier and offset, without a cycle of mimics, and is not fixed
/// itself; positive, finite geometry sizes; collision meshes present with triangles; the
/// magnitudes kMaxTreeLength and kMaxMimicMultiplier; at most kMaxTreeLinks links, none more than
/// kMaxTreeDepth joints from the root.
/// @throws std::invalid_argument with a one-line message "SOURCE[:LINE]: joint 'NAME': ..."
///         naming the source file (KinematicTree::source) and the element.
KinematicTree BuildKinematicTree(KinematicTree tree);

/// Index of the link called `name`, or -1.
int FindLink(const KinematicTree& tree, const std::string& name);

/// Index of the joint called `name`, or -1.
int FindJoint(const KinematicTree& tree, const std::string& name);

/// Index of the link called `name`.
/// @throws std::invalid_argument naming the source and the link when the tree has none.
int LinkIndex(const KinematicTree& tree, const std::string& name);

/// Index of the joint called `name`.
/// @throws std::invalid_argument naming the source and the joint when the tree has none.
int JointIndex(const KinematicTree& tree, const std::string& name);

/// "SOURCE:LINE" (or "SOURCE" when line is 0, "kinematic tree" when there is no source): the
/// prefix of messages about an element of `tree`.
std::string WhereInSource(const KinematicTree& tree, int line);

}  // namespace grasp::gripper
