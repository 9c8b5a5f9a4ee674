#pragma once
/// @file
/// CSV cells.

#include <string>

namespace grasp::io {

/// A CSV field: quoted when it holds a comma, quote or line break (quotes doubled).
std::string CsvField(const std::string& text);

}  // namespace grasp::io
