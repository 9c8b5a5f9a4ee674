#include "io/masses_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <utility>

#include "io/input_error.h"
#include "io/input_file.h"
#include "io/mesh_list.h"

namespace grasp::io {
namespace {

std::string Trim(const std::string& text) {
  const std::size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const std::size_t end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

}  // namespace

std::optional<double> MassTable::Find(const std::string& name, const std::string& mesh_path) const {
  const std::string stem = mesh_path.empty() ? std::string() : ObjectNameOf(mesh_path);
  for (const std::string& key : {name, stem}) {
    if (key.empty()) continue;
    for (const auto& [listed, kg] : masses) {
      if (listed == key) return kg;
    }
  }
  return std::nullopt;
}

MassTable ReadMassesFile(const std::string& path) {
  CheckInputFile(path, "masses file");
  std::ifstream in(path);
  if (!in) throw InputError("masses file '" + path + "': cannot read it");
  MassTable table;
  table.path = path;
  std::string line;
  bool first = true;  // the first line that is not a comment may be the header
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::string text = Trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
      throw InputError(where + "expected 'name,kg', got '" + text + "'");
    }
    const std::string name = Trim(text.substr(0, comma));
    const std::string value = Trim(text.substr(comma + 1));
    if (std::exchange(first, false) && name == "name" && value == "kg") continue;
    if (name.empty()) throw InputError(where + "the object name is empty");
    errno = 0;
    char* end = nullptr;
    const double kg = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || errno != 0 ||
        !std::isfinite(kg) || !(kg > 0.0)) {
      throw InputError(where + "mass '" + value + "' of '" + name +
                       "' is not a positive number of kg");
    }
    for (const auto& listed : table.masses) {
      if (listed.first == name) throw InputError(where + "'" + name + "' is listed twice");
    }
    table.masses.emplace_back(name, kg);
  }
  if (table.masses.empty()) throw InputError("masses file '" + path + "': it lists no mass");
  return table;
}

}  // namespace grasp::io
