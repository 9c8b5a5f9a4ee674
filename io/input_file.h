#pragma once
/// @file
/// Reading input files whole, with one-line errors naming them.

#include <cstdint>
#include <string>

namespace grasp::io {

/// Largest text document read whole (contacts, plans, configs, gripper files).
constexpr std::uintmax_t kMaxDocumentBytes = 512ull << 20;

/// Checks that an input file exists and is a regular file (a FIFO or a device would block or
/// never end).
/// @throws InputError "WHAT 'PATH' does not exist", "... is a directory" or "... is not a
///         regular file".
void CheckInputFile(const std::string& path, const std::string& what);

/// The bytes of the file `path`; `what` names it in messages ("contacts file").
/// @throws InputError "WHAT 'PATH' ..." as CheckInputFile, if it is larger than
///         kMaxDocumentBytes, or if it cannot be opened or read.
std::string ReadInputFile(const std::string& path, const std::string& what);

}  // namespace grasp::io
