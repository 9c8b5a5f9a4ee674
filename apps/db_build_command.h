#pragma once
/// @file
/// `grasp db build`: plans every object of a directory or list file into a grasp database
/// (batch::BuildDatabase), one transaction per object, resumable, shardable, interruptible.

#include <CLI/CLI.hpp>
#include <string>

#include "apps/cli_params.h"

namespace grasp::apps {

/// The options of `grasp db build`.
struct DbBuildOptions {
  std::string meshes;  ///< directory or list file
  std::string scenes;  ///< directory or list file of scene files (instead of meshes)
  std::string db;      ///< database file
  bool quiet = false;
  std::string config;  ///< planning config YAML ("" = none)
  CliParams build;     ///< batch::BuildParams's fields
  CliParams plan;      ///< io::PlanSetup's fields
};

/// Adds `build` to the `db` command.
CLI::App* AddDbBuildCommand(CLI::App* db, DbBuildOptions* options);

/// Runs `grasp db build`: maps the options to batch::BuildDatabase, prints its progress and
/// summary, and turns SIGINT and SIGTERM into its cancel flag. Never throws.
/// @returns 0 when every object of the shard is complete (failed objects included), 2 for bad
///          input, 1 for an internal error, 128 + the signal number after an interrupt.
int RunDbBuild(DbBuildOptions& options);

}  // namespace grasp::apps
