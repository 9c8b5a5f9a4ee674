#pragma once
/// @file
/// `grasp db build`: plans every object of a directory or list file into a grasp database,
/// one transaction per object, resumable, shardable, interruptible.

#include <CLI/CLI.hpp>
#include <string>

#include "apps/cli_params.h"

namespace grasp::apps {

/// The options of `grasp db build`.
struct DbBuildOptions {
  std::string meshes;                   ///< directory or list file
  std::string db;                       ///< database file
  std::string ext = "obj,stl,ply,off";  ///< extensions searched in a directory
  std::string shard;                    ///< "I/N" or "" (everything)
  bool resume = true;                   ///< skip objects already complete for this config
  bool retry_failed = false;            ///< with resume: plan failed objects again
  bool require_closed = false;          ///< open meshes fail instead of being planned
  int jobs = 1;                         ///< objects planned at once
  bool quiet = false;
  std::string config;  ///< planning config YAML ("" = none)
  CliParams plan;      ///< io::PlanSetup's fields
};

/// Adds `build` to the `db` command.
CLI::App* AddDbBuildCommand(CLI::App* db, DbBuildOptions* options);

/// Runs `grasp db build`. Never throws.
/// @returns 0 when every object of the shard is complete (failed objects included), 2 for bad
///          input, 1 for an internal error, 128 + the signal number after an interrupt.
int RunDbBuild(DbBuildOptions& options);

}  // namespace grasp::apps
