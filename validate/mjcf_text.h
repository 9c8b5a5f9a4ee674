#pragma once
/// @file
/// Numbers, vectors and rotations as MJCF attribute text (internal to validate/).

#include <cstdio>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace grasp::validate {

/// A number with every bit kept.
inline std::string Num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

inline std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

/// MuJoCo's quaternion order: w x y z.
inline std::string Quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

}  // namespace grasp::validate
