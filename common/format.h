#pragma once
/// @file
/// Numbers in messages and text outputs.

#include <string>

namespace grasp {

/// The shortest text that reads back exactly ("10", "0.3", "-1e-07"); "nan", "inf", "-inf".
std::string FormatNumber(double value);

}  // namespace grasp
