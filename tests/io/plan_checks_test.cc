#include "io/plan_checks.h"

#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "io/io_test_common.h"
#include "test_common.h"

namespace grasp::io {
namespace {

using Catch::Matchers::Contains;
using testing::InputErrorOf;

/// A rigid motion: a turn about a skew axis and a translation.
Eigen::Isometry3d Turned() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  return X;
}

TEST_CASE("CheckRigidPose: rotations pass, scaled, skewed, mirrored and projective ones do not",
          "[io][hostile]") {
  CheckRigidPose(Eigen::Isometry3d::Identity(), "p");
  CheckRigidPose(Turned(), "p");
  // 17-digit round-off passes
  Eigen::Isometry3d rounded = Turned();
  rounded.matrix()(0, 1) += 1e-12;
  CheckRigidPose(rounded, "p");

  Eigen::Isometry3d scaled = Turned();
  scaled.linear() *= 1.01;
  CHECK_THAT(InputErrorOf([&] { CheckRigidPose(scaled, "g: pose"); }),
             Contains("g: pose: not a rigid motion: its rotation part is scaled or skewed"));
  Eigen::Isometry3d skewed = Turned();
  skewed.matrix()(0, 1) += 1e-3;
  CHECK_THAT(InputErrorOf([&] { CheckRigidPose(skewed, "p"); }), Contains("scaled or skewed"));
  Eigen::Isometry3d mirrored = Turned();
  mirrored.matrix().row(2) *= -1.0;
  CHECK_THAT(InputErrorOf([&] { CheckRigidPose(mirrored, "p"); }),
             Contains("its rotation part mirrors (determinant -1"));
  Eigen::Isometry3d projective = Turned();
  projective.matrix()(3, 2) = 0.25;
  CHECK(InputErrorOf([&] { CheckRigidPose(projective, "p"); }) ==
        "p: not a rigid motion: its bottom row is 0 0 0.25 1, not 0 0 0 1");
  Eigen::Isometry3d zero;
  zero.matrix().setZero();
  CHECK_THAT(InputErrorOf([&] { CheckRigidPose(zero, "p"); }), Contains("0 0 0 0, not 0 0 0 1"));
  Eigen::Isometry3d nan = Turned();
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(InputErrorOf([&] { CheckRigidPose(nan, "p"); }), Contains("not finite"));
}

}  // namespace
}  // namespace grasp::io
