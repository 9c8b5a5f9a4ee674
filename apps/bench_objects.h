#pragma once
/// @file
/// The objects of `grasp bench`: the mesh files of a directory, or those a list file names.

#include <string>
#include <vector>

namespace grasp::apps {

/// One object to plan on.
struct BenchObject {
  std::string name;  ///< path relative to the directory (or as listed), without extension
  std::string path;  ///< the mesh file
};

/// Parses "obj,stl,ply" (dots and case ignored) into lower-case extensions without dots.
/// @throws InputError naming `what` for an empty list or item.
std::vector<std::string> ParseExtensions(const std::string& text, const std::string& what);

/// The objects of `source`: a directory, searched recursively for regular files whose
/// extension (case ignored) is one of `extensions`, sorted by relative path; or a text file
/// with one mesh path per line (relative to the list file's directory; blank lines and text
/// from '#' on are ignored), in the order listed; or one mesh file (its extension one of
/// `extensions`), named by its stem. Listed files are not checked here (a
/// missing one fails when loaded).
/// @throws InputError naming `what` when `source` does not exist, the directory cannot be
///         read or holds no such file, or the list names none.
std::vector<BenchObject> ListBenchObjects(const std::string& source,
                                          const std::vector<std::string>& extensions,
                                          const std::string& what);

}  // namespace grasp::apps
