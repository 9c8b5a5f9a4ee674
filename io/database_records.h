#pragma once
/// @file
/// Plans as the grasp database stores them, and stored results as plan documents.

#include <string>
#include <vector>

#include "database/grasp_database.h"
#include "io/json.h"
#include "planner/plan.h"

namespace grasp::io {

/// A grasp as the database stores it: its pose, scores (ScoresOf) and its JSON
/// (PlannedGraspToJson).
/// With a URDF `gripper`, the JSON holds its joints (PlannedGraspToJson).
database::GraspRecord GraspRecordOf(const planner::PlannedGrasp& grasp,
                                    const planner::Gripper* gripper = nullptr);

/// A stored result as a `grasp plan` document (its grasps as selected by the filter).
/// @throws InputError if the stored JSON is malformed.
Json PlanDocumentOf(const database::StoredResult& stored);

/// A failed object's entry in `grasp db query`: {"object": {"name", "path", "content_hash"},
/// "run", "status": "failed", "reason", "seconds"}.
Json FailureOf(const database::StoredResult& stored);

/// Opens an existing database and reads its completed results that pass `filter`.
/// @throws database::DatabaseError naming the file if it is not a readable grasp database.
std::vector<database::StoredResult> ReadCompletedResults(const std::string& path,
                                                         database::ResultFilter filter);

}  // namespace grasp::io
