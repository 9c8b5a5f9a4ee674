#pragma once
/// @file
/// Reading input files whole, with one-line errors naming them.

#include <string>

namespace grasp::io {

/// Checks that an input file exists and is not a directory.
/// @throws InputError "WHAT 'PATH' does not exist" or "WHAT 'PATH' is a directory".
void CheckInputFile(const std::string& path, const std::string& what);

/// The bytes of the file `path`; `what` names it in messages ("contacts file").
/// @throws InputError "WHAT 'PATH' ..." if it does not exist, is a directory, or cannot be
///         opened or read.
std::string ReadInputFile(const std::string& path, const std::string& what);

}  // namespace grasp::io
