#include "io/file_names.h"

#include <cctype>
#include <set>
#include <sstream>

namespace grasp::io {
namespace {

constexpr std::size_t kMaxPartLength = 100;

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

/// One path part made safe.
std::string SafePart(const std::string& part) {
  std::string safe;
  for (char c : part) {
    const bool ok =
        std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '+';
    safe += ok ? c : '_';
  }
  if (safe.size() > kMaxPartLength) safe.resize(kMaxPartLength);
  if (safe.empty() || safe[0] == '.') safe = "object" + safe;
  return safe;
}

}  // namespace

std::vector<std::string> UniqueFileNames(const std::vector<std::string>& names,
                                         bool keep_directories,
                                         const std::vector<std::string>& reserved) {
  std::set<std::string> used;
  for (const std::string& name : reserved) used.insert(Lower(name));
  std::vector<std::string> out;
  for (const std::string& name : names) {
    std::string base;
    if (keep_directories) {
      std::stringstream parts(name);
      std::string part;
      while (std::getline(parts, part, '/')) base += (base.empty() ? "" : "/") + SafePart(part);
      if (base.empty()) base = SafePart("");
    } else {
      base = SafePart(name);
    }
    std::string unique = base;
    for (int n = 2; used.count(Lower(unique)); ++n) unique = base + "_" + std::to_string(n);
    used.insert(Lower(unique));
    out.push_back(unique);
  }
  return out;
}

}  // namespace grasp::io
