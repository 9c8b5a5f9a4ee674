#pragma once
/// @file
/// File names made from object names: safe characters, unique, ignoring case.

#include <string>
#include <vector>

namespace grasp::io {

/// One file name (without extension) per object name, in order: characters other than letters,
/// digits, '-', '_', '.' and '+' become '_', each part is cut to 100 characters, a part that is
/// empty, "." or ".." or starts with '.' gets "object" in front, and names that would clash
/// ignoring case (with each other or with `reserved`) get "_2", "_3", ... . With
/// `keep_directories` the '/'-separated parts of a name stay directories ("011_banana/textured");
/// without, '/' is replaced too ("011_banana_textured").
std::vector<std::string> UniqueFileNames(const std::vector<std::string>& names,
                                         bool keep_directories,
                                         const std::vector<std::string>& reserved = {});

}  // namespace grasp::io
