#pragma once
/// @file
/// `grasp report`: self-contained HTML pages for a `grasp plan` document.

#include <CLI/CLI.hpp>
#include <string>

#include "apps/report.h"

namespace grasp::apps {

/// The options of `grasp report`.
struct ReportCommandOptions {
  std::string plan;  ///< a `grasp plan` JSON document
  std::string out;   ///< output directory
  bool quiet = false;
  ReportParams report;
};

/// Adds the `report` subcommand to `app`, storing values in `options`.
CLI::App* AddReportCommand(CLI::App& app, ReportCommandOptions* options);

/// Reads a `grasp plan` JSON document.
/// @throws InputError naming the file for a missing or unreadable file, malformed JSON or a
///         document that is not a JSON object.
Json ReadPlanDocument(const std::string& path);

/// Runs `grasp report`. Never throws.
/// @returns 0 on success, 2 for bad input or an unwritable output, 1 for an internal error.
int RunReport(ReportCommandOptions& options);

}  // namespace grasp::apps
