#pragma once
/// @file
/// Plans as CSV: one row per grasp with its scores (database::GraspScores, the first
/// kCsvScores), pose, approach and draw.

#include <string>
#include <vector>

#include "database/grasp_database.h"
#include "planner/plan.h"

namespace grasp::io {

/// The header line of a plan CSV (no newline).
std::string PlanCsvHeader();

/// One CSV line (no newline) with the columns of PlanCsvHeader.
std::string GraspCsvRow(const database::GraspRecord& grasp);

/// The header line, then one row per grasp.
std::string PlanToCsv(const planner::PlanResult& plan);

/// The grasps of the results: the header (with "object,run," first when `with_object`), then a
/// row per grasp of the done results. With `with_outcome`, two columns "outcome,reason" end
/// every row, and a failed result is one row of its own (the grasp columns empty).
std::string ResultsCsv(const std::vector<database::StoredResult>& results, bool with_object,
                       bool with_outcome = false);

}  // namespace grasp::io
