#include "apps/staged_outputs.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <system_error>

#include "apps/option_parsing.h"

namespace grasp::apps {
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

}  // namespace grasp::apps
