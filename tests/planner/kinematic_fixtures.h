#pragma once
/// @file
/// Small kinematic trees built in code, and pose helpers written from the URDF conventions
/// (independent of the library's forward kinematics), shared by the kinematics tests.

#include <cmath>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "planner/kinematic_tree.h"

namespace grasp::testing {

/// URDF's <origin xyz rpy>: translation, then R = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Isometry3d Origin(const Eigen::Vector3d& xyz,
                                const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = xyz;
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return X;
}

/// A rotation by `angle` about the unit `axis`, written out (Rodrigues' formula).
inline Eigen::Isometry3d Rotation(const Eigen::Vector3d& axis, double angle) {
  Eigen::Matrix3d K;
  K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Matrix3d::Identity() + std::sin(angle) * K + (1 - std::cos(angle)) * K * K;
  return X;
}

/// A translation.
inline Eigen::Isometry3d Translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

/// A link with no geometry.
inline planner::Link MakeLink(const std::string& name) {
  planner::Link link;
  link.name = name;
  return link;
}

/// A joint from `parent` to `child`.
inline planner::Joint MakeJoint(const std::string& name, planner::JointType type,
                                const std::string& parent, const std::string& child,
                                const Eigen::Isometry3d& X_PJ = Eigen::Isometry3d::Identity(),
                                const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(),
                                double lower = -1.0, double upper = 1.0) {
  planner::Joint joint;
  joint.name = name;
  joint.type = type;
  joint.parent_link = parent;
  joint.child_link = child;
  joint.X_PJ = X_PJ;
  joint.axis_J = axis;
  joint.lower = lower;
  joint.upper = upper;
  return joint;
}

/// A mimic of `joint`.
inline planner::JointMimic Mimic(const std::string& joint, double multiplier, double offset) {
  planner::JointMimic mimic;
  mimic.joint = joint;
  mimic.multiplier = multiplier;
  mimic.offset = offset;
  return mimic;
}

/// A box of `size` at pose X_LS.
inline planner::LinkGeometry BoxGeometry(const Eigen::Vector3d& size,
                                         const Eigen::Isometry3d& X_LS) {
  planner::LinkGeometry geometry;
  geometry.kind = planner::GeometryKind::kBox;
  geometry.size = size;
  geometry.X_LS = X_LS;
  return geometry;
}

/// A planar arm of three links (base, upper, lower, tip): a revolute shoulder about z at the
/// base, a prismatic slide along x on the upper link (0.3 m out), and a fixed tip 0.2 m along
/// the slide, declared in a shuffled order so that the tree must sort them.
inline planner::KinematicTree PlanarArm() {
  using planner::JointType;
  planner::KinematicTree tree;
  tree.name = "arm";
  tree.source = "arm.urdf";
  tree.links = {MakeLink("tip"), MakeLink("lower"), MakeLink("base"), MakeLink("upper")};
  tree.joints = {
      MakeJoint("tip_joint", JointType::kFixed, "lower", "tip",
                Translation(Eigen::Vector3d(0.2, 0.0, 0.0))),
      MakeJoint("slide", JointType::kPrismatic, "upper", "lower",
                Translation(Eigen::Vector3d(0.3, 0.0, 0.0)), Eigen::Vector3d(2.0, 0.0, 0.0), 0.0,
                0.1),
      MakeJoint("shoulder", JointType::kRevolute, "base", "upper",
                Translation(Eigen::Vector3d(0.0, 0.0, 0.1)), Eigen::Vector3d::UnitZ(), -2.0, 2.0),
  };
  return tree;
}

}  // namespace grasp::testing
