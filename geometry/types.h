#pragma once
/// @file
/// Plain Eigen aliases shared by every module.

#include <Eigen/Core>

namespace grasp {

/// N x 3 points (one per row), row-major so that a row is a contiguous xyz triple.
using Points3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// N x 3 vertex indices of triangles (one per row), counter-clockwise seen from outside.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;
/// N x 6 wrenches [force; torque] (one per row).
using Wrenches = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
/// 6-D wrench [force; torque].
using Vector6d = Eigen::Matrix<double, 6, 1>;

}  // namespace grasp
