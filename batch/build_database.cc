#include "batch/build_database.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <thread>

#include "database/grasp_database.h"
#include "database/sha256.h"
#include "geometry/mesh_check.h"
#include "io/database_records.h"
#include "io/gripper_yaml.h"
#include "io/input_error.h"
#include "io/masses_file.h"
#include "io/mesh_list.h"
#include "io/object_loader.h"
#include "io/params_io.h"
#include "io/plan_document.h"
#include "io/scene_file.h"
#include "io/text_values.h"
#include "io/threads.h"
#include "planner/planner_model.h"

namespace grasp::batch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using io::InputError;
using io::Json;

/// An object to plan: where it is and what identifies it.
struct Job {
  io::MeshEntry mesh;  ///< the object's mesh, or its scene file
  bool scene = false;
  std::string content_hash;
  std::string read_error;  ///< why the file could not be hashed ("" when it could)
};

/// What every object of a build is planned with.
struct Planning {
  const io::PlanSetup* setup = nullptr;
  io::PlanSettings settings;
  Json params;  ///< the plan documents' params block
  std::string version;
  bool require_closed = false;
  const std::atomic<bool>* cancel = nullptr;
  std::optional<io::MassTable> masses;  ///< per-object masses (BuildParams::masses)
};

/// An exception's message on one line, without trailing spaces.
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

/// Plans one object with `threads` threads; every failure becomes a failed result. Sets
/// *cancelled (and returns a write that must not be stored) when the cancel flag stopped the
/// planner.
database::ObjectWrite PlanObject(const Job& job, const Planning& p, int threads,
                                 std::vector<std::string>* warnings, bool* cancelled) {
  database::ObjectWrite write;
  write.object.name = job.mesh.name;
  write.object.path = job.mesh.path;
  write.object.content_hash = job.content_hash;
  database::ObjectResult& result = write.result;
  result.status = database::ResultStatus::kFailed;
  const auto start = Clock::now();
  try {
    if (!job.read_error.empty()) throw InputError(job.read_error);
    // the object, alone or in its scene (whose units and support apply)
    std::optional<io::SceneFile> scene;
    io::PlanSetup setup = *p.setup;
    std::string mesh_path = job.mesh.path;
    if (job.scene) {
      scene = io::ReadSceneFile(job.mesh.path);
      io::ApplySceneToSetup(*scene, &setup);
      mesh_path = scene->object_mesh;
    }
    io::ObjectLoadParams load;
    load.meters = true;
    load.units = setup.units;
    io::LoadedObject object = io::LoadObject(mesh_path, load);
    if (p.settings.params.sampler != planner::SamplerKind::kContactSet) {
      io::CheckObjectUnits(object, p.settings.gripper);
    }
    if (p.require_closed && !object.model.closed()) {
      throw InputError("not a closed mesh (--require-closed): " +
                       geometry::TopologyWarning(object.model.topology));
    }
    for (const std::string& warning : object.warnings) warnings->push_back(warning);
    const geometry::TriangleMesh& mesh = object.model.mesh;
    write.object.num_vertices = mesh.num_vertices();
    write.object.num_faces = mesh.num_triangles();
    write.object.volume = object.model.mass.volume;
    write.object.bbox_min = mesh.vertices.colwise().minCoeff().transpose();
    write.object.bbox_max = mesh.vertices.colwise().maxCoeff().transpose();
    const Json mesh_json = io::MeshToJson(object);
    const planner::PlannerModel model(
        std::move(object.model), p.settings.gripper,
        scene ? io::ObstaclesInO(*scene) : std::vector<geometry::TriangleMesh>());
    if (scene) {
      for (std::string& warning : io::SceneWarnings(*scene, model)) {
        warnings->push_back(std::move(warning));
      }
    }

    // plan
    planner::PlanRequest request;
    request.params = p.settings.params;
    request.params.threads = threads;
    Json params = p.params;
    if (scene) {
      request.params.collision.table = setup.params.collision.table;
      params["table"] = io::ParamsToJson(setup)["table"];
      params["scene"] = job.mesh.path;
    }
    if (p.masses) {  // listed: BuildDatabase checked every object
      request.params.mass = p.masses->Find(job.mesh.name, job.mesh.path).value_or(0.0);
      params["mass"] = request.params.mass;
    }
    request.directions = &p.settings.directions;
    request.cancel = p.cancel;
    const planner::PlanResult plan = planner::Plan(model, request);
    if (plan.cancelled) {
      *cancelled = true;
      return write;
    }

    // the document without its grasps, and the grasps as records
    io::PlanDocumentInput input;
    input.version = p.version;
    input.object_name = job.mesh.name;
    input.mesh = mesh_json;
    input.gripper_source = p.setup->gripper;
    input.gripper = &p.settings.gripper;
    input.params = params;
    input.params["mesh"] = mesh_path;
    input.params["out"] = nullptr;
    Json doc = io::PlanDocument(input, plan);
    if (scene) io::AddSceneToPlan(*scene, model, request.params.collision, plan, &doc);
    doc.erase("grasps");
    result.plan_json = doc.dump();
    for (const planner::PlannedGrasp& g : plan.grasps) {
      result.grasps.push_back(io::GraspRecordOf(g, &p.settings.gripper));
    }
    if (plan.grasps.empty()) {
      result.reason = "no force-closure, collision-free grasp in " +
                      std::to_string(plan.stats.draws) + " draws";
    } else {
      result.status = database::ResultStatus::kDone;
    }
  } catch (const std::bad_alloc&) {
    result.reason = "out of memory";
  } catch (const std::exception& e) {
    result.reason = OneLine(e.what());
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return write;
}

/// A scene's content hash: that of its file and of every mesh it names (the object's and the
/// mesh obstacles'), so that editing any of them makes a new object.
/// @throws InputError for a scene that does not read, std::runtime_error for a file that does
///         not hash.
std::string SceneContentHash(const std::string& path) {
  const io::SceneFile scene = io::ReadSceneFile(path);
  std::string hashes = "scene " + database::Sha256FileHex(path) + "\nobject " +
                       database::Sha256FileHex(scene.object_mesh);
  for (const io::SceneObstacle& obstacle : scene.obstacles) {
    if (obstacle.kind == io::SceneObstacle::Kind::kMesh) {
      hashes += "\nobstacle " + database::Sha256FileHex(obstacle.mesh);
    }
  }
  return database::Sha256Hex(hashes);
}

/// The objects of the meshes (or scene files) in the shard, by content hash (an unreadable file
/// by its path: it fails when planned).
std::vector<Job> ListJobs(const std::vector<io::MeshEntry>& meshes, bool scenes,
                          const database::Shard& shard) {
  std::vector<Job> jobs;
  for (const io::MeshEntry& mesh : meshes) {
    Job job;
    job.mesh = mesh;
    job.scene = scenes;
    try {
      job.content_hash =
          scenes ? SceneContentHash(mesh.path) : database::Sha256FileHex(mesh.path);
    } catch (const std::exception& e) {
      job.read_error = e.what();
      job.content_hash = database::Sha256Hex("unreadable:" + mesh.path);
    }
    if (database::InShard(job.content_hash, shard)) jobs.push_back(std::move(job));
  }
  return jobs;
}

/// Fails unless `masses` lists every job's object (by name or mesh).
void CheckMassesList(const io::MassTable& masses, const std::vector<Job>& jobs) {
  std::vector<const Job*> missing;
  for (const Job& job : jobs) {
    if (!masses.Find(job.mesh.name, job.mesh.path)) missing.push_back(&job);
  }
  if (missing.empty()) return;
  std::string more;
  if (missing.size() > 1) more = " (and " + std::to_string(missing.size() - 1) + " more objects)";
  throw InputError("--masses '" + masses.path + "' lists no mass for '" + missing[0]->mesh.name +
                   "' (nor for its mesh '" + missing[0]->mesh.path + "')" + more);
}

/// The run of this config in the database (and its gripper), inserted if new.
std::int64_t EnsureRun(database::GraspDatabase* db, const Planning& p, std::string* config_hash) {
  Json config = io::RunConfigJson(*p.setup, p.settings, p.version);
  if (p.masses) {  // the whole table, so that every shard of one file has the same run
    Json masses = Json::object();
    for (const auto& [name, kg] : p.masses->masses) masses[name] = kg;
    config["masses"] = masses;
  }
  database::RunRecord run;
  run.config_json = config.dump();
  run.config_hash = database::Sha256Hex(run.config_json);
  run.version = p.version;
  run.seed = p.settings.params.seed;
  database::GripperRecord gripper;
  gripper.name = p.settings.gripper.name();
  gripper.type = gripper::ToString(p.settings.gripper.kind);
  gripper.yaml = io::GripperToYaml(p.settings.gripper);
  *config_hash = run.config_hash;
  return db->EnsureRun(run, db->EnsureGripper(gripper));
}

/// What replaces a stored result of an object (resume and retry_failed).
database::Replan ReplanOf(const BuildParams& params) {
  if (!params.resume) return database::Replan::kAll;
  return params.retry_failed ? database::Replan::kFailed : database::Replan::kNone;
}

/// The workers of one build: each takes the next object, claims it, plans it and writes it,
/// one writer at a time.
class Scheduler {
 public:
  Scheduler(const BuildRequest& request, const Planning& planning, database::GraspDatabase* db,
            std::int64_t run_id, std::vector<const Job*> todo, BuildResult* result)
      : request_(request),
        planning_(planning),
        db_(db),
        run_id_(run_id),
        todo_(std::move(todo)),
        result_(result) {}

  /// Plans every object with `workers` threads sharing `threads` (0 = every core).
  /// @throws InputError with the database's message when it cannot be written.
  void Run(int threads) {
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int total_threads = threads > 0 ? io::ThreadsToUse(threads) : cores;
    const int workers = std::min<int>(request_.params.jobs, std::max<std::size_t>(todo_.size(), 1));
    threads_per_object_ = std::max(1, total_threads / workers);
    start_ = Clock::now();
    std::vector<std::thread> pool;
    for (int i = 1; i < workers; ++i) pool.emplace_back([this] { Work(); });
    Work();
    for (std::thread& t : pool) t.join();
    result_->seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    if (!fatal_.empty()) throw InputError(fatal_);
  }

 private:
  bool Cancelled() const { return request_.cancel != nullptr && request_.cancel->load(); }

  /// One worker: objects until none is left, the build is cancelled or a write failed.
  void Work() {
    for (;;) {
      if (Cancelled()) return;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!fatal_.empty()) return;
      }
      const std::size_t i = next_.fetch_add(1);
      if (i >= todo_.size()) return;
      if (!PlanAndWrite(*todo_[i])) return;
    }
  }

  /// Claims, plans and writes one object; false when the worker must stop.
  bool PlanAndWrite(const Job& job) {
    // another build on this database may have it, or have done it meanwhile
    {
      std::lock_guard<std::mutex> lock(mutex_);
      try {
        if (!db_->Claim(run_id_, job.mesh.name, job.content_hash, ReplanOf(request_.params))) {
          ++result_->claimed_elsewhere;
          return true;
        }
      } catch (const std::exception& e) {
        fatal_ = e.what();
        return false;
      }
    }
    ObjectProgress progress;
    bool cancelled = false;
    const database::ObjectWrite write =
        PlanObject(job, planning_, threads_per_object_, &progress.warnings, &cancelled);
    std::lock_guard<std::mutex> lock(mutex_);
    if (cancelled) {
      // dropped: the next run plans it again
      try {
        db_->Release(run_id_, job.mesh.name, job.content_hash);
      } catch (const std::exception&) {
      }
      return false;
    }
    if (!fatal_.empty()) return false;
    try {
      db_->WriteObject(run_id_, write);
    } catch (const std::exception& e) {
      fatal_ = e.what();
      return false;
    }
    progress.done = write.result.status == database::ResultStatus::kDone;
    (progress.done ? result_->done : result_->failed) += 1;
    result_->grasps_written += static_cast<long>(write.result.grasps.size());
    if (request_.on_object) {
      progress.name = job.mesh.name;
      progress.reason = write.result.reason;
      progress.grasps = static_cast<int>(write.result.grasps.size());
      progress.seconds = write.result.seconds;
      progress.finished = result_->done + result_->failed;
      progress.to_plan = result_->to_plan;
      progress.grasps_written = result_->grasps_written;
      progress.elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
      request_.on_object(progress);
    }
    return true;
  }

  const BuildRequest& request_;
  const Planning& planning_;
  database::GraspDatabase* db_;
  std::int64_t run_id_;
  std::vector<const Job*> todo_;
  BuildResult* result_;  ///< its counters, guarded by mutex_
  int threads_per_object_ = 1;
  Clock::time_point start_;
  std::mutex mutex_;  ///< guards the database, the counters and fatal_
  std::atomic<std::size_t> next_{0};
  std::string fatal_;  ///< a failed claim or write: the build stops
};

}  // namespace

BuildResult BuildDatabase(const BuildRequest& request) {
  // options, inputs and the database before any planning
  const BuildParams& params = request.params;
  Planning planning;
  planning.setup = &request.setup;
  planning.settings = io::ResolvePlanSetup(request.setup);
  planning.version = request.version;
  planning.require_closed = params.require_closed;
  planning.cancel = request.cancel;
  BuildResult result;
  result.shard = io::ParseShard(params.shard, "--shard");
  if (params.jobs < 1) {
    throw InputError("--jobs " + std::to_string(params.jobs) + ": must be at least 1");
  }
  if (request.meshes.empty() == request.scenes.empty()) {
    throw InputError(request.meshes.empty() ? "give --meshes (or --scenes)"
                                            : "--meshes and --scenes are both given: give one");
  }
  const bool scenes = !request.scenes.empty();
  io::CheckNoScene(request.setup, "grasp db build");
  const std::vector<io::MeshEntry> meshes =
      scenes ? io::ListMeshes(request.scenes, {"yaml", "yml"}, "--scenes")
             : io::ListMeshes(request.meshes, io::ParseExtensions(params.ext, "--ext"), "--meshes");
  if (request.db.empty()) throw InputError("--db '': an empty path (give the database file)");
  const fs::path db_dir = fs::absolute(request.db).parent_path();
  std::error_code ec;
  if (!fs::is_directory(db_dir, ec)) {
    throw InputError("--db '" + request.db + "': directory '" + db_dir.string() +
                     "' does not exist");
  }
  const std::vector<Job> jobs = ListJobs(meshes, scenes, result.shard);
  if (!params.masses.empty()) {
    planning.masses = io::ReadMassesFile(params.masses);
    CheckMassesList(*planning.masses, jobs);
  }
  result.listed = static_cast<int>(meshes.size());
  result.objects = static_cast<int>(jobs.size());

  // the run, and what is left to do
  auto db = std::make_unique<database::GraspDatabase>(request.db, database::OpenMode::kCreate);
  result.run_id = EnsureRun(db.get(), planning, &result.config_hash);
  std::vector<const Job*> todo;
  for (const Job& job : jobs) {
    const auto status = params.resume
                            ? db->FindResult(result.run_id, job.mesh.name, job.content_hash)
                            : std::nullopt;
    const bool complete =
        status && (*status == database::ResultStatus::kDone || !params.retry_failed);
    if (complete) {
      ++result.skipped;
    } else {
      todo.push_back(&job);
    }
  }
  result.to_plan = static_cast<int>(todo.size());
  if (request.on_start) request.on_start(result);

  // plan: `jobs` objects at once, the threads shared among them
  planning.params = io::PlanParamsToJson(request.setup, planning.settings);
  Scheduler scheduler(request, planning, db.get(), result.run_id, std::move(todo), &result);
  scheduler.Run(planning.settings.params.threads);
  result.cancelled = request.cancel != nullptr && request.cancel->load();
  result.not_planned = result.to_plan - result.done - result.failed - result.claimed_elsewhere;
  return result;
}

}  // namespace grasp::batch
