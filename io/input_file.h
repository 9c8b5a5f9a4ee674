#pragma once
/// @file
/// Reading input files whole, with one-line errors naming them.

#include <cstdint>
#include <string>

namespace grasp::io {

/// Largest text document read whole (contacts, plans, configs, gripper files).
constexpr std::uintmax_t kMaxDocumentBytes = 512ull << 20;

/// Largest file read by any other input (meshes, URDFs, lists): 2 GiB.
constexpr std::uintmax_t kMaxInputFileBytes = 2048ull << 20;

/// Checks that an input file exists, is a regular file (a FIFO or a device would block or
/// never end) and holds at most `max_bytes`. Every file the program reads is checked by it
/// before it is opened.
/// @throws InputError "WHAT 'PATH' does not exist", "... is a directory", "... is not a
///         regular file (a FIFO, a device or a socket)" or "... is larger than N MiB".
void CheckInputFile(const std::string& path, const std::string& what,
                    std::uintmax_t max_bytes = kMaxInputFileBytes);

/// The bytes of the file `path`; `what` names it in messages ("contacts file").
/// @throws InputError "WHAT 'PATH' ..." as CheckInputFile, if it is larger than `max_bytes`,
///         or if it cannot be opened or read.
std::string ReadInputFile(const std::string& path, const std::string& what,
                          std::uintmax_t max_bytes = kMaxDocumentBytes);

}  // namespace grasp::io
