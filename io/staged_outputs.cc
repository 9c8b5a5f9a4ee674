#include "io/staged_outputs.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "io/input_error.h"

namespace grasp::io {
namespace fs = std::filesystem;

StagedOutputs::~StagedOutputs() {
  for (const Entry& entry : entries_) {
    std::error_code ignored;
    fs::remove(entry.temporary, ignored);
  }
}

void StagedOutputs::Stage(const std::string& path, const std::string& contents) {
  // targets that would make Commit fail half-way are refused before anything is renamed
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw InputError("output file '" + path + "' is a directory");
  }
  const fs::path canonical = fs::weakly_canonical(path, error);
  for (const Entry& entry : entries_) {
    if (fs::weakly_canonical(entry.target, error) == canonical) {
      throw InputError("output file '" + path + "' would be written twice");
    }
  }
  // a hidden name in the target's directory, unique per process and file
  const fs::path target(path);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string name = "." + target.filename().string() + ".tmp." + std::to_string(::getpid()) +
                           "." + std::to_string(entries_.size());
  const std::string temporary = (directory / name).string();
  entries_.push_back({path, temporary});
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw InputError("cannot write output file '" + path + "': " + std::strerror(errno));
  }
  out << contents;
  out.close();
  if (!out) throw InputError("cannot write output file '" + path + "' (disk full?)");
}

std::vector<std::string> StagedOutputs::Targets() const {
  std::vector<std::string> targets;
  for (const Entry& entry : entries_) targets.push_back(entry.target);
  return targets;
}

void StagedOutputs::Commit() {
  // a target that became a directory since Stage fails before any file is renamed
  for (const Entry& entry : entries_) {
    std::error_code error;
    if (fs::is_directory(entry.target, error)) {
      throw InputError("cannot create output file '" + entry.target + "': it is a directory");
    }
  }
  while (!entries_.empty()) {
    const Entry entry = entries_.front();
    std::error_code error;
    fs::rename(entry.temporary, entry.target, error);
    if (error) {
      throw InputError("cannot create output file '" + entry.target + "': " + error.message());
    }
    entries_.erase(entries_.begin());
  }
}

void CheckOutputPath(const std::string& path, const std::string& option) {
  if (path.empty()) throw InputError(option + ": the file name is empty");
  std::error_code error;
  const fs::path target(path);
  if (fs::is_directory(target, error)) {
    throw InputError(option + " '" + path + "' is a directory");
  }
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(directory, error)) {
    throw InputError(option + " '" + path + "': directory '" + directory.string() +
                     "' does not exist");
  }
  // writable: a file can be made there (as Stage will), tried now rather than after the work
  const fs::path probe =
      directory / ("." + target.filename().string() + ".probe." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    throw InputError(option + " '" + path + "': cannot write in directory '" + directory.string() +
                     "' (" + std::strerror(errno) + ")");
  }
  ::close(fd);
  fs::remove(probe, error);
}

void WriteTextOutput(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text << std::flush;
    return;
  }
  StagedOutputs outputs;
  outputs.Stage(path, text);
  outputs.Commit();
}

void CheckNotAnInput(const std::string& path, const std::string& option,
                     const std::vector<std::pair<std::string, std::string>>& inputs) {
  std::error_code error;
  const fs::path output = fs::weakly_canonical(path, error);
  for (const auto& [input, what] : inputs) {
    if (input.empty()) continue;
    std::error_code ec;
    const bool same = fs::exists(path, ec) && fs::exists(input, ec)
                          ? fs::equivalent(path, input, ec)
                          : fs::weakly_canonical(input, ec) == output;
    if (same) throw InputError(option + " '" + path + "' is also an input (" + what + ")");
  }
}

StagedDirectory::StagedDirectory(const std::string& target, const StagedDirectoryParams& params)
    : params_(params) {
  const std::string& option = params.option;
  if (target.empty()) throw InputError(option + ": the directory name is empty");
  std::error_code error;
  fs::path path(target);
  if (path.filename().empty()) path = path.parent_path();  // "dir/"
  target_ = path.string();
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, error)) {
    throw InputError(option + " '" + target + "': directory '" + parent.string() +
                     "' does not exist");
  }
  if (fs::exists(path, error)) {
    if (!fs::is_directory(path, error)) {
      throw InputError(option + " '" + target + "' exists and is not a directory");
    }
    const bool replaceable = params.replaceable && params.replaceable(path.string());
    if (!fs::is_empty(path, error) && !replaceable) {
      throw InputError(
          option + " '" + target + "' is a directory that holds " +
          (params.holds_what.empty() ? std::string("files") : "no " + params.holds_what) +
          " (choose an empty or new one)");
    }
  }
  const fs::path staging =
      parent / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  fs::remove_all(staging, error);
  if (!fs::create_directory(staging, error)) {
    throw InputError(option + " '" + target + "': cannot create a directory in '" +
                     parent.string() + "': " + error.message());
  }
  staging_ = staging.string();
}

StagedDirectory::~StagedDirectory() {
  std::error_code ignored;
  if (!staging_.empty()) fs::remove_all(staging_, ignored);
}

void StagedDirectory::Write(const std::string& relative, const std::string& contents) {
  const fs::path path = fs::path(staging_) / relative;
  std::error_code error;
  fs::create_directories(path.parent_path(), error);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  out.close();
  if (!out) {
    throw InputError("cannot write '" + (fs::path(target_) / relative).string() + "' (disk full?)");
  }
}

void StagedDirectory::Commit() {
  std::error_code error;
  fs::path old;
  if (fs::exists(target_, error)) {
    old = staging_ + ".old";
    fs::remove_all(old, error);
    fs::rename(target_, old, error);
    if (error) throw InputError("cannot replace '" + target_ + "': " + error.message());
  }
  fs::rename(staging_, target_, error);
  if (error) {
    if (!old.empty()) fs::rename(old, target_, error);
    throw InputError("cannot create '" + target_ + "': " + error.message());
  }
  staging_.clear();
  if (!old.empty()) fs::remove_all(old, error);
}

}  // namespace grasp::io
