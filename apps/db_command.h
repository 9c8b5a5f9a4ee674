#pragma once
/// @file
/// `grasp db`: build (apps/db_build.h), merge, query, export and stats of grasp databases.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/db_build.h"
#include "apps/json_io.h"
#include "database/grasp_database.h"

namespace grasp::apps {

/// The options of the reading subcommands (each uses the fields it declares).
struct DbReadOptions {
  std::string db;
  std::string object;    ///< "" = every object
  std::int64_t run = 0;  ///< 0 = every run
  int top = 0;           ///< 0 = every grasp
  std::optional<double> min_score;
  std::string format = "json";
  std::string out;  ///< query: FILE ("" = stdout); export: DIR
};

/// The options of `grasp db merge`.
struct DbMergeOptions {
  std::string out;
  std::vector<std::string> inputs;
  bool quiet = false;
};

/// Every `grasp db` subcommand's options.
struct DbOptions {
  DbBuildOptions build;
  DbMergeOptions merge;
  DbReadOptions query;
  DbReadOptions export_;
  DbReadOptions stats;
  CLI::App* build_command = nullptr;
  CLI::App* merge_command = nullptr;
  CLI::App* query_command = nullptr;
  CLI::App* export_command = nullptr;
  CLI::App* stats_command = nullptr;
};

/// Adds `db` and its subcommands to `app`.
CLI::App* AddDbCommand(CLI::App& app, DbOptions* options);

/// Runs the parsed `db` subcommand. Never throws.
/// @returns the subcommand's exit code (0 success, 2 bad input, 1 internal error).
int RunDb(DbOptions& options);

/// A stored result as a `grasp plan` document (its grasps as selected by the filter).
/// @throws InputError if the stored JSON is malformed.
Json PlanDocumentOf(const database::StoredResult& stored);

/// The completed results of a database that pass the filter.
/// @throws InputError naming the file if it is not a readable grasp database.
std::vector<database::StoredResult> ReadStoredResults(const std::string& db_path,
                                                      const database::ResultFilter& filter);

/// Copies every run, object and result of the databases `inputs` into a new database `out`
/// (written to a temporary and renamed when complete). A result present in several inputs
/// (same config hash, object name and content hash) is taken from the first.
/// @returns the number of results copied.
/// @throws InputError if `out` exists or an input is not a grasp database.
int MergeDatabases(const std::string& out, const std::vector<std::string>& inputs);

}  // namespace grasp::apps
