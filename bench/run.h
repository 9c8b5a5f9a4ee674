#pragma once
/// @file
/// Running planning configs over a set of objects: what `grasp bench` measures.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bench/report.h"
#include "io/mesh_list.h"
#include "io/plan_config.h"
#include "planner/pose_grasps.h"

namespace grasp::bench {

/// A planning config of a bench, resolved as `grasp plan --config FILE` resolves it.
struct BenchConfig {
  BenchConfigInfo info;
  io::LengthUnit units = io::LengthUnit::kAuto;  ///< the meshes' unit, as the config says
  io::PlanSettings settings;
  /// Not empty: the grasps are not sampled but another planner's, read per object from
  /// poses_dir/NAME.json, NAME.h5 or NAME.npy (io/pose_file.h) and scored with `settings`
  /// (planner::EvaluatePoses); the kept grasps are the `top` best-scoring poses.
  std::string poses_dir;
};

/// A bench entry of another planner's grasps: the poses files in `dir`, scored with the
/// settings of `base` (its gripper and parameters). Named after the folder.
/// @throws io::InputError if `dir` is not a directory.
BenchConfig PosesBenchConfig(const std::string& dir, const BenchConfig& base);

/// The statistics of scored poses, as of a plan run: the poses that scored, by score, at most
/// params.top of them, are the kept grasps; the speeds are the scoring's.
RunStats PoseRunStats(const planner::PoseResult& result, const planner::PlanParams& params);

/// Reads and resolves the planning config `path`; `overrides` are option texts by key (e.g.
/// {"threads": "2"}) applied after the file, as the command line would be.
/// @throws io::InputError naming the file (and the key) for a config that does not read or
///         resolve.
BenchConfig LoadBenchConfig(const std::string& path,
                            const std::map<std::string, std::string>& overrides);

/// Called before each run with (config, object, repeat) indices, for progress output.
using BenchProgress = std::function<void(int config, int object, int repeat)>;

/// Runs every config on every object `repeats` times with seeds seed, seed + 1, ..., loading
/// each object once per length unit the configs give. An object that does not load, or a config
/// that fails on an object, is recorded as a failed entry with its error and a warning; the others
/// go on. Fills the machine block (CPU model, cores, threads used).
BenchReport RunBench(const std::vector<BenchConfig>& configs,
                     const std::vector<io::MeshEntry>& objects, int repeats,
                     const BenchProgress& progress, std::vector<std::string>* warnings);

}  // namespace grasp::bench
