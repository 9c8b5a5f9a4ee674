#include "apps/bench_command.h"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include "apps/command_runner.h"
#include "bench/html.h"
#include "bench/report.h"
#include "bench/run.h"
#include "io/input_error.h"
#include "io/mesh_list.h"
#include "io/staged_outputs.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace grasp::apps {
namespace {

constexpr const char* kCommand = "grasp bench";

/// "grasp bench: config 1/2 antipodal, object 3/4 can, run 1/1" on one refreshed line.
void PrintProgress(int config, int configs, const std::string& config_name, int object, int objects,
                   const std::string& object_name, int run, int runs) {
  std::cerr << "\r\033[K" << kCommand << ": config " << config + 1 << "/" << configs << " "
            << config_name << ", object " << object + 1 << "/" << objects << " " << object_name
            << ", run " << run + 1 << "/" << runs << std::flush;
}

void Run(BenchOptions& o, std::vector<std::string>* warnings) {
  // options, configs, objects and outputs before any planning
  if (o.repeats < 1) {
    throw io::InputError("--repeats " + std::to_string(o.repeats) + ": must be >= 1");
  }
  const std::vector<std::string> extensions = io::ParseExtensions(o.ext, "--ext");
  const std::pair<const std::string*, const char*> outputs[] = {
      {&o.json, "--json"}, {&o.csv, "--csv"}, {&o.html, "--html"}};
  std::vector<std::pair<std::string, std::string>> inputs = {{o.objects, "--objects"}};
  for (const std::string& config : o.configs) inputs.push_back({config, "--config"});
  for (const auto& [path, option] : outputs) {
    if (path->empty()) continue;
    io::CheckOutputPath(*path, option);
    io::CheckNotAnInput(*path, option, inputs);
  }
  std::map<std::string, std::string> overrides;
  if (o.threads_option->count() > 0) overrides["threads"] = o.threads;
  if (o.seed_option->count() > 0) overrides["seed"] = o.seed;
  std::vector<bench::BenchConfig> configs;
  for (const std::string& path : o.configs) {
    configs.push_back(bench::LoadBenchConfig(path, overrides));
    for (std::size_t i = 0; i + 1 < configs.size(); ++i) {
      if (configs[i].info.name == configs.back().info.name) {
        throw io::InputError("config '" + path + "': another config is also named '" +
                             configs.back().info.name + "' (" + configs[i].info.file +
                             "); config names are file stems");
      }
    }
  }
  for (const std::string& dir : o.poses) {
    configs.push_back(bench::PosesBenchConfig(dir, configs.front()));
    for (std::size_t i = 0; i + 1 < configs.size(); ++i) {
      if (configs[i].info.name == configs.back().info.name) {
        throw io::InputError("--poses '" + dir + "': another entry is also named '" +
                             configs.back().info.name + "' (" + configs[i].info.file +
                             "); names are file stems and folder names");
      }
    }
  }
  const std::vector<io::MeshEntry> objects = io::ListMeshes(o.objects, extensions, "--objects");

  // every config on every object
  const bool tty = !o.quiet && isatty(STDERR_FILENO);
  bench::BenchProgress progress;
  if (tty) {
    progress = [&](int config, int object, int run) {
      PrintProgress(config, static_cast<int>(configs.size()), configs[config].info.name, object,
                    static_cast<int>(objects.size()), objects[object].name, run, o.repeats);
    };
  }
  bench::BenchReport report = bench::RunBench(configs, objects, o.repeats, progress, warnings);
  if (tty) std::cerr << "\r\033[K" << std::flush;
  report.command_line = o.command_line;
  report.objects_source = o.objects;

  // outputs together, after every run succeeded
  io::StagedOutputs staged;
  if (!o.json.empty())
    staged.Stage(o.json, io::DumpJson(bench::BenchToJson(report, GRASP_VERSION)));
  if (!o.csv.empty()) staged.Stage(o.csv, bench::BenchToCsv(report));
  if (!o.html.empty()) staged.Stage(o.html, bench::BenchToHtml(report, GRASP_VERSION));
  const std::vector<std::string> targets = staged.Targets();
  staged.Commit();
  std::cout << bench::BenchTable(report);
  if (!o.quiet) {
    for (const std::string& target : targets) std::cout << "wrote " << target << "\n";
  }
  std::cout << std::flush;
}

}  // namespace

CLI::App* AddBenchCommand(CLI::App& app, BenchOptions* o) {
  CLI::App* bench = app.add_subcommand(
      "bench",
      "Run planning configs on a set of objects and compare them: candidates per second, "
      "collision-free and force-closure rates, time to the first force-closure grasp, the kept "
      "grasps' scores under every metric, their diversity and the rank agreement between "
      "metrics.");
  bench
      ->add_option("--objects", o->objects,
                   "A directory searched recursively for meshes (see --ext), or a text file "
                   "listing mesh paths, one per line, relative to the file ('#' comments).")
      ->type_name("DIR|LIST")
      ->required();
  bench
      ->add_option("--config", o->configs,
                   "A planning config (YAML, as 'grasp plan --config' reads it); repeat for "
                   "each config to compare. Its name is the file's stem.")
      ->type_name("FILE.yaml")
      ->required();
  bench
      ->add_option("--poses", o->poses,
                   "A folder of another planner's grasps (GraspGen's, Contact-GraspNet's, a "
                   "dataset's), one poses file per object: NAME.json, NAME.h5 (ACRONYM layout) "
                   "or NAME.npy, NAME as in the tables. Its poses are closed, collision-checked "
                   "and scored with the first --config's gripper and parameters, as 'grasp eval "
                   "--poses' does, and its best 'top' are compared with the configs' kept grasps; "
                   "its speeds are those of the scoring. Repeat for each planner; named after "
                   "the folder.")
      ->type_name("DIR");
  bench
      ->add_option("--repeats", o->repeats,
                   "Runs per config and object, with seeds seed, seed+1, ...; the outputs give "
                   "means and standard deviations. Default 1.")
      ->type_name("R");
  bench
      ->add_option("--ext", o->ext,
                   "Mesh extensions searched for in a --objects directory. Default "
                   "obj,stl,ply,off.")
      ->type_name("E1,E2,...");
  bench->add_option("--json", o->json, "Write the full results as JSON.")->type_name("FILE");
  bench->add_option("--csv", o->csv, "Write one CSV row per config and object, plus aggregates.")
      ->type_name("FILE");
  bench
      ->add_option("--html", o->html,
                   "Write a self-contained HTML page with bar charts and a scatter plot.")
      ->type_name("FILE");
  o->threads_option = bench
                          ->add_option("--threads", o->threads,
                                       "OpenMP threads for every config (overrides their "
                                       "'threads'), >= 0; 0 uses every core.")
                          ->type_name("N");
  o->seed_option =
      bench->add_option("--seed", o->seed, "First seed for every config (overrides their 'seed').")
          ->type_name("S");
  bench->add_flag("--quiet", o->quiet, "No progress, warnings or 'wrote' lines (the table stays).");
  bench->footer(
      "The table goes to standard output; output files are written only when the run "
      "succeeded. A mesh that fails to load is reported as failed and the bench goes on.\n"
      "Exit codes: 0 success, 2 bad input or option (one line naming the file and key), 1 "
      "internal error.\n"
      "Example: grasp bench --objects data/planning_objects.txt --config "
      "configs/bench/antipodal.yaml --config "
      "configs/bench/contact_set.yaml --html out/bench.html");
  return bench;
}

int RunBench(BenchOptions& options) {
  return RunCommand(
      kCommand, options.quiet, [&](std::vector<std::string>* warnings) { Run(options, warnings); },
      "fewer samples in the configs?");
}

}  // namespace grasp::apps
