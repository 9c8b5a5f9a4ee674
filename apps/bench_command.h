#pragma once
/// @file
/// `grasp bench`: runs planning configs on a set of objects and reports speed, rates, scores
/// under every metric, diversity and rank agreement.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace grasp::apps {

/// The options of `grasp bench`.
struct BenchOptions {
  std::string objects;               ///< directory or list file
  std::vector<std::string> configs;  ///< planning config files (at least one)
  std::vector<std::string> poses;    ///< folders of another planner's poses files, per object
  int repeats = 1;                   ///< runs per config and object, seeds seed, seed + 1, ...
  std::string ext = "obj,stl,ply,off";
  std::string json;  ///< output files ("" = none)
  std::string csv;
  std::string html;
  std::string threads;  ///< every config's threads, when given (text of the option)
  std::string seed;     ///< every config's seed, when given
  CLI::Option* threads_option = nullptr;
  CLI::Option* seed_option = nullptr;
  bool quiet = false;
  std::string command_line;  ///< as typed, for the JSON and HTML (set by main)
};

/// Adds the `bench` subcommand to `app`, storing values in `options`.
CLI::App* AddBenchCommand(CLI::App& app, BenchOptions* options);

/// Runs `grasp bench`. Never throws.
/// @returns 0 on success (also when some objects failed to load: they are reported), 2 for
///          bad input (options, a config file, the object source) or an unwritable output,
///          1 for an internal error.
int RunBench(BenchOptions& options);

}  // namespace grasp::apps
