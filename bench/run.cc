#include "bench/run.h"

#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "geometry/mesh_io.h"
#include "io/acronym_file.h"
#include "io/input_error.h"
#include "io/object_loader.h"
#include "io/params_io.h"
#include "io/pose_file.h"
#include "io/threads.h"
#include "planner/planner_model.h"

namespace grasp::bench {
namespace {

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

/// `text` with line breaks replaced by spaces and trailing spaces removed.
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

/// The poses file of `object` in `dir`: NAME.json, NAME.h5 or NAME.npy.
/// @throws io::InputError when there is none, or more than one.
std::string PosesFileOf(const std::string& dir, const std::string& object) {
  std::vector<std::string> found;
  for (const char* ext : {".json", ".h5", ".npy"}) {
    const std::filesystem::path path = std::filesystem::path(dir) / (object + ext);
    if (std::filesystem::is_regular_file(path)) found.push_back(path.string());
  }
  if (found.empty()) {
    throw io::InputError("no poses file " + dir + "/" + object + ".json, .h5 or .npy");
  }
  if (found.size() > 1) {
    throw io::InputError("two poses files for '" + object + "': " + found[0] + " and " + found[1]);
  }
  return found[0];
}

/// The runs of a poses entry on one object: the file's poses scored `repeats` times (the
/// poses do not change with the seed; the repeats time the scoring).
std::vector<RunStats> ScorePosesFile(const BenchConfig& c, const planner::PlannerModel& model,
                                     const std::string& object, int repeats) {
  io::PoseFileRequest read;
  read.path = PosesFileOf(c.poses_dir, object);
  read.tcp_offset = io::AcronymTcpOffset(c.settings.gripper);
  const io::PoseFile file = io::ReadPoseFile(read);
  std::vector<RunStats> runs;
  for (int r = 0; r < repeats; ++r) {
    planner::PoseRequest request;
    request.params = c.settings.params;
    request.params.threads = io::ThreadsToUse(request.params.threads);
    request.directions = &c.settings.directions;
    request.X_OG = file.X_OG;
    runs.push_back(PoseRunStats(planner::EvaluatePoses(model, request), request.params));
  }
  return runs;
}

}  // namespace

BenchConfig PosesBenchConfig(const std::string& dir, const BenchConfig& base) {
  if (!std::filesystem::is_directory(dir)) {
    throw io::InputError("--poses '" + dir + "': not a directory");
  }
  BenchConfig c = base;
  c.poses_dir = dir;
  std::filesystem::path path(dir);
  if (path.filename().empty()) path = path.parent_path();  // "dir/"
  c.info.name = path.filename().string();
  c.info.file = dir;
  c.info.params["poses"] = dir;
  c.info.params["config"] = base.info.file;
  return c;
}

RunStats PoseRunStats(const planner::PoseResult& result, const planner::PlanParams& params) {
  planner::PlanResult plan;
  plan.stats = result.stats;
  plan.stats.search_seconds = result.stats.seconds;
  for (const planner::PoseGrasp& g : result.grasps) {
    if (!g.rejection) plan.grasps.push_back(g.grasp);
  }
  // best first; ties by the pose's order
  std::stable_sort(plan.grasps.begin(), plan.grasps.end(),
                   [](const planner::PlannedGrasp& a, const planner::PlannedGrasp& b) {
                     return a.score > b.score;
                   });
  if (static_cast<int>(plan.grasps.size()) > params.top) plan.grasps.resize(params.top);
  for (std::size_t i = 0; i < plan.grasps.size(); ++i) plan.grasps[i].rank = static_cast<int>(i);
  return ComputeRunStats(plan, params);
}

BenchConfig LoadBenchConfig(const std::string& path,
                            const std::map<std::string, std::string>& overrides) {
  const std::string where = "config '" + path + "'";
  io::PlanSetup setup;
  io::ReadPlanConfig(path, &setup);
  io::CheckNoScene(setup, "grasp bench");
  BenchConfig c;
  try {
    for (const auto& [key, text] : overrides) io::ApplyParamText(&setup, key, text, "--" + key);
    c.settings = io::ResolvePlanSetup(setup);
  } catch (const io::InputError& e) {
    throw io::InputError(where + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw io::InputError(where + ": " + e.what());
  }
  c.info.name = std::filesystem::path(path).stem().string();
  c.info.file = path;
  c.info.params = io::PlanParamsToJson(setup, c.settings);
  c.units = setup.units;
  c.info.threads_used =
      c.settings.params.threads > 0 ? c.settings.params.threads : omp_get_max_threads();
  return c;
}

BenchReport RunBench(const std::vector<BenchConfig>& configs,
                     const std::vector<io::MeshEntry>& objects, int repeats,
                     const BenchProgress& progress, std::vector<std::string>* warnings) {
  BenchReport report;
  report.objects = objects;
  report.repeats = repeats;
  int threads_used = 1;
  for (const BenchConfig& c : configs) {
    report.configs.push_back(c.info);
    threads_used = std::max(threads_used, c.info.threads_used);
  }
  const std::string cpu = CpuModel();
  report.machine["cpu_model"] = cpu.empty() ? Json(nullptr) : Json(cpu);
  report.machine["cores"] = std::thread::hardware_concurrency();
  report.machine["threads_used"] = threads_used;

  // per object: load once, then every config
  const int num_configs = static_cast<int>(configs.size());
  const int num_objects = static_cast<int>(objects.size());
  std::vector<std::vector<BenchEntry>> entries(num_configs, std::vector<BenchEntry>(num_objects));
  for (int j = 0; j < num_objects; ++j) {
    const io::MeshEntry& item = objects[j];
    for (int i = 0; i < num_configs; ++i) {
      entries[i][j].config = i;
      entries[i][j].object = j;
    }
    if (progress && num_configs > 0) progress(0, j, 0);
    // the object in each unit a config reads it in; a failure fails every config of that unit
    std::map<io::LengthUnit, std::optional<io::LoadedObject>> loaded;
    std::map<io::LengthUnit, std::string> failures;
    for (const BenchConfig& c : configs) {
      if (loaded.count(c.units) || failures.count(c.units)) continue;
      std::string failure;
      try {
        io::ObjectLoadParams load;
        load.meters = true;
        load.units = c.units;
        loaded[c.units] = io::LoadObject(item.path, load);
        for (const std::string& w : loaded[c.units]->warnings) warnings->push_back(w);
        continue;
      } catch (const io::InputError& e) {
        failure = e.what();
      } catch (const geometry::MeshError& e) {
        failure = e.what();
      } catch (const std::invalid_argument& e) {
        failure = e.what();
      }
      failures[c.units] = OneLine(failure);
      warnings->push_back("object '" + item.name + "' failed: " + failures[c.units]);
    }
    for (int i = 0; i < num_configs; ++i) {
      BenchEntry& entry = entries[i][j];
      const BenchConfig& c = configs[i];
      if (failures.count(c.units)) {
        entry.error = failures[c.units];
        continue;
      }
      const io::LoadedObject& object = *loaded[c.units];
      try {
        if (c.settings.params.sampler != planner::SamplerKind::kContactSet) {
          io::CheckObjectUnits(object, c.settings.gripper);
        }
        const planner::PlannerModel model(object.model, c.settings.gripper);
        if (!c.poses_dir.empty()) {
          if (progress) progress(i, j, 0);
          entry.runs = ScorePosesFile(c, model, item.name, repeats);
          entry.ok = true;
          continue;
        }
        for (int r = 0; r < repeats; ++r) {
          if (progress) progress(i, j, r);
          planner::PlanRequest request;
          request.params = c.settings.params;
          request.params.seed += static_cast<std::uint64_t>(r);
          request.params.threads = io::ThreadsToUse(request.params.threads);
          request.directions = &c.settings.directions;
          // every candidate evaluated: the force-closure rate is one of the bench's results
          request.prune = false;
          const planner::PlanResult plan = planner::Plan(model, request);
          entry.runs.push_back(ComputeRunStats(plan, request.params));
        }
        entry.ok = true;
      } catch (const std::invalid_argument& e) {
        entry.runs.clear();
        entry.error = OneLine(e.what());
        warnings->push_back("config '" + c.info.name + "' on object '" + item.name +
                            "' failed: " + entry.error);
      } catch (const io::InputError& e) {
        entry.runs.clear();
        entry.error = OneLine(e.what());
        warnings->push_back("config '" + c.info.name + "' on object '" + item.name +
                            "' failed: " + entry.error);
      }
    }
  }
  for (auto& row : entries) {
    for (BenchEntry& e : row) report.entries.push_back(std::move(e));
  }
  return report;
}

}  // namespace grasp::bench
