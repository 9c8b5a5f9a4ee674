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
#include "io/input_error.h"
#include "io/object_loader.h"
#include "io/params_io.h"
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

}  // namespace

BenchConfig LoadBenchConfig(const std::string& path,
                            const std::map<std::string, std::string>& overrides) {
  const std::string where = "config '" + path + "'";
  io::PlanSetup setup;
  io::ReadPlanConfig(path, &setup);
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
