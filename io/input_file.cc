#include "io/input_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.h"

namespace grasp::io {

void CheckInputFile(const std::string& path, const std::string& what) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    throw InputError(what + " '" + path + "' does not exist");
  }
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(what + " '" + path + "' is a directory");
  }
}

std::string ReadInputFile(const std::string& path, const std::string& what) {
  CheckInputFile(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + " '" + path + "' cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(what + " '" + path + "' cannot be read");
  return text.str();
}

}  // namespace grasp::io
