#pragma once
/// @file
/// Output files that appear together or not at all.

#include <string>
#include <vector>

namespace grasp::apps {

/// Output files written to temporaries beside their targets (same directory, so the rename is
/// atomic) and renamed into place together by Commit. Temporaries not committed are removed
/// when the object is destroyed, so a failed run leaves no partial file.
class StagedOutputs {
 public:
  StagedOutputs() = default;
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;
  ~StagedOutputs();

  /// Writes `contents` to a temporary file beside `path`.
  /// @throws InputError naming `path` if it is a directory, is already staged (also under
  ///         another spelling), or the temporary cannot be written.
  void Stage(const std::string& path, const std::string& contents);

  /// The staged targets, in the order staged.
  std::vector<std::string> Targets() const;

  /// Renames every staged temporary onto its target, in the order staged, after checking that
  /// no target has become a directory (then nothing is renamed).
  /// @throws InputError naming the target if a check or a rename fails (the temporaries not
  ///         renamed are removed; only a rename failing for another reason, such as a
  ///         permission changed during the run, leaves the earlier targets renamed).
  void Commit();

 private:
  struct Entry {
    std::string target;
    std::string temporary;
  };
  std::vector<Entry> entries_;
};

/// Writes `text` to standard output when `path` is empty, otherwise to the file `path` through
/// a temporary renamed into place.
/// @throws InputError naming `path` if it cannot be written.
void WriteTextOutput(const std::string& path, const std::string& text);

/// Checks, before any work, that `path` can be an output file: not empty, not a directory, and
/// its directory exists.
/// @throws InputError naming `option` and the path.
void CheckOutputPath(const std::string& path, const std::string& option);

}  // namespace grasp::apps
