#pragma once
/// @file
/// The results of `grasp bench` and their text forms: the table, CSV and JSON.

#include <string>
#include <vector>

#include "bench/stats.h"
#include "io/json.h"
#include "io/mesh_list.h"

namespace grasp::bench {

using io::Json;
using io::MeshEntry;

/// One planning config of a bench.
struct BenchConfigInfo {
  std::string name;  ///< the file's stem
  std::string file;  ///< the config file
  Json params;       ///< the params block of the resolved config (io::PlanParamsToJson)
  int threads_used = 1;
};

/// The runs of one config on one object.
struct BenchEntry {
  int config = 0;  ///< index into BenchReport::configs
  int object = 0;  ///< index into BenchReport::objects
  bool ok = false;
  std::string error;           ///< why the object failed (load or planning), when !ok
  std::vector<RunStats> runs;  ///< one per repeat (seed, seed + 1, ...)
};

/// Everything a bench produced.
struct BenchReport {
  std::vector<BenchConfigInfo> configs;
  std::vector<MeshEntry> objects;
  std::vector<BenchEntry> entries;  ///< config-major: config 0 on every object, then config 1 ...
  int repeats = 1;
  Json machine;  ///< cpu_model, cores, threads_used
  std::string command_line;
  std::string objects_source;
};

/// Per statistic of BenchStatistics(): the summary over an entry's runs.
std::vector<Summary> SummarizeEntry(const BenchEntry& entry);

/// True when some run of the entry evaluated a candidate (one got past the collision checks).
bool Evaluated(const BenchEntry& entry);

/// Per statistic: the summary over the objects (of the per-object means) of one config's
/// successful entries; the speeds (candidates and evaluations per second) leave out the
/// entries that evaluated nothing (they measure only how fast the sampler misses).
std::vector<Summary> AggregateConfig(const BenchReport& report, int config);

/// The table for stdout: one row per config and object, then an "(all objects)" row per
/// config; aligned columns, units in the headers; "-" for undefined values.
std::string BenchTable(const BenchReport& report);

/// The CSV header line of BenchToCsv (no newline).
std::string BenchCsvHeader();

/// A header line, then one row per config and object and one aggregate row per config.
std::string BenchToCsv(const BenchReport& report);

/// The JSON document (README.md, "grasp bench").
Json BenchToJson(const BenchReport& report, const std::string& version);

}  // namespace grasp::bench
