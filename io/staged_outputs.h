#pragma once
/// @file
/// Outputs that appear whole or not at all: files renamed into place together, directories
/// built beside their target and renamed onto it.

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace grasp::io {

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

/// Checks, before any work, that `path` can be an output file: not empty, not a directory, its
/// directory exists and a file can be created in it (tried with a hidden file, then removed).
/// @throws InputError naming `option` and the path.
void CheckOutputPath(const std::string& path, const std::string& option);

/// Checks that the output `path` is none of the `inputs` (also under another spelling or
/// through a link), so that a run never overwrites what it reads.
/// @throws InputError "OPTION 'PATH' is also an input (WHAT)"; `inputs` pairs each path with
///         what names it ("--mesh").
void CheckNotAnInput(const std::string& path, const std::string& option,
                     const std::vector<std::pair<std::string, std::string>>& inputs);

/// Which existing directories a StagedDirectory may replace.
struct StagedDirectoryParams {
  std::string option = "--out";  ///< names the target in messages
  /// A non-empty existing directory is replaced only when this says it may be (e.g. it is an
  /// earlier report); empty: only a new or an empty directory is accepted.
  std::function<bool(const std::string& directory)> replaceable;
  std::string holds_what;  ///< what a replaceable directory holds, for messages ("report")
};

/// A directory written in a hidden staging directory beside its target and renamed onto it by
/// Commit (an earlier one, when allowed, is replaced); removed unless committed.
class StagedDirectory {
 public:
  /// Checks the target and creates the staging directory.
  /// @throws InputError naming the option if the target's directory does not exist, the
  ///         target is not a directory, or it is a non-empty directory it may not replace.
  StagedDirectory(const std::string& target, const StagedDirectoryParams& params = {});
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  /// Writes a file at `relative` (sub-directories are created) into the staging directory.
  /// @throws InputError naming the file if it cannot be written.
  void Write(const std::string& relative, const std::string& contents);

  /// Moves the staged directory onto the target (an earlier one is removed).
  /// @throws InputError naming the target if a rename fails (an earlier target is restored).
  void Commit();

 private:
  std::string target_;
  std::string staging_;
  StagedDirectoryParams params_;
};

}  // namespace grasp::io
