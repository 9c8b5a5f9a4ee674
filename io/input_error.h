#pragma once
/// @file
/// The error of every file reader in io/.

#include <stdexcept>

namespace grasp::io {

/// Bad input: a missing, unreadable or invalid file. what() is one line naming the file and
/// the element (and its line when known), e.g. "hand.urdf:12: link 'palm': ...".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grasp::io
