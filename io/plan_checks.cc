#include "io/plan_checks.h"

#include <cmath>
#include <sstream>

#include "common/format.h"
#include "gripper/kinematic_gripper.h"
#include "gripper/kinematic_tree.h"
#include "io/input_error.h"

namespace grasp::io {
namespace {

/// "a b c d" of a matrix row, for messages.
std::string Row(const Eigen::Matrix4d& X, int i) {
  std::string text;
  for (int j = 0; j < 4; ++j) text += (j ? " " : "") + FormatNumber(X(i, j));
  return text;
}

/// Checks a joint vector's actuated joints against the tree's limits.
void CheckJoints(const gripper::KinematicTree& tree, const Eigen::VectorXd& q,
                 const std::string& field, const std::string& where) {
  if (q.size() == 0) return;
  if (q.size() != tree.num_joints()) {
    throw InputError(where + ": " + field + ": " + std::to_string(q.size()) + " joint values for " +
                     std::to_string(tree.num_joints()) + " joints");
  }
  for (int j = 0; j < tree.num_joints(); ++j) {
    const gripper::Joint& joint = tree.joints[j];
    // mimics follow their joints whatever their own URDF limits say (the Robotiq's inner
    // fingers turn by -q of finger_joint against [0, 0.8757])
    if (joint.type == gripper::JointType::kFixed || joint.mimic) continue;
    const bool inside = std::isfinite(q(j)) && q(j) >= joint.lower - kPlanJointTolerance &&
                        q(j) <= joint.upper + kPlanJointTolerance;
    if (!inside) {
      const char* unit = joint.type == gripper::JointType::kPrismatic ? " m" : " rad";
      throw InputError(where + ": " + field + "." + joint.name + ": " + FormatNumber(q(j)) + unit +
                       " is outside the joint's limits [" + FormatNumber(joint.lower) + ", " +
                       FormatNumber(joint.upper) + "]");
    }
  }
}

}  // namespace

void CheckRigidPose(const Eigen::Isometry3d& X, const std::string& where) {
  const Eigen::Matrix4d M = X.matrix();
  const std::string fail = where + ": not a rigid motion: ";
  if (!M.allFinite()) throw InputError(fail + "it has a value that is not finite");
  if (M(3, 0) != 0.0 || M(3, 1) != 0.0 || M(3, 2) != 0.0 || M(3, 3) != 1.0) {
    throw InputError(fail + "its bottom row is " + Row(M, 3) + ", not 0 0 0 1");
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double determinant = R.determinant();
  if (determinant < 0.0) {
    throw InputError(fail + "its rotation part mirrors (determinant " + FormatNumber(determinant) +
                     ")");
  }
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error > kPlanRotationTolerance || std::abs(determinant - 1.0) > kPlanRotationTolerance) {
    throw InputError(fail + "its rotation part is scaled or skewed (|R^T R - I| = " +
                     FormatNumber(error) + ", determinant " + FormatNumber(determinant) + ")");
  }
}

void CheckPlannedGrasp(const planner::PlannedGrasp& grasp, const gripper::Gripper& gripper,
                       const std::string& where) {
  const planner::GraspCandidate& c = grasp.candidate;
  CheckRigidPose(c.X_OG, where + ": pose");
  if (gripper.kinematic) {
    CheckRigidPose(c.X_OGPregrasp, where + ": pregrasp_pose");
    CheckJoints(gripper.kinematic->tree(), c.q, "joints", where);
    CheckJoints(gripper.kinematic->tree(), c.q_open, "open_joints", where);
  }
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"min_radius", grasp.metrics.min_radius},
        {"min_radius_exact", grasp.metrics.min_radius_exact}}) {
    if (!(value >= 0.0)) {
      throw InputError(where + ": metrics." + name + ": " + FormatNumber(value) +
                       " is not a radius (>= 0, inf when unbounded)");
    }
  }
}

void CheckPlanObject(const Json& recorded, const LoadedObject& object, const std::string& where) {
  if (!recorded.is_object()) return;
  if (const auto units = recorded.find("units"); units != recorded.end()) {
    bool known = false;
    std::string names;
    for (const LengthUnit unit : AllValues(LengthUnit{})) {
      known = known || (units->is_string() && units->get<std::string>() == ToString(unit));
      names += (names.empty() ? "" : ", ") + std::string(ToString(unit));
    }
    if (!known) {
      throw InputError(where + ": object.mesh.units: " + units->dump() + " is not a unit (" +
                       names + ")");
    }
    if (units->get<std::string>() != ToString(object.units)) {
      throw InputError(where + ": object.mesh.units '" + units->get<std::string>() +
                       "' is not the plan's units '" + ToString(object.units) + "'");
    }
  }
  const geometry::TriangleMesh& mesh = object.model.mesh;
  for (const auto& [key, count] : {std::pair<const char*, long>{"vertices", mesh.num_vertices()},
                                   {"triangles", mesh.num_triangles()}}) {
    const auto value = recorded.find(key);
    if (value == recorded.end()) continue;
    if (!value->is_number_integer() || value->get<long>() != count) {
      throw InputError(where + ": the mesh '" + object.path + "' has " + std::to_string(count) +
                       " " + key + ", the plan recorded " + value->dump() +
                       " (the file changed, or is another object's): plan it again");
    }
  }
}

}  // namespace grasp::io
