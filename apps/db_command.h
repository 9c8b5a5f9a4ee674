#pragma once
/// @file
/// `grasp db merge`, `query`, `export` and `stats`: combining and reading grasp databases
/// (`grasp db build` is apps/db_build_command.h).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace grasp::apps {

/// The options of the reading subcommands (each uses the fields it declares).
struct DbReadOptions {
  std::string db;
  std::string object;    ///< "" = every object
  std::int64_t run = 0;  ///< 0 = every run
  int top = 0;           ///< 0 = every grasp
  std::optional<double> min_score;
  std::string status;  ///< query: done, failed or all ("" = done, all with an object)
  std::string format = "json";
  std::string out;  ///< query: FILE ("" = stdout); export: DIR
};

/// The options of `grasp db merge`.
struct DbMergeOptions {
  std::string out;
  std::vector<std::string> inputs;
  bool quiet = false;
};

/// The options of merge, query, export and stats.
struct DbOptions {
  DbMergeOptions merge;
  DbReadOptions query;
  DbReadOptions export_;
  DbReadOptions stats;
  CLI::App* merge_command = nullptr;
  CLI::App* query_command = nullptr;
  CLI::App* export_command = nullptr;
  CLI::App* stats_command = nullptr;
};

/// Adds merge, query, export and stats to the `db` command.
void AddDbCommands(CLI::App* db, DbOptions* options);

/// Runs the parsed subcommand. Never throws.
/// @returns its exit code (0 success, 2 bad input, 1 internal error), or -1 when none of them
///          was parsed.
int RunDb(DbOptions& options);

}  // namespace grasp::apps
