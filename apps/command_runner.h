#pragma once
/// @file
/// How every subcommand reports: warnings and one error line on stderr, and an exit code.

#include <functional>
#include <string>
#include <vector>

namespace grasp::apps {

/// `text` with line breaks replaced by spaces and trailing spaces removed.
std::string OneLine(std::string text);

/// Runs `body`, which may add warnings. What it throws becomes one "COMMAND: error: ..." line
/// on stderr: io::InputError, geometry::MeshError, database::DatabaseError and
/// std::invalid_argument are bad input (exit code 2), std::bad_alloc a problem too large for
/// memory (2), anything else an internal error (1). Warnings are printed as
/// "COMMAND: warning: ..." unless `quiet`. Never throws.
/// @returns 0 when `body` returned.
int RunCommand(const std::string& command, bool quiet,
               const std::function<void(std::vector<std::string>* warnings)>& body,
               const std::string& too_large_hint = "");

}  // namespace grasp::apps
