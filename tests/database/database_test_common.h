#pragma once
/// @file
/// Helpers shared by the database tests.

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace grasp::database::testing {

namespace fs = std::filesystem;

/// A temporary database path, removed (with its WAL files) at the end.
class TempDb {
 public:
  TempDb() {
    static std::atomic<int> counter{0};
    path_ = (fs::temp_directory_path() / ("grasp_db_test_" + std::to_string(::getpid()) + "_" +
                                          std::to_string(counter++) + ".sqlite"))
                .string();
    Remove();
  }
  ~TempDb() { Remove(); }
  const std::string& path() const { return path_; }

 private:
  void Remove() {
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path_ + suffix, ignored);
  }
  std::string path_;
};

}  // namespace grasp::database::testing
