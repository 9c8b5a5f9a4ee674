#include "database/merge.h"

#include <unistd.h>

#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "database/grasp_database.h"

namespace grasp::database {
namespace fs = std::filesystem;

int MergeDatabases(const std::string& out, const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw DatabaseError("no input database given");
  std::error_code ec;
  if (fs::exists(out, ec)) throw DatabaseError("'" + out + "' exists: merge writes a new database");
  const fs::path directory = fs::path(out).has_parent_path() ? fs::path(out).parent_path() : ".";
  if (out.empty() || !fs::is_directory(directory, ec)) {
    throw DatabaseError("OUT '" + out + "': directory '" + directory.string() + "' does not exist");
  }
  // every input opened first, so that a bad one fails before anything is written
  std::vector<std::unique_ptr<GraspDatabase>> sources;
  std::set<std::string> seen;
  for (const std::string& in : inputs) {
    const std::string key = fs::weakly_canonical(in, ec).string();
    if (!seen.insert(key).second) throw DatabaseError("'" + in + "' is given twice");
    if (key == fs::weakly_canonical(out, ec).string()) {
      throw DatabaseError("'" + in + "' is also the output");
    }
    sources.push_back(std::make_unique<GraspDatabase>(in, OpenMode::kReadOnly));
  }
  const std::string temporary = out + ".tmp-" + std::to_string(::getpid());
  struct Cleanup {
    std::string path;
    ~Cleanup() {
      if (path.empty()) return;
      std::error_code ignored;
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix, ignored);
    }
  } cleanup{temporary};
  int copied = 0;
  {
    GraspDatabase merged(temporary, OpenMode::kCreate);
    for (auto& source : sources) {
      std::map<std::int64_t, std::int64_t> run_ids;  // source run id -> merged run id
      for (const StoredRun& r : source->ReadRuns()) {
        run_ids[r.id] = merged.EnsureRun(r.run, merged.EnsureGripper(r.gripper));
      }
      for (const StoredResult& r : source->ReadResults({})) {
        const std::int64_t run_id = run_ids.at(r.run_id);
        if (merged.FindResult(run_id, r.object.name, r.object.content_hash)) continue;
        merged.WriteObject(run_id, {r.object, r.result});
        ++copied;
      }
    }
  }
  fs::rename(temporary, out, ec);
  if (ec) throw DatabaseError("'" + out + "': cannot create (" + ec.message() + ")");
  cleanup.path.clear();
  return copied;
}

}  // namespace grasp::database
