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

#include "apps/bench_html.h"
#include "apps/mesh_list.h"
#include "apps/bench_report.h"
#include "apps/bench_stats.h"
#include "apps/command_runner.h"
#include "apps/plan_options.h"
#include "apps/staged_outputs.h"
#include "evaluator/object_model.h"
#include "geometry/mesh_io.h"
#include "planner/planner_model.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace grasp::apps {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCommand = "grasp bench";

/// A planning config resolved as `grasp plan --config FILE` resolves it.
struct ResolvedConfig {
  BenchConfigInfo info;
  PlanSettings settings;
  geometry::DirectionSet directions;
};

/// Builds the options of config file `path` through AddPlanOptions, ApplyPlanConfig and
/// ResolvePlanOptions, with the bench-level options of `o` given as on the command line.
/// @throws InputError naming the file.
ResolvedConfig ResolveConfig(const std::string& path, const BenchOptions& o) {
  const std::string where = "config '" + path + "'";
  CLI::App app;
  PlanOptions plan;
  const std::map<std::string, CLI::Option*> by_key = AddPlanOptions(&app, &plan);
  std::string args;
  if (o.threads_option && o.threads_option->count() > 0) {
    args += " --threads " + std::to_string(o.threads);
  }
  if (o.seed_option && o.seed_option->count() > 0) args += " --seed " + std::to_string(o.seed);
  try {
    app.parse(args, false);
  } catch (const CLI::Error& e) {
    throw InputError(where + ": " + OneLine(e.what()));
  }
  plan.config = path;
  ApplyPlanConfig(by_key, path);
  ResolvedConfig c;
  try {
    c.settings = ResolvePlanOptions(plan);
    c.directions = BuildDirections(c.settings.evaluator.directions, "directions");
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  c.info.name = fs::path(path).stem().string();
  c.info.file = path;
  c.info.params = PlanParamsToJson(plan, c.settings);
  c.info.threads_used =
      c.settings.params.threads > 0 ? c.settings.params.threads : omp_get_max_threads();
  return c;
}

/// The CPU model from /proc/cpuinfo ("" when unknown).
std::string CpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon == std::string::npos) break;
      std::string model = line.substr(colon + 1);
      model.erase(0, model.find_first_not_of(" \t"));
      return model;
    }
  }
  return "";
}

/// "grasp bench: config 1/2 antipodal, object 3/4 can, run 1/1" on one refreshed line.
void PrintProgress(int config, int configs, const std::string& config_name, int object, int objects,
                   const std::string& object_name, int run, int runs) {
  std::cerr << "\r\033[K" << kCommand << ": config " << config + 1 << "/" << configs << " "
            << config_name << ", object " << object + 1 << "/" << objects << " " << object_name
            << ", run " << run + 1 << "/" << runs << std::flush;
}

void Run(BenchOptions& o, std::vector<std::string>* warnings) {
  // options, configs, objects and outputs before any planning
  if (o.repeats < 1) throw InputError("--repeats " + std::to_string(o.repeats) + ": must be >= 1");
  const std::vector<std::string> extensions = ParseExtensions(o.ext, "--ext");
  const std::pair<const std::string*, const char*> outputs[] = {
      {&o.json, "--json"}, {&o.csv, "--csv"}, {&o.html, "--html"}};
  for (const auto& [path, option] : outputs) {
    if (!path->empty()) CheckOutputPath(*path, option);
  }
  std::vector<ResolvedConfig> configs;
  for (const std::string& path : o.configs) {
    configs.push_back(ResolveConfig(path, o));
    for (std::size_t i = 0; i + 1 < configs.size(); ++i) {
      if (configs[i].info.name == configs.back().info.name) {
        throw InputError("config '" + path + "': another config is also named '" +
                         configs.back().info.name + "' (" + configs[i].info.file +
                         "); config names are file stems");
      }
    }
  }
  BenchReport report;
  report.objects = ListMeshes(o.objects, extensions, "--objects");
  report.repeats = o.repeats;
  report.command_line = o.command_line;
  report.objects_source = o.objects;
  int threads_used = 1;
  for (const ResolvedConfig& c : configs) {
    report.configs.push_back(c.info);
    threads_used = std::max(threads_used, c.info.threads_used);
  }
  const std::string cpu = CpuModel();
  report.machine["cpu_model"] = cpu.empty() ? Json(nullptr) : Json(cpu);
  report.machine["cores"] = std::thread::hardware_concurrency();
  report.machine["threads_used"] = threads_used;

  // per object: load once, then every config
  const int num_configs = static_cast<int>(configs.size());
  const int num_objects = static_cast<int>(report.objects.size());
  std::vector<std::vector<BenchEntry>> entries(num_configs, std::vector<BenchEntry>(num_objects));
  const bool progress = !o.quiet && isatty(STDERR_FILENO);
  for (int j = 0; j < num_objects; ++j) {
    const MeshEntry& item = report.objects[j];
    for (int i = 0; i < num_configs; ++i) {
      entries[i][j].config = i;
      entries[i][j].object = j;
    }
    if (progress)
      PrintProgress(0, num_configs, configs[0].info.name, j, num_objects, item.name, 0, o.repeats);
    std::optional<evaluator::ObjectModel> object;
    std::string failure;
    try {
      CheckInputFile(item.path, "mesh file");
      geometry::LoadedMesh loaded = geometry::LoadMesh(item.path);
      object = evaluator::BuildObjectModel(std::move(loaded.mesh), item.path);
    } catch (const InputError& e) {
      failure = e.what();
    } catch (const geometry::MeshError& e) {
      failure = e.what();
    } catch (const std::invalid_argument& e) {
      failure = e.what();
    }
    if (!object) {
      failure = OneLine(failure);
      warnings->push_back("object '" + item.name + "' failed: " + failure);
      for (int i = 0; i < num_configs; ++i) entries[i][j].error = failure;
      continue;
    }
    if (object->r_max > 2.0) {
      std::ostringstream reach;
      reach << std::setprecision(3) << object->r_max;
      warnings->push_back("mesh '" + item.path + "' reaches " + reach.str() +
                          " units from its centroid: lengths are taken as meters (is it in "
                          "millimetres?)");
    }
    for (int i = 0; i < num_configs; ++i) {
      BenchEntry& entry = entries[i][j];
      const ResolvedConfig& c = configs[i];
      try {
        const planner::PlannerModel model(*object, c.settings.gripper);
        for (int r = 0; r < o.repeats; ++r) {
          if (progress) {
            PrintProgress(i, num_configs, c.info.name, j, num_objects, item.name, r, o.repeats);
          }
          planner::PlanRequest request;
          request.params = c.settings.params;
          request.params.seed += static_cast<std::uint64_t>(r);
          request.directions = &c.directions;
          const planner::PlanResult plan = planner::Plan(model, request);
          entry.runs.push_back(ComputeRunStats(plan, request.params));
        }
        entry.ok = true;
      } catch (const std::invalid_argument& e) {
        entry.runs.clear();
        entry.error = OneLine(e.what());
        warnings->push_back("config '" + c.info.name + "' on object '" + item.name +
                            "' failed: " + entry.error);
      }
    }
  }
  if (progress) std::cerr << "\r\033[K" << std::flush;
  for (auto& row : entries) {
    for (BenchEntry& e : row) report.entries.push_back(std::move(e));
  }

  // outputs together, after every run succeeded
  StagedOutputs staged;
  if (!o.json.empty()) staged.Stage(o.json, DumpJson(BenchToJson(report, GRASP_VERSION)));
  if (!o.csv.empty()) staged.Stage(o.csv, BenchToCsv(report));
  if (!o.html.empty()) staged.Stage(o.html, BenchToHtml(report, GRASP_VERSION));
  const std::vector<std::string> targets = staged.Targets();
  staged.Commit();
  std::cout << BenchTable(report);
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
      "Example: grasp bench --objects data/planning_objects.txt --config configs/bench/antipodal.yaml --config "
      "configs/bench/contact_set.yaml --html out/bench.html");
  return bench;
}

int RunBench(BenchOptions& options) {
  return RunCommand(
      kCommand, options.quiet, [&](std::vector<std::string>* warnings) { Run(options, warnings); },
      "fewer samples in the configs?");
}

}  // namespace grasp::apps
