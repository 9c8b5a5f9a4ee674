#pragma once
/// @file
/// Planning every object of a directory or list file into a grasp database: one transaction per
/// object, resumable (objects complete for the run's config are skipped), shardable by content
/// hash, shared by builds running on one database at once (each object is claimed by one of
/// them), and cancellable (the objects in flight are dropped, never a saved one). `grasp db
/// build` and grasp.build_database are this call.
///
/// A module above io (next to report, bench and validate): it plans (planner), loads objects
/// and writes plan documents and records (io) into the database (database), so it cannot live
/// in database/, which sits below the evaluator; and it is no file format, so not in io/.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/param_field.h"
#include "database/shard.h"
#include "io/plan_config.h"

namespace grasp::batch {

/// Which objects a build plans and how many at once (the planning itself is io::PlanSetup's).
struct BuildParams {
  std::string ext = "obj,stl,ply,off";  ///< extensions searched in a directory
  std::string shard;                    ///< "I/N", or "" for every object
  bool resume = true;                   ///< skip the objects complete for this config
  bool retry_failed = false;            ///< with resume: plan the failed objects again
  bool require_closed = false;          ///< open meshes fail instead of being planned
  int jobs = 1;                         ///< objects planned at once
  /// A masses file (io::ReadMassesFile): each object is planned with its weight; "" = none.
  std::string masses;

  /// The fields (common/param_field.h); the command-line options of `grasp db build`.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit(FieldInfo("ext", "Mesh extensions searched in a directory").Placeholder("LIST"), &ext);
    a->Visit(FieldInfo("shard",
                       "Plan only the objects whose content hash is I modulo N (e.g. the Slurm "
                       "array index); merge the shard databases with 'grasp db merge'")
                 .Placeholder("I/N"),
             &shard);
    a->Visit(FieldInfo("resume",
                       "Skip the objects already complete (done or failed) for the same config; "
                       "--no-resume plans every object again, replacing its stored result"),
             &resume);
    a->Visit(FieldInfo("retry_failed", "With --resume, plan the objects that failed before again"),
             &retry_failed);
    a->Visit(FieldInfo("require_closed",
                       "Record an open or non-manifold mesh as failed instead of planning it (S "
                       "of an open surface counts pushes at the surface as it is, holes and all)"),
             &require_closed);
    a->Visit(FieldInfo("jobs", "Objects planned at once; --threads are shared among them")
                 .In(Range::AtLeast(1))
                 .Placeholder("N"),
             &jobs);
    a->Visit(FieldInfo("masses",
                       "Per-object masses: a CSV of name,kg lines (the object's name or its "
                       "mesh's file stem; e.g. data/ycb_masses.csv); each object is planned with "
                       "its weight, as 'grasp plan --mass' (it replaces --mass), and every object "
                       "must be listed; the masses are part of the run's config")
                 .Placeholder("FILE.csv"),
             &masses);
  }
};

/// What BuildDatabase knows before planning and when it ends.
struct BuildResult {
  bool cancelled = false;     ///< the cancel flag stopped it; rerun to resume
  std::int64_t run_id = 0;    ///< the run of this config in the database
  std::string config_hash;    ///< SHA-256 of the run's config JSON
  database::Shard shard;      ///< the shard planned
  int listed = 0;             ///< objects the meshes list, every shard
  int objects = 0;            ///< objects of this shard
  int skipped = 0;            ///< already complete (resume)
  int to_plan = 0;            ///< objects - skipped
  int done = 0;               ///< planned, with grasps
  int failed = 0;             ///< planned without grasps, or that failed to load
  int claimed_elsewhere = 0;  ///< left to another build holding them, or done by it meanwhile
  int not_planned = 0;        ///< to_plan left when cancelled
  long grasps_written = 0;    ///< grasps of done objects
  double seconds = 0.0;       ///< wall time of the planning
};

/// One object written to the database (for progress reports).
struct ObjectProgress {
  std::string name;                   ///< the object's name
  bool done = false;                  ///< planned with grasps (else failed, with `reason`)
  std::string reason;                 ///< why it failed
  int grasps = 0;                     ///< grasps written
  double seconds = 0.0;               ///< its planning wall time
  int finished = 0;                   ///< objects this build has written so far
  int to_plan = 0;                    ///< BuildResult::to_plan
  long grasps_written = 0;            ///< grasps this build has written so far
  double elapsed = 0.0;               ///< seconds since planning started
  std::vector<std::string> warnings;  ///< the object loader's warnings
};

/// A build: the meshes, the database, the planning and the schedule.
struct BuildRequest {
  std::string meshes;   ///< a directory searched recursively by params.ext, or a list file
  /// Instead of meshes: a directory searched recursively for scene files (.yaml, .yml), or a
  /// list file of them; one object per scene, planned in it (its name the scene's, its content
  /// hash that of the scene file and every mesh it names).
  std::string scenes;
  std::string db;       ///< the database file, created if missing
  io::PlanSetup setup;  ///< the planning (a config file already applied)
  BuildParams params;
  /// The program version recorded in the run (grasps of two versions never share one).
  std::string version = "unknown";
  /// Set (from any thread) to stop: the planner stops within a second, the objects in flight
  /// are dropped and their claims released. Null: never.
  const std::atomic<bool>* cancel = nullptr;
  /// Called once before planning, with the counts of BuildResult known then.
  std::function<void(const BuildResult&)> on_start;
  /// Called after each object is written, one call at a time, from a worker thread.
  std::function<void(const ObjectProgress&)> on_object;
};

/// Plans every object of request.meshes that is in the shard and not complete for the run
/// (resume) into request.db, params.jobs objects at once sharing the setup's threads, every
/// object with the setup's seed (its grasps equal `grasp plan`'s). An object that fails to
/// load or plan is recorded as failed with its reason. Never prints.
/// @throws io::InputError for bad input (a gripper that does not load, a shard that is not
///         I/N, jobs < 1, no meshes, a database directory that does not exist, a database that
///         cannot be written once planning started: the objects written before stay),
///         std::invalid_argument for planning params the planner rejects, and
///         database::DatabaseError naming the file when the database cannot be opened.
BuildResult BuildDatabase(const BuildRequest& request);

}  // namespace grasp::batch
