#include "database/grasp_database.h"

#include <unistd.h>

#include <sqlite3.h>

#include <filesystem>

#include "database/grasp_database_schema.h"
#include "database/sqlite_statement.h"

namespace grasp::database {

using internal::Exec;
using internal::kBusyTimeoutMs;

const char* ToString(ResultStatus status) {
  return status == ResultStatus::kDone ? "done" : "failed";
}

namespace {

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

}  // namespace

GraspDatabase::GraspDatabase(const std::string& path, OpenMode mode)
    : connection_(std::make_unique<Connection>()), path_(path) {
  const std::string where = "database '" + path + "': ";
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (mode == OpenMode::kReadOnly && !exists) throw DatabaseError(where + "no such file");
  if (exists && std::filesystem::is_directory(path, ec)) {
    throw DatabaseError(where + "is a directory");
  }
  // SQLite's read of a FIFO blocks forever (issue 25); a device is no database either
  if (exists && !std::filesystem::is_regular_file(path, ec)) {
    throw DatabaseError(where + "is not a regular file (a FIFO, a device or a socket)");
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
  try {
    internal::PrepareSchema(connection_->db, mode);
  } catch (const DatabaseError& e) {
    const std::string message = e.what();
    // SQLite says "no such table: meta" for another SQLite file, and "file is not a database"
    if (message.rfind("no such table", 0) == 0)
      throw DatabaseError(where + "is not a grasp database");
    throw DatabaseError(where + message);
  }
}

GraspDatabase::~GraspDatabase() = default;

void GraspDatabase::CheckWritable() {
  sqlite3* db = connection_->db;
  try {
    Exec(db, "BEGIN IMMEDIATE");
    // (an empty write transaction does not touch the file: write for real, then roll back)
    Exec(db, "DELETE FROM claims WHERE 0");
    Exec(db, "ROLLBACK");
  } catch (const DatabaseError& e) {
    internal::Rollback(db);
    throw DatabaseError("database '" + path_ + "': cannot write: " + e.what());
  }
}

}  // namespace grasp::database
