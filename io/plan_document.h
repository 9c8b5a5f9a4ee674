#pragma once
/// @file
/// The `grasp plan` document (README.md lists every field), written from the planner's
/// result and read back into it.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "gripper/gripper.h"
#include "io/document_reader.h"
#include "io/json.h"
#include "io/plan_config.h"
#include "planner/plan.h"
#include "planner/pose_grasps.h"

namespace grasp::io {

/// The rotation of X_OG as a unit quaternion (w, x, y, z) with w >= 0.
Eigen::Vector4d QuaternionWxyz(const Eigen::Isometry3d& X_OG);

/// One kept grasp: rank, score, metrics (the `grasp eval` field names), pose (matrix: X_OG as
/// 4 rows of 4; position; quaternion_wxyz with w >= 0), width, opening, approach (z_G in O),
/// draw, fingertips (hands, in G) and contacts (position, inward normal, tangent) in the form
/// `grasp eval --contacts` reads. For a URDF gripper (`gripper` given, with a kinematic model,
/// and a grasp of it) also joints and open_joints (every non-fixed joint's value by URDF name),
/// root_pose (X_O of the root link, 4 rows), pregrasp_pose (X_OG at the standoff) and each
/// contact's link.
Json PlannedGraspToJson(const planner::PlannedGrasp& grasp,
                        const gripper::Gripper* gripper = nullptr);

/// A pose read from 4 rows of 4 numbers (not checked for rigidity: CheckRigidPose).
/// @throws InputError naming the field when it is not 4 rows of 4 numbers.
Eigen::Isometry3d MatrixFromRows(const DocumentNode& matrix);

/// The `stats` block: counters, rejections by reason, wall and CPU seconds.
Json PlanStatsToJson(const planner::PlanStats& stats);

/// What a plan document says besides the plan itself.
struct PlanDocumentInput {
  std::string version;                        ///< program version
  std::string object_name;                    ///< object.name
  Json mesh;                                  ///< object.mesh (MeshToJson)
  std::string gripper_source;                 ///< the gripper as given (gripper.source)
  const gripper::Gripper* gripper = nullptr;  ///< the loaded gripper
  Json params;                                ///< the params block (PlanParamsToJson)
};

/// The document: grasp_version, object {name, mesh}, gripper {name, type, source, max_span,
/// grip_force, yaml}, params, stats and grasps.
Json PlanDocument(const PlanDocumentInput& input, const planner::PlanResult& plan);

/// Where the poses of a pose document came from (`grasp eval --poses`).
struct PoseSource {
  std::string path;         ///< the poses file
  std::string format;       ///< io::PoseFile::format
  std::string frame;        ///< "grasp" or "acronym"
  double tcp_offset = 0.0;  ///< m, H behind G along z_G (acronym frame)
};

/// A plan document of given poses: the blocks of PlanDocument, then `source` {poses, format,
/// frame, tcp_offset}; `grasps`: the poses that closed onto the object without collision, in
/// the file's order, rank = the pose's index, each with `status` ("ok", "not_force_closure",
/// "offset_not_resistible" or "evaluation_failed"); `rejected_poses`: the others, each
/// {rank, status (the rejection: "pad_inside", "too_few_contacts", "table",
/// "collision_grasp", "collision_approach"), pose}.
Json PoseDocument(const PlanDocumentInput& input, const PoseSource& source,
                  const planner::PoseResult& poses);

/// Reads a plan document file.
/// @throws InputError naming the file for a missing or unreadable file, malformed JSON or a
///         document that is not a JSON object.
Json ReadPlanDocument(const std::string& path);

/// A grasp of a document read back: rank, score, pose, width, opening, draw, contacts,
/// fingertips and metrics (MetricsFromJson; absent metrics stay EvalResult's defaults); with a
/// URDF `gripper`, its joints (by name), pre-grasp pose and contact links when present.
/// `fallback_rank` is used when the grasp has no rank.
/// @throws InputError naming the field for a missing pose or contacts, a malformed value, or a
///         joint or link the gripper lacks.
planner::PlannedGrasp PlannedGraspFromJson(const DocumentNode& grasp, int fallback_rank,
                                           const gripper::Gripper* gripper = nullptr);

}  // namespace grasp::io
