#pragma once
/// @file
/// CSV cells.

#include <string>

namespace grasp::io {

/// A text CSV field: a leading '=', '+', '-', '@', tab or carriage return gets a "'" in front (a
/// spreadsheet would take the cell for a formula), and it is quoted when it holds a comma,
/// quote or line break (quotes doubled). Numbers are written without it.
std::string CsvField(const std::string& text);

}  // namespace grasp::io
