#pragma once
/// @file
/// The error of bad input: an option value, a file or a field of one.

#include <stdexcept>

namespace grasp::io {

/// Thrown for a bad option value or input file; what() is one line naming the option or file,
/// the field and the value. The commands print it after "<command>: error: " and exit with 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grasp::io
