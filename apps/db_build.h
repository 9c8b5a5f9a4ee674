#pragma once
/// @file
/// `grasp db build`: plans every object of a directory or list file into a grasp database,
/// one transaction per object, resumable, shardable, interruptible.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <string>

#include "apps/json_io.h"
#include "apps/plan_options.h"

namespace grasp::apps {

/// The options of `grasp db build`.
struct DbBuildOptions {
  std::string meshes;                   ///< directory or list file
  std::string db;                       ///< database file
  std::string ext = "obj,stl,ply,off";  ///< extensions searched in a directory
  std::string shard;                    ///< "I/N" or "" (everything)
  bool resume = true;                   ///< skip objects already complete for this config
  bool retry_failed = false;            ///< with resume: plan failed objects again
  int jobs = 1;                         ///< objects planned at once
  bool quiet = false;
  PlanOptions plan;
  std::map<std::string, CLI::Option*> by_key;  ///< for the config file
};

/// A shard: this process plans the objects whose content hash is `index` modulo `count`.
struct Shard {
  int index = 0;
  int count = 1;
};

/// Parses "I/N" with 0 <= I < N.
/// @throws InputError naming --shard.
Shard ParseShard(const std::string& text);

/// True when the object with this content hash (64 hex digits) belongs to `shard`.
bool InShard(const std::string& content_hash, const Shard& shard);

/// The run's config: every parameter that changes the grasps (PlanParamsToJson without the
/// thread count, config path, mesh and output) and the gripper YAML.
Json RunConfigJson(const PlanOptions& options, const PlanSettings& settings);

/// Adds `db build` to the `db` command.
CLI::App* AddDbBuildCommand(CLI::App* db, DbBuildOptions* options);

/// Runs `grasp db build`. Never throws.
/// @returns 0 when every object of the shard is complete (failed objects included), 2 for bad
///          input, 1 for an internal error, 128 + the signal number after an interrupt.
int RunDbBuild(DbBuildOptions& options);

}  // namespace grasp::apps
