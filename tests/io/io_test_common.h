#pragma once
/// @file
/// Helpers shared by the unit tests of the apps.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.h"
#include "test_common.h"

namespace grasp::io::testing {

/// The message of the InputError that `f` throws, or "(no InputError)" when it returns normally.
/// Any other exception propagates, so that the test fails with it.
template <typename F>
std::string InputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

/// CHECKs that `message` is one line and contains every one of `parts`.
inline void CheckMessage(const std::string& message, const std::vector<std::string>& parts) {
  INFO("message: " << message);
  CHECK(message != "(no InputError)");
  CHECK(message.find('\n') == std::string::npos);
  for (const std::string& part : parts) CHECK_THAT(message, Catch::Contains(part));
}

/// A fresh empty directory under the system temporary directory, removed with its contents at
/// the end of the scope.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    root_ = std::filesystem::temp_directory_path() /
            ("grasp_apps_unit_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /// Path of `name` inside the directory.
  std::string path(const std::string& name) const { return (root_ / name).string(); }
  /// The directory itself.
  std::string root() const { return root_.string(); }
  /// Writes a file and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  /// Names of the entries in the directory, hidden ones included, sorted.
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(root_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path root_;
};

/// The whole contents of a file ("" when it cannot be opened).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace grasp::io::testing
