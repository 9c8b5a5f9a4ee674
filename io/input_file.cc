#include "io/input_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.h"

namespace grasp::io {

void CheckInputFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    throw InputError(what + " '" + path + "' does not exist");
  }
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(what + " '" + path + "' is a directory");
  }
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(what + " '" + path + "' is not a regular file (a FIFO, a device or a socket)");
  }
  if (std::filesystem::file_size(path, error) > max_bytes) {
    throw InputError(what + " '" + path + "' is larger than " + std::to_string(max_bytes >> 20) +
                     " MiB");
  }
}

std::string ReadInputFile(const std::string& path, const std::string& what,
                          std::uintmax_t max_bytes) {
  CheckInputFile(path, what, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + " '" + path + "' cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(what + " '" + path + "' cannot be read");
  return text.str();
}

}  // namespace grasp::io
