#include "apps/db_build_command.h"

#include <unistd.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/command_runner.h"
#include "apps/interrupt.h"
#include "batch/build_database.h"
#include "io/plan_config.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace grasp::apps {
namespace {

constexpr const char* kCommand = "grasp db build";

/// Seconds as "12.3 s", or "H:MM:SS" from a minute on.
std::string Seconds(double seconds) {
  std::ostringstream out;
  if (seconds < 60) {
    out << std::fixed << std::setprecision(1) << seconds << " s";
  } else {
    const long s = std::lround(seconds);
    out << s / 3600 << ":" << std::setw(2) << std::setfill('0') << (s / 60) % 60 << ":"
        << std::setw(2) << s % 60;
  }
  return out.str();
}

/// "grasp db build: run R (config C), N objects[ in shard I/N of M], S already complete, T to
/// plan" on stderr.
void PrintStart(const batch::BuildResult& r) {
  std::cerr << kCommand << ": run " << r.run_id << " (config " << r.config_hash.substr(0, 12)
            << "), " << r.objects << " objects";
  if (r.shard.count > 1) {
    std::cerr << " in shard " << r.shard.index << "/" << r.shard.count << " of " << r.listed;
  }
  std::cerr << ", " << r.skipped << " already complete, " << r.to_plan << " to plan" << std::endl;
}

/// A line per object on stderr (a status line on a terminal), and its warnings.
void PrintObject(const batch::ObjectProgress& p, bool tty) {
  const double left = p.elapsed / p.finished * (static_cast<double>(p.to_plan) - p.finished);
  std::ostringstream line;
  line << kCommand << ": [" << p.finished << "/" << p.to_plan << "] " << p.name << ": "
       << (p.done ? std::to_string(p.grasps) + (p.grasps == 1 ? " grasp" : " grasps")
                  : "failed (" + p.reason + ")")
       << " in " << Seconds(p.seconds) << "; " << std::fixed << std::setprecision(1)
       << p.grasps_written / std::max(p.elapsed, 1e-9) << " grasps/s, " << Seconds(left) << " left";
  if (tty) std::cerr << "\r\033[K";
  std::cerr << line.str() << (tty && p.finished < p.to_plan ? "" : "\n");
  for (const std::string& w : p.warnings) std::cerr << kCommand << ": warning: " << w << "\n";
  std::cerr << std::flush;
}

/// The summary line on stdout.
void PrintSummary(const std::string& db, const batch::BuildResult& r) {
  std::cout << db << ": " << r.done << " objects done, " << r.failed << " failed, " << r.skipped
            << " already complete";
  if (r.claimed_elsewhere > 0)
    std::cout << ", " << r.claimed_elsewhere << " planned by another build";
  if (r.not_planned > 0) std::cout << ", " << r.not_planned << " not planned";
  std::cout << "; " << r.grasps_written << " grasps written in " << Seconds(r.seconds) << std::endl;
}

void Run(DbBuildOptions& o, int* exit_code) {
  batch::BuildRequest request;
  request.meshes = o.meshes;
  request.scenes = o.scenes;
  request.db = o.db;
  if (!o.config.empty()) io::ReadPlanConfig(o.config, &request.setup);
  o.plan.Apply(&request.setup);
  o.build.Apply(&request.params);
  request.version = GRASP_VERSION;
  const bool tty = isatty(STDERR_FILENO);
  if (!o.quiet) {
    request.on_start = PrintStart;
    request.on_object = [tty](const batch::ObjectProgress& p) { PrintObject(p, tty); };
  }
  const InterruptGuard interrupt;
  request.cancel = interrupt.cancel();
  const batch::BuildResult result = batch::BuildDatabase(request);
  if (tty && !o.quiet && result.done + result.failed < result.to_plan) std::cerr << "\n";
  if (!o.quiet) PrintSummary(o.db, result);
  if (interrupt.signal() != 0) {
    std::cerr << kCommand << ": interrupted by " << interrupt.signal_name()
              << ": every finished object is saved, the ones in flight are dropped; run the same "
                 "command again to resume"
              << std::endl;
    *exit_code = 128 + interrupt.signal();
  }
}

}  // namespace

CLI::App* AddDbBuildCommand(CLI::App* db, DbBuildOptions* o) {
  CLI::App* build = db->add_subcommand(
      "build",
      "Plan grasps of every object in a directory or list file into a grasp database (SQLite): "
      "one transaction per object, resumable, shardable, interruptible.");
  build
      ->add_option("--meshes", o->meshes,
                   "A directory searched recursively for meshes by --ext, or a list file with "
                   "one mesh path per line (relative to the list file; '#' starts a comment). "
                   "Object names are the paths relative to it, without extension.")
      ->type_name("DIR|LIST");
  build
      ->add_option("--scenes", o->scenes,
                   "Instead of --meshes: a directory searched recursively for scene files "
                   "(.yaml, .yml; docs/formats/scene.md), or a list file of them. Each scene's "
                   "object is planned in it, as 'grasp plan --scene' plans it; the object's "
                   "name is the scene's, its content hash covers the scene file and every mesh "
                   "it names.")
      ->type_name("DIR|LIST");
  build
      ->add_option("--db", o->db, "The database file, created if missing; objects are added to it.")
      ->type_name("FILE")
      ->required();
  o->build.Add(build, batch::BuildParams{});
  o->plan.Add(build, io::PlanSetup{});
  build
      ->add_option("--config", o->config,
                   "Planning config (YAML), as 'grasp plan --config' reads it; options on the "
                   "command line win.")
      ->type_name("FILE.yaml");
  build->add_flag("--quiet", o->quiet, "No progress, warnings or summary.");
  build->footer(
      "Every object is planned with the same --seed, so its grasps equal those of 'grasp plan' "
      "with the same options. Ctrl-C or SIGTERM: the objects in flight are dropped within a "
      "second (never a saved one) and the command exits with 128 + the signal number; run the "
      "same command again to resume. Builds started on one database at once share the work: "
      "each object is claimed by one of them.\n"
      "Exit codes: 0 every object complete (failed objects are recorded with their reason), 2 "
      "bad input, 1 internal error, 130/143 interrupted.\n"
      "Example: grasp db build --meshes ../shared/meshes/ycb --ext obj --gripper panda --db "
      "ycb.sqlite");
  return build;
}

int RunDbBuild(DbBuildOptions& options) {
  int exit_code = 0;
  const int code = RunCommand(
      kCommand, options.quiet,
      [&](std::vector<std::string>* warnings) { Run(options, &exit_code); },
      "fewer --samples or --jobs?");
  return code != 0 ? code : exit_code;
}

}  // namespace grasp::apps
