#include "database/grasp_database.h"

#include <unistd.h>

#include <cerrno>
#include <csignal>

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include "database/sha256.h"

namespace grasp::database {

const char* ToString(ResultStatus status) {
  return status == ResultStatus::kDone ? "done" : "failed";
}

namespace {

/// How long a statement waits for another process holding the file, in milliseconds.
constexpr int kBusyTimeoutMs = 10000;

/// The validations table: part of every new file, and added to files made before it when they
/// are opened for writing (the schema version stays 1).
constexpr const char* kValidationsTable = R"sql(
CREATE TABLE IF NOT EXISTS validations(
  grasp_id INTEGER PRIMARY KEY REFERENCES grasps(id) ON DELETE CASCADE,
  status TEXT NOT NULL,
  hold_success INTEGER NOT NULL,
  breaking_force REAL,
  predicted_force REAL NOT NULL,
  force_ratio REAL,
  max_penetration REAL NOT NULL,
  validation_json TEXT NOT NULL,
  setup_json TEXT NOT NULL,
  validated TEXT NOT NULL);
)sql";

constexpr const char* kSchema = R"sql(
CREATE TABLE meta(
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL);
CREATE TABLE objects(
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  path TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  num_vertices INTEGER,
  num_faces INTEGER,
  volume REAL,
  bbox_min_x REAL, bbox_min_y REAL, bbox_min_z REAL,
  bbox_max_x REAL, bbox_max_y REAL, bbox_max_z REAL,
  UNIQUE(name, content_hash));
CREATE TABLE grippers(
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  type TEXT NOT NULL,
  yaml TEXT NOT NULL,
  yaml_hash TEXT NOT NULL UNIQUE);
CREATE TABLE runs(
  id INTEGER PRIMARY KEY,
  config_hash TEXT NOT NULL UNIQUE,
  config_json TEXT NOT NULL,
  version TEXT NOT NULL,
  seed INTEGER NOT NULL,
  gripper_id INTEGER NOT NULL REFERENCES grippers(id),
  created TEXT NOT NULL);
CREATE TABLE results(
  run_id INTEGER NOT NULL REFERENCES runs(id),
  object_id INTEGER NOT NULL REFERENCES objects(id),
  status TEXT NOT NULL CHECK(status IN ('done', 'failed')),
  reason TEXT NOT NULL,
  num_grasps INTEGER NOT NULL,
  best_score REAL,
  seconds REAL NOT NULL,
  plan_json TEXT NOT NULL,
  finished TEXT NOT NULL,
  PRIMARY KEY(run_id, object_id));
CREATE TABLE grasps(
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL,
  object_id INTEGER NOT NULL,
  gripper_id INTEGER NOT NULL REFERENCES grippers(id),
  rank INTEGER NOT NULL,
  score REAL NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL,
  approach_x REAL NOT NULL, approach_y REAL NOT NULL, approach_z REAL NOT NULL,
  width REAL NOT NULL,
  draw INTEGER NOT NULL,
  num_contacts INTEGER NOT NULL,
  contacts_json TEXT NOT NULL,
  status TEXT NOT NULL,
  force_closure INTEGER NOT NULL,
  offset_resistible INTEGER NOT NULL,
  closed INTEGER NOT NULL,
  num_hyperplanes INTEGER NOT NULL,
  epsilon REAL,
  gws_volume REAL,
  min_radius REAL,
  min_radius_exact REAL,
  volume REAL,
  grasp_json TEXT NOT NULL,
  UNIQUE(run_id, object_id, rank),
  FOREIGN KEY(run_id, object_id) REFERENCES results(run_id, object_id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS claims(
  run_id INTEGER NOT NULL,
  name TEXT NOT NULL,
  content_hash TEXT NOT NULL,
  host TEXT NOT NULL,
  pid INTEGER NOT NULL,
  claimed TEXT NOT NULL,
  PRIMARY KEY(run_id, name, content_hash));
CREATE INDEX objects_by_hash ON objects(content_hash);
CREATE INDEX results_by_object ON results(object_id, status);
CREATE INDEX grasps_by_score ON grasps(object_id, run_id, score DESC);
)sql";

/// A prepared statement; Step() returns true while rows come.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw DatabaseError(sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& Bind(int i, const std::string& text) {
    Check(
        sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& Bind(int i, double value) {
    // SQLite stores NaN as NULL
    Check(sqlite3_bind_double(stmt_, i, value));
    return *this;
  }
  Statement& Bind(int i, std::int64_t value) {
    Check(sqlite3_bind_int64(stmt_, i, value));
    return *this;
  }
  Statement& Bind(int i, int value) { return Bind(i, static_cast<std::int64_t>(value)); }
  Statement& Bind(int i, bool value) { return Bind(i, static_cast<std::int64_t>(value)); }
  Statement& BindNull(int i) {
    Check(sqlite3_bind_null(stmt_, i));
    return *this;
  }
  template <typename T>
  Statement& Bind(int i, const std::optional<T>& value) {
    return value ? Bind(i, *value) : BindNull(i);
  }

  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw DatabaseError(sqlite3_errmsg(db_));
  }
  void Run() {
    while (Step()) {
    }
  }
  void Reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  bool IsNull(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }
  std::string Text(int i) const {
    const unsigned char* text = sqlite3_column_text(stmt_, i);
    return text ? std::string(reinterpret_cast<const char*>(text),
                              static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
                : std::string();
  }
  double Double(int i) const {
    return IsNull(i) ? std::numeric_limits<double>::quiet_NaN() : sqlite3_column_double(stmt_, i);
  }
  std::int64_t Int(int i) const { return sqlite3_column_int64(stmt_, i); }
  std::optional<double> OptionalDouble(int i) const {
    return IsNull(i) ? std::nullopt : std::optional<double>(Double(i));
  }
  void Read(int i, std::string* value) const { *value = Text(i); }
  void Read(int i, double* value) const { *value = Double(i); }
  void Read(int i, int* value) const { *value = static_cast<int>(Int(i)); }
  void Read(int i, bool* value) const { *value = Int(i) != 0; }
  std::optional<int> OptionalInt(int i) const {
    return IsNull(i) ? std::nullopt : std::optional<int>(static_cast<int>(Int(i)));
  }

 private:
  void Check(int rc) {
    if (rc != SQLITE_OK) throw DatabaseError(sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

void Exec(sqlite3* db, const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : sqlite3_errmsg(db);
    sqlite3_free(error);
    throw DatabaseError(message);
  }
}

/// Whether the file has this table (files from before a table was added may not).
bool HasTable(sqlite3* db, const char* name) {
  Statement find(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1");
  find.Bind(1, std::string(name));
  return find.Step();
}

/// Binds a validation to the columns ?2 to ?10 of an insert into `validations`.
void BindValidation(Statement* insert, const ValidationRecord& v) {
  insert->Bind(2, v.status).Bind(3, v.hold_success).Bind(4, v.breaking_force);
  insert->Bind(5, v.predicted_force).Bind(6, v.force_ratio).Bind(7, v.max_penetration);
  insert->Bind(8, v.validation_json).Bind(9, v.setup_json);
}

constexpr const char* kInsertValidation =
    "INSERT OR REPLACE INTO validations(grasp_id, status, hold_success, breaking_force, "
    "predicted_force, force_ratio, max_penetration, validation_json, setup_json, validated) "
    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))";

/// Switches the file to WAL. The switch needs the file to itself, and SQLite reports a
/// concurrent reader as busy without calling the busy handler, so retry for up to `timeout`.
void EnableWal(sqlite3* db, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto pause = std::chrono::milliseconds(1);
  while (true) {
    const int rc = sqlite3_exec(db, "PRAGMA journal_mode = WAL", nullptr, nullptr, nullptr);
    if (rc == SQLITE_OK) return;
    if ((rc & 0xff) != SQLITE_BUSY && (rc & 0xff) != SQLITE_LOCKED) {
      throw DatabaseError(sqlite3_errmsg(db));
    }
    if (std::chrono::steady_clock::now() >= deadline) throw DatabaseError(sqlite3_errmsg(db));
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::milliseconds(50));
  }
}

/// A file path for an SQLite URI: '%', '?' and '#' percent-encoded.
std::string UriPath(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == '%') {
      out += "%25";
    } else if (c == '?') {
      out += "%3f";
    } else if (c == '#') {
      out += "%23";
    } else {
      out += c;
    }
  }
  return out;
}

/// This machine's name ("" when unknown).
std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "";
  return name;
}

/// True when the process `pid` is running on this machine.
bool Alive(std::int64_t pid) {
  return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

std::optional<Eigen::Vector3d> ReadVector(const Statement& s, int first) {
  if (s.IsNull(first)) return std::nullopt;
  return Eigen::Vector3d(s.Double(first), s.Double(first + 1), s.Double(first + 2));
}

}  // namespace

struct GraspDatabase::Connection {
  sqlite3* db = nullptr;
  ~Connection() { sqlite3_close_v2(db); }
};

GraspDatabase::GraspDatabase(const std::string& path, OpenMode mode)
    : connection_(std::make_unique<Connection>()), path_(path) {
  const std::string where = "database '" + path + "': ";
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (mode == OpenMode::kReadOnly && !exists) throw DatabaseError(where + "no such file");
  if (exists && std::filesystem::is_directory(path, ec)) {
    throw DatabaseError(where + "is a directory");
  }
  // a database in a directory this process cannot write is opened immutable: WAL readers
  // otherwise need to create its -shm file (and so is one whose -shm cannot be opened)
  const std::string absolute = std::filesystem::absolute(path, ec).string();
  const std::string directory = std::filesystem::path(absolute).parent_path().string();
  bool immutable = mode == OpenMode::kReadOnly && ::access(directory.c_str(), W_OK) != 0;
  const int flags = (mode == OpenMode::kReadOnly ? SQLITE_OPEN_READONLY
                                                 : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
                    SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX;
  auto open = [&] {
    sqlite3_close_v2(connection_->db);
    connection_->db = nullptr;
    const std::string uri = "file:" + UriPath(absolute) + (immutable ? "?immutable=1" : "");
    if (sqlite3_open_v2(uri.c_str(), &connection_->db, flags, nullptr) != SQLITE_OK) {
      throw DatabaseError(where + "cannot open (" + sqlite3_errmsg(connection_->db) + ")");
    }
    sqlite3_extended_result_codes(connection_->db, 1);
    sqlite3_busy_timeout(connection_->db, kBusyTimeoutMs);
  };
  open();
  if (mode == OpenMode::kReadOnly && !immutable) {
    // the first read opens the -shm of a WAL database
    sqlite3_stmt* probe = nullptr;
    int rc = sqlite3_prepare_v2(connection_->db, "SELECT count(*) FROM sqlite_master", -1, &probe,
                                nullptr);
    if (rc == SQLITE_OK) rc = sqlite3_step(probe);
    sqlite3_finalize(probe);
    if ((rc & 0xff) == SQLITE_CANTOPEN || (rc & 0xff) == SQLITE_READONLY) {
      immutable = true;
      open();
    }
  }
  sqlite3* db = connection_->db;
  try {
    // a file that is not SQLite fails on its first read
    bool empty = false;
    {
      Statement tables(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
      tables.Step();
      empty = tables.Int(0) == 0;
    }
    if (empty && mode == OpenMode::kReadOnly) throw DatabaseError("is not a grasp database");
    // the schema version, before anything is changed in a file that is not ours
    if (!empty) {
      // (scoped: a live statement holds a read transaction)
      Statement version(db, "SELECT value FROM meta WHERE key = 'schema_version'");
      if (!version.Step()) throw DatabaseError("is not a grasp database");
      if (version.Text(0) != std::to_string(kSchemaVersion)) {
        throw DatabaseError("has schema version " + version.Text(0) + ", this program reads " +
                            std::to_string(kSchemaVersion));
      }
    }
    if (mode != OpenMode::kReadOnly) {
      // WAL: readers do not block the writer, and a killed writer loses only its open
      // transaction
      EnableWal(db, std::chrono::milliseconds(kBusyTimeoutMs));
      Exec(db, "PRAGMA synchronous = NORMAL");
    }
    Exec(db, "PRAGMA foreign_keys = ON");
    if (empty) {
      // another process may create the schema first: look again under the write lock
      Exec(db, "BEGIN IMMEDIATE");
      bool still_empty = false;
      {
        Statement tables(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
        tables.Step();
        still_empty = tables.Int(0) == 0;
      }
      if (still_empty) {
        Exec(db, kSchema);
        Exec(db, kValidationsTable);
        Statement meta(db,
                       "INSERT INTO meta(key, value) VALUES ('format', 'grasp-database'), "
                       "('schema_version', ?1)");
        meta.Bind(1, std::to_string(kSchemaVersion)).Run();
      }
      Exec(db, "COMMIT");
      if (!still_empty) {
        Statement version(db, "SELECT value FROM meta WHERE key = 'schema_version'");
        if (!version.Step() || version.Text(0) != std::to_string(kSchemaVersion)) {
          throw DatabaseError("is not a grasp database of schema version " +
                              std::to_string(kSchemaVersion));
        }
      }
    } else if (mode != OpenMode::kReadOnly) {
      // claims came with this program: add them to files made before
      Exec(db,
           "CREATE TABLE IF NOT EXISTS claims(run_id INTEGER NOT NULL, name TEXT NOT NULL, "
           "content_hash TEXT NOT NULL, host TEXT NOT NULL, pid INTEGER NOT NULL, claimed TEXT "
           "NOT NULL, PRIMARY KEY(run_id, name, content_hash))");
      Exec(db, kValidationsTable);
    }
  } catch (const DatabaseError& e) {
    const std::string message = e.what();
    // SQLite says "no such table: meta" for another SQLite file, and "file is not a database"
    if (message.rfind("no such table", 0) == 0)
      throw DatabaseError(where + "is not a grasp database");
    throw DatabaseError(where + message);
  }
}

GraspDatabase::~GraspDatabase() = default;

std::int64_t GraspDatabase::EnsureGripper(const GripperRecord& gripper) {
  sqlite3* db = connection_->db;
  const std::string hash = Sha256Hex(gripper.yaml);
  Statement insert(db,
                   "INSERT OR IGNORE INTO grippers(name, type, yaml, yaml_hash) "
                   "VALUES (?1, ?2, ?3, ?4)");
  insert.Bind(1, gripper.name).Bind(2, gripper.type).Bind(3, gripper.yaml).Bind(4, hash).Run();
  Statement find(db, "SELECT id FROM grippers WHERE yaml_hash = ?1");
  find.Bind(1, hash);
  if (!find.Step()) throw DatabaseError("database '" + path_ + "': gripper not stored");
  return find.Int(0);
}

std::int64_t GraspDatabase::EnsureRun(const RunRecord& run, std::int64_t gripper_id) {
  sqlite3* db = connection_->db;
  Statement insert(db,
                   "INSERT OR IGNORE INTO runs(config_hash, config_json, version, seed, "
                   "gripper_id, created) VALUES (?1, ?2, ?3, ?4, ?5, "
                   "strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
  insert.Bind(1, run.config_hash)
      .Bind(2, run.config_json)
      .Bind(3, run.version)
      .Bind(4, static_cast<std::int64_t>(run.seed))
      .Bind(5, gripper_id)
      .Run();
  Statement find(db, "SELECT id FROM runs WHERE config_hash = ?1");
  find.Bind(1, run.config_hash);
  if (!find.Step()) throw DatabaseError("database '" + path_ + "': run not stored");
  return find.Int(0);
}

std::optional<ResultStatus> GraspDatabase::FindResult(std::int64_t run_id,
                                                      const std::string& object_name,
                                                      const std::string& content_hash) {
  Statement find(connection_->db,
                 "SELECT r.status FROM results r JOIN objects o ON o.id = r.object_id "
                 "WHERE r.run_id = ?1 AND o.name = ?2 AND o.content_hash = ?3");
  find.Bind(1, run_id).Bind(2, object_name).Bind(3, content_hash);
  if (!find.Step()) return std::nullopt;
  return find.Text(0) == "done" ? ResultStatus::kDone : ResultStatus::kFailed;
}

void GraspDatabase::WriteObject(std::int64_t run_id, const ObjectWrite& write) {
  sqlite3* db = connection_->db;
  const ObjectRecord& o = write.object;
  const ObjectResult& r = write.result;
  Exec(db, "BEGIN IMMEDIATE");
  try {
    // the object, updated in place when it is known
    Statement upsert(db,
                     "INSERT INTO objects(name, path, content_hash, num_vertices, num_faces, "
                     "volume, bbox_min_x, bbox_min_y, bbox_min_z, bbox_max_x, bbox_max_y, "
                     "bbox_max_z) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12) "
                     "ON CONFLICT(name, content_hash) DO UPDATE SET path = excluded.path, "
                     "num_vertices = excluded.num_vertices, num_faces = excluded.num_faces, "
                     "volume = excluded.volume, bbox_min_x = excluded.bbox_min_x, "
                     "bbox_min_y = excluded.bbox_min_y, bbox_min_z = excluded.bbox_min_z, "
                     "bbox_max_x = excluded.bbox_max_x, bbox_max_y = excluded.bbox_max_y, "
                     "bbox_max_z = excluded.bbox_max_z");
    upsert.Bind(1, o.name).Bind(2, o.path).Bind(3, o.content_hash);
    upsert.Bind(4, o.num_vertices).Bind(5, o.num_faces).Bind(6, o.volume);
    for (int k = 0; k < 3; ++k) {
      upsert.Bind(7 + k, o.bbox_min ? std::optional<double>((*o.bbox_min)(k)) : std::nullopt);
      upsert.Bind(10 + k, o.bbox_max ? std::optional<double>((*o.bbox_max)(k)) : std::nullopt);
    }
    upsert.Run();
    Statement find(db, "SELECT id FROM objects WHERE name = ?1 AND content_hash = ?2");
    find.Bind(1, o.name).Bind(2, o.content_hash);
    if (!find.Step()) throw DatabaseError("object not stored");
    const std::int64_t object_id = find.Int(0);
    Statement gripper(db, "SELECT gripper_id FROM runs WHERE id = ?1");
    gripper.Bind(1, run_id);
    if (!gripper.Step()) throw DatabaseError("no run " + std::to_string(run_id));
    const std::int64_t gripper_id = gripper.Int(0);

    // the result replaces an earlier one of the same run, also one of an earlier version of
    // the mesh (same name, other content)
    Statement drop_grasps(db,
                          "DELETE FROM grasps WHERE run_id = ?1 AND object_id IN (SELECT id FROM "
                          "objects WHERE name = ?2)");
    drop_grasps.Bind(1, run_id).Bind(2, o.name).Run();
    Statement drop_result(db,
                          "DELETE FROM results WHERE run_id = ?1 AND object_id IN (SELECT id "
                          "FROM objects WHERE name = ?2)");
    drop_result.Bind(1, run_id).Bind(2, o.name).Run();
    Statement result(db,
                     "INSERT INTO results(run_id, object_id, status, reason, num_grasps, "
                     "best_score, seconds, plan_json, finished) VALUES (?1, ?2, ?3, ?4, ?5, ?6, "
                     "?7, ?8, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))");
    result.Bind(1, run_id).Bind(2, object_id).Bind(3, std::string(ToString(r.status)));
    result.Bind(4, r.reason).Bind(5, static_cast<int>(r.grasps.size()));
    result.Bind(6, r.grasps.empty() ? std::nullopt : std::optional<double>(r.grasps[0].score));
    result.Bind(7, r.seconds).Bind(8, r.plan_json).Run();

    // the grasps; the scores' columns by name
    std::string score_columns, score_values;
    int next = 21;
    GraspScores{}.ForEach([&](const char* name, const auto&) {
      score_columns += std::string(", ") + name;
      score_values += ", ?" + std::to_string(next++);
    });
    const std::string insert =
        "INSERT INTO grasps(run_id, object_id, gripper_id, rank, score, x, y, z, qw, qx, qy, "
        "qz, width, num_contacts, contacts_json, grasp_json, approach_x, approach_y, "
        "approach_z, draw" +
        score_columns +
        ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, "
        "?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20" +
        score_values + ")";
    Statement grasp(db, insert.c_str());
    for (const GraspRecord& g : r.grasps) {
      grasp.Reset();
      grasp.Bind(1, run_id).Bind(2, object_id).Bind(3, gripper_id).Bind(4, g.rank);
      grasp.Bind(5, g.score);
      for (int k = 0; k < 3; ++k) grasp.Bind(6 + k, g.p_OG(k));
      for (int k = 0; k < 4; ++k) grasp.Bind(9 + k, g.q_OG_wxyz(k));
      grasp.Bind(13, g.width).Bind(14, g.num_contacts).Bind(15, g.contacts_json);
      grasp.Bind(16, g.grasp_json);
      for (int k = 0; k < 3; ++k) grasp.Bind(17 + k, g.approach(k));
      grasp.Bind(20, static_cast<std::int64_t>(g.draw));
      int column = 21;
      g.scores.ForEach([&](const char*, const auto& value) { grasp.Bind(column++, value); });
      grasp.Run();
      if (g.validation) {
        // (a merge carries the validations of its sources)
        Statement validation(db, kInsertValidation);
        validation.Bind(1, static_cast<std::int64_t>(sqlite3_last_insert_rowid(db)));
        BindValidation(&validation, *g.validation);
        validation.Run();
      }
    }
    // the object's claim, if any, ends with its result
    Statement release(db, "DELETE FROM claims WHERE run_id = ?1 AND name = ?2");
    release.Bind(1, run_id).Bind(2, o.name).Run();
    Exec(db, "COMMIT");
  } catch (const DatabaseError& e) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw DatabaseError("database '" + path_ + "': writing '" + o.name + "': " + e.what());
  }
}

void GraspDatabase::WriteValidations(
    std::int64_t run_id, const std::string& object_name, const std::string& content_hash,
    const std::vector<std::pair<int, ValidationRecord>>& by_rank) {
  sqlite3* db = connection_->db;
  Exec(db, "BEGIN IMMEDIATE");
  try {
    Statement find(db,
                   "SELECT o.id FROM results r JOIN objects o ON o.id = r.object_id WHERE "
                   "r.run_id = ?1 AND o.name = ?2 AND o.content_hash = ?3");
    find.Bind(1, run_id).Bind(2, object_name).Bind(3, content_hash);
    if (!find.Step()) {
      throw DatabaseError("run " + std::to_string(run_id) + " has no result for this mesh");
    }
    const std::int64_t object_id = find.Int(0);
    Statement grasp(db, "SELECT id FROM grasps WHERE run_id = ?1 AND object_id = ?2 AND rank = ?3");
    Statement insert(db, kInsertValidation);
    for (const auto& [rank, validation] : by_rank) {
      grasp.Reset();
      grasp.Bind(1, run_id).Bind(2, object_id).Bind(3, rank);
      if (!grasp.Step()) throw DatabaseError("no grasp of rank " + std::to_string(rank));
      insert.Reset();
      insert.Bind(1, grasp.Int(0));
      BindValidation(&insert, validation);
      insert.Run();
    }
    Exec(db, "COMMIT");
  } catch (const DatabaseError& e) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw DatabaseError("database '" + path_ + "': validations of '" + object_name +
                        "': " + e.what());
  }
}

void GraspDatabase::CheckWritable() {
  sqlite3* db = connection_->db;
  try {
    Exec(db, "BEGIN IMMEDIATE");
    // (an empty write transaction does not touch the file: write for real, then roll back)
    Exec(db, "DELETE FROM claims WHERE 0");
    Exec(db, "ROLLBACK");
  } catch (const DatabaseError& e) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw DatabaseError("database '" + path_ + "': cannot write: " + e.what());
  }
}

bool GraspDatabase::Claim(std::int64_t run_id, const std::string& name,
                          const std::string& content_hash, bool retry_failed) {
  sqlite3* db = connection_->db;
  const std::string host = HostName();
  Exec(db, "BEGIN IMMEDIATE");
  try {
    // done meanwhile (or failed, unless failures are planned again)?
    const std::optional<ResultStatus> status = FindResult(run_id, name, content_hash);
    bool free = !(status && (*status == ResultStatus::kDone || !retry_failed));
    // claimed by a live process (on another machine: within a day)
    Statement existing(db,
                       "SELECT host, pid, julianday('now') - julianday(claimed) FROM claims "
                       "WHERE run_id = ?1 AND name = ?2 AND content_hash = ?3");
    existing.Bind(1, run_id).Bind(2, name).Bind(3, content_hash);
    if (free && existing.Step()) {
      const bool mine = existing.Text(0) == host && existing.Int(1) == ::getpid();
      const bool live =
          existing.Text(0) == host ? Alive(existing.Int(1)) : existing.Double(2) < 1.0;
      free = mine || !live;
    }
    existing.Reset();
    if (free) {
      Statement claim(db,
                      "INSERT OR REPLACE INTO claims(run_id, name, content_hash, host, pid, "
                      "claimed) VALUES (?1, ?2, ?3, ?4, ?5, strftime('%Y-%m-%dT%H:%M:%SZ', "
                      "'now'))");
      claim.Bind(1, run_id).Bind(2, name).Bind(3, content_hash).Bind(4, host);
      claim.Bind(5, static_cast<std::int64_t>(::getpid())).Run();
    }
    Exec(db, "COMMIT");
    return free;
  } catch (const DatabaseError& e) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw DatabaseError("database '" + path_ + "': claiming '" + name + "': " + e.what());
  }
}

void GraspDatabase::Release(std::int64_t run_id, const std::string& name,
                            const std::string& content_hash) {
  Statement release(connection_->db,
                    "DELETE FROM claims WHERE run_id = ?1 AND name = ?2 AND content_hash = ?3 "
                    "AND pid = ?4");
  release.Bind(1, run_id).Bind(2, name).Bind(3, content_hash);
  release.Bind(4, static_cast<std::int64_t>(::getpid())).Run();
}

std::vector<StoredResult> GraspDatabase::ReadResults(const ResultFilter& filter) {
  sqlite3* db = connection_->db;
  Statement results(
      db,
      "SELECT r.run_id, r.object_id, r.status, r.reason, r.seconds, r.plan_json, r.finished, "
      "o.name, o.path, o.content_hash, o.num_vertices, o.num_faces, o.volume, o.bbox_min_x, "
      "o.bbox_min_y, o.bbox_min_z, o.bbox_max_x, o.bbox_max_y, o.bbox_max_z, u.config_hash, "
      "u.config_json, u.version, u.seed, g.name, g.type, g.yaml FROM results r "
      "JOIN objects o ON o.id = r.object_id JOIN runs u ON u.id = r.run_id "
      "JOIN grippers g ON g.id = u.gripper_id "
      "WHERE (?1 IS NULL OR o.name = ?1) AND (?2 IS NULL OR r.run_id = ?2) "
      "AND (?3 OR r.status = 'done') ORDER BY o.name, o.content_hash, r.run_id");
  results.Bind(1, filter.object).Bind(2, filter.run).Bind(3, filter.include_failed);
  std::string score_columns;
  GraspScores{}.ForEach(
      [&](const char* name, const auto&) { score_columns += std::string(", a.") + name; });
  // each grasp's validation (NULLs in files from before the table)
  const bool validations = HasTable(db, "validations");
  std::string validation_columns;
  for (const char* name : {"status", "hold_success", "breaking_force", "predicted_force",
                           "force_ratio", "max_penetration", "validation_json", "setup_json",
                           "validated"}) {
    validation_columns += validations ? std::string(", v.") + name : std::string(", NULL");
  }
  const std::string select =
      "SELECT a.rank, a.score, a.x, a.y, a.z, a.qw, a.qx, a.qy, a.qz, a.width, a.num_contacts, "
      "a.contacts_json, a.grasp_json, a.approach_x, a.approach_y, a.approach_z, a.draw" +
      score_columns + validation_columns + " FROM grasps a " +
      (validations ? "LEFT JOIN validations v ON v.grasp_id = a.id " : "") +
      "WHERE a.run_id = ?1 AND a.object_id = ?2 AND (?3 IS NULL OR a.score >= ?3) "
      "ORDER BY a.rank LIMIT ?4";
  Statement grasps(db, select.c_str());
  std::vector<StoredResult> out;
  while (results.Step()) {
    StoredResult s;
    s.run_id = results.Int(0);
    const std::int64_t object_id = results.Int(1);
    s.result.status = results.Text(2) == "done" ? ResultStatus::kDone : ResultStatus::kFailed;
    s.result.reason = results.Text(3);
    s.result.seconds = results.Double(4);
    s.result.plan_json = results.Text(5);
    s.finished = results.Text(6);
    s.object.name = results.Text(7);
    s.object.path = results.Text(8);
    s.object.content_hash = results.Text(9);
    s.object.num_vertices = results.OptionalInt(10);
    s.object.num_faces = results.OptionalInt(11);
    s.object.volume = results.OptionalDouble(12);
    s.object.bbox_min = ReadVector(results, 13);
    s.object.bbox_max = ReadVector(results, 16);
    s.run.config_hash = results.Text(19);
    s.run.config_json = results.Text(20);
    s.run.version = results.Text(21);
    s.run.seed = static_cast<std::uint64_t>(results.Int(22));
    s.gripper.name = results.Text(23);
    s.gripper.type = results.Text(24);
    s.gripper.yaml = results.Text(25);

    grasps.Reset();
    grasps.Bind(1, s.run_id).Bind(2, object_id).Bind(3, filter.min_score);
    grasps.Bind(4, static_cast<std::int64_t>(filter.top > 0 ? filter.top : -1));
    while (grasps.Step()) {
      GraspRecord g;
      g.rank = static_cast<int>(grasps.Int(0));
      g.score = grasps.Double(1);
      g.p_OG = Eigen::Vector3d(grasps.Double(2), grasps.Double(3), grasps.Double(4));
      g.q_OG_wxyz =
          Eigen::Vector4d(grasps.Double(5), grasps.Double(6), grasps.Double(7), grasps.Double(8));
      g.width = grasps.Double(9);
      g.num_contacts = static_cast<int>(grasps.Int(10));
      g.contacts_json = grasps.Text(11);
      g.grasp_json = grasps.Text(12);
      g.approach = Eigen::Vector3d(grasps.Double(13), grasps.Double(14), grasps.Double(15));
      g.draw = static_cast<long>(grasps.Int(16));
      int column = 17;
      g.scores.ForEach([&](const char*, auto& value) { grasps.Read(column++, &value); });
      if (!grasps.IsNull(column)) {
        ValidationRecord v;
        v.status = grasps.Text(column);
        v.hold_success = grasps.Int(column + 1) != 0;
        v.breaking_force = grasps.OptionalDouble(column + 2);
        v.predicted_force = grasps.Double(column + 3);
        v.force_ratio = grasps.OptionalDouble(column + 4);
        v.max_penetration = grasps.Double(column + 5);
        v.validation_json = grasps.Text(column + 6);
        v.setup_json = grasps.Text(column + 7);
        v.validated = grasps.Text(column + 8);
        g.validation = std::move(v);
      }
      s.result.grasps.push_back(std::move(g));
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<StoredRun> GraspDatabase::ReadRuns() {
  Statement runs(connection_->db,
                 "SELECT u.id, u.config_hash, u.config_json, u.version, u.seed, u.created, "
                 "g.name, g.type, g.yaml, "
                 "(SELECT count(*) FROM results r WHERE r.run_id = u.id AND r.status = 'done'), "
                 "(SELECT count(*) FROM results r WHERE r.run_id = u.id AND r.status = 'failed'), "
                 "(SELECT count(*) FROM grasps a WHERE a.run_id = u.id) "
                 "FROM runs u JOIN grippers g ON g.id = u.gripper_id ORDER BY u.id");
  std::vector<StoredRun> out;
  while (runs.Step()) {
    StoredRun r;
    r.id = runs.Int(0);
    r.run.config_hash = runs.Text(1);
    r.run.config_json = runs.Text(2);
    r.run.version = runs.Text(3);
    r.run.seed = static_cast<std::uint64_t>(runs.Int(4));
    r.created = runs.Text(5);
    r.gripper.name = runs.Text(6);
    r.gripper.type = runs.Text(7);
    r.gripper.yaml = runs.Text(8);
    r.objects_done = static_cast<int>(runs.Int(9));
    r.objects_failed = static_cast<int>(runs.Int(10));
    r.grasps = runs.Int(11);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace grasp::database
