#pragma once
/// @file
/// A plan as JSON (the `grasp plan` document) and as CSV.

#include <string>

#include "apps/json_io.h"
#include "apps/plan_options.h"
#include "database/grasp_database.h"
#include "planner/plan.h"

namespace grasp::apps {

/// One kept grasp: rank, score, metrics (the `grasp eval` field names), pose (matrix: X_OG as
/// 4 rows of 4; position; quaternion_wxyz with w >= 0), width, approach (z_G in O), draw and
/// contacts (position, inward normal, tangent) in the form `grasp eval --contacts` reads.
Json PlannedGraspToJson(const planner::PlannedGrasp& grasp);

/// The `stats` block: counters, rejections by reason, wall and CPU seconds.
Json PlanStatsToJson(const planner::PlanStats& stats);

/// The CSV header line of PlanToCsv (no newline).
std::string PlanCsvHeader();

/// A grasp as the database stores it: its scalars and its JSON (PlannedGraspToJson).
database::GraspRecord GraspRecordOf(const planner::PlannedGrasp& grasp);

/// One CSV line (no newline) with the columns of PlanCsvHeader.
std::string GraspCsvRow(const database::GraspRecord& grasp);

/// One CSV row per grasp (with the header line first): the scalars of PlannedGraspToJson.
std::string PlanToCsv(const planner::PlanResult& plan);

/// What a plan document says besides the plan itself.
struct PlanDocumentInput {
  std::string version;                     ///< program version
  std::string object_name;                 ///< object.name
  Json mesh;                               ///< object.mesh (MeshToJson)
  const PlanOptions* options = nullptr;    ///< the gripper as given (gripper.source)
  const PlanSettings* settings = nullptr;  ///< the resolved gripper
  Json params;                             ///< the params block
};

/// The `grasp plan` document: grasp_version, object {name, mesh}, gripper {name, type,
/// source, max_span, yaml}, params, stats and grasps (README.md lists every field).
Json PlanDocument(const PlanDocumentInput& input, const planner::PlanResult& plan);

}  // namespace grasp::apps
