#pragma once
/// @file
/// The grasp database: one SQLite file (WAL mode) holding objects, grippers, runs, per-object
/// results and ranked grasps. Records are plain values; JSON columns are opaque text written
/// and read by the apps. The schema is documented in README.md ("Database schema").

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "database/grasp_scores.h"

namespace grasp::database {

/// A database that cannot be opened, is not a grasp database, or a statement that failed.
class DatabaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The schema version written into `meta`; a file with another version is refused.
inline constexpr int kSchemaVersion = 1;

/// An object mesh. Geometry fields are empty when the mesh could not be loaded.
struct ObjectRecord {
  std::string name;          ///< path relative to the input directory, without extension
  std::string path;          ///< the mesh file (absolute)
  std::string content_hash;  ///< SHA-256 of the file's bytes (of the path when unreadable)
  std::optional<int> num_vertices;
  std::optional<int> num_faces;
  std::optional<double> volume;             ///< m^3 (closed meshes; the signed volume otherwise)
  std::optional<Eigen::Vector3d> bbox_min;  ///< axis-aligned box in O, m
  std::optional<Eigen::Vector3d> bbox_max;
};

/// A gripper, identified by the hash of its YAML.
struct GripperRecord {
  std::string name;
  std::string type;  ///< "parallel_jaw" or "multi_finger"
  std::string yaml;  ///< the full gripper, as `grasp plan` writes it
};

/// A run: one planning config (gripper included). Objects planned with the same config hash
/// belong to the same run, across invocations, resumes and shards.
struct RunRecord {
  std::string config_hash;  ///< SHA-256 of the canonical config JSON
  std::string config_json;  ///< every parameter that affects the grasps, and the gripper
  std::string version;      ///< program version that created the run
  std::uint64_t seed = 0;
};

/// A grasp's simulation by `grasp validate` (README.md, "grasp validate" output). It belongs
/// to the grasp: a new result for the object drops it with the grasps.
struct ValidationRecord {
  std::string status;                    ///< "ok", "no_grasp", "unstable", "no_prediction", "blocked"
  bool hold_success = false;             ///< the object stayed in the hand through lift and shake
  std::optional<double> breaking_force;  ///< N; nullopt: no slip up to the push limit
  double predicted_force = 0.0;          ///< N
  std::optional<double> force_ratio;     ///< breaking / predicted
  double max_penetration = 0.0;          ///< m
  std::string validation_json;  ///< the grasp's `validations[]` entry as `grasp validate` writes it
  std::string setup_json;       ///< the object's simulation setup (mass, collision, params)
  std::string validated;        ///< UTC time it was written (ISO 8601); set by the database
};

/// One ranked grasp of an object.
struct GraspRecord {
  int rank = 0;                                             ///< 0 = best
  double score = 0.0;                                       ///< the run's ranking metric
  Eigen::Vector3d p_OG = Eigen::Vector3d::Zero();           ///< gripper origin in O, m
  Eigen::Vector4d q_OG_wxyz = Eigen::Vector4d(1, 0, 0, 0);  ///< gripper orientation in O
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();      ///< z_G in O
  double width = 0.0;                                       ///< m
  long draw = 0;                                            ///< the sampler draw
  int num_contacts = 0;
  std::string contacts_json;  ///< [{position, normal, tangent}, ...]
  GraspScores scores;
  std::string grasp_json;  ///< the grasp exactly as `grasp plan` writes it
  /// Its physics validation (`grasp validate --db`), if one is stored.
  std::optional<ValidationRecord> validation;
};

/// How an object's planning ended.
enum class ResultStatus { kDone, kFailed };

/// "done", "failed".
const char* ToString(ResultStatus status);

/// The outcome of planning one object in one run.
struct ObjectResult {
  ResultStatus status = ResultStatus::kDone;
  std::string reason;     ///< why it failed ("" when done)
  double seconds = 0.0;   ///< planning wall time
  std::string plan_json;  ///< the `grasp plan` document without its grasps ("" when failed early)
  std::vector<GraspRecord> grasps;  ///< by rank
};

/// Everything written for one object in one transaction.
struct ObjectWrite {
  ObjectRecord object;
  ObjectResult result;
};

/// Selects stored results for reading.
struct ResultFilter {
  std::optional<std::string> object;  ///< exact object name
  std::optional<std::int64_t> run;    ///< run id
  int top = 0;                        ///< at most this many grasps per object (0 = all)
  std::optional<double> min_score;    ///< only grasps scoring at least this
  bool include_failed = true;
};

/// A stored result with its object, run and gripper.
struct StoredResult {
  std::int64_t run_id = 0;
  RunRecord run;
  GripperRecord gripper;
  ObjectRecord object;
  ObjectResult result;
  std::string finished;  ///< UTC time the result was written (ISO 8601)
};

/// A run as stored, with its counts.
struct StoredRun {
  std::int64_t id = 0;
  RunRecord run;
  GripperRecord gripper;
  std::string created;  ///< UTC, ISO 8601
  int objects_done = 0;
  int objects_failed = 0;
  long grasps = 0;
};

/// Which stored results a build plans again (Claim).
enum class Replan {
  kNone,    ///< an object with a stored result is complete (resume)
  kFailed,  ///< failed results are planned again (resume, retrying failures)
  kAll,     ///< every stored result is planned again and replaced (no resume)
};

/// How to open a database file.
enum class OpenMode {
  kReadOnly,  ///< the file must exist and be a grasp database
  kCreate,    ///< create it (with the schema) if missing, else as kReadWrite
};

/// An open grasp database. Not thread-safe: one thread at a time (the builder serialises
/// writers).
class GraspDatabase {
 public:
  /// Opens `path`.
  /// @throws DatabaseError naming the file if it cannot be opened or created, is not a SQLite
  ///         file, or is not a grasp database of this schema version.
  GraspDatabase(const std::string& path, OpenMode mode);
  ~GraspDatabase();
  GraspDatabase(const GraspDatabase&) = delete;
  GraspDatabase& operator=(const GraspDatabase&) = delete;

  const std::string& path() const { return path_; }

  /// The id of the gripper with this YAML, inserted if new.
  std::int64_t EnsureGripper(const GripperRecord& gripper);

  /// The id of the run with this config hash, inserted (with `gripper_id`) if new.
  std::int64_t EnsureRun(const RunRecord& run, std::int64_t gripper_id);

  /// The status of the object's result in a run, if one is stored.
  std::optional<ResultStatus> FindResult(std::int64_t run_id, const std::string& object_name,
                                         const std::string& content_hash);

  /// Writes the object (inserted or updated by name and content hash), its result and its
  /// grasps in one transaction, replacing an earlier result of the same run for an object of
  /// that name (also of another content: the mesh file was changed).
  /// @throws DatabaseError if a statement fails (the transaction is rolled back).
  void WriteObject(std::int64_t run_id, const ObjectWrite& write);

  /// Claims an object of a run for this process, so that builds sharing the database split the
  /// work: false when a result is stored for it that `replan` does not replace (one stored
  /// meanwhile, when resuming), or another live process holds a claim on it (a process on this
  /// machine that still runs; on another machine, a claim under a day old). WriteObject ends
  /// the claim.
  /// @throws DatabaseError if a statement fails.
  bool Claim(std::int64_t run_id, const std::string& name, const std::string& content_hash,
             Replan replan);

  /// Stores the validations of a stored result's grasps (by rank), replacing earlier ones of
  /// those grasps, in one transaction.
  /// @throws DatabaseError if the run has no result for the object with this content, a rank
  ///         is not among its grasps, or a statement fails (nothing is written then).
  void WriteValidations(std::int64_t run_id, const std::string& object_name,
                        const std::string& content_hash,
                        const std::vector<std::pair<int, ValidationRecord>>& by_rank);

  /// Checks that this process may write the file (takes and drops the write lock).
  /// @throws DatabaseError naming the file if it cannot.
  void CheckWritable();

  /// Ends this process's claim on an object without a result (e.g. planning was interrupted).
  void Release(std::int64_t run_id, const std::string& name, const std::string& content_hash);

  /// The stored results, ordered by object name and run id, grasps by rank.
  std::vector<StoredResult> ReadResults(const ResultFilter& filter);

  /// The runs, by id.
  std::vector<StoredRun> ReadRuns();

 private:
  struct Connection;
  std::unique_ptr<Connection> connection_;
  std::string path_;
};

}  // namespace grasp::database
