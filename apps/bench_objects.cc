#include "apps/bench_objects.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/option_parsing.h"

namespace grasp::apps {
namespace {

namespace fs = std::filesystem;

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

/// `relative` without its extension, with '/' separators.
std::string NameOf(const fs::path& relative) {
  fs::path name = relative;
  name.replace_extension();
  return name.lexically_normal().generic_string();
}

std::string JoinExtensions(const std::vector<std::string>& extensions) {
  std::string text;
  for (const std::string& e : extensions) text += (text.empty() ? "" : ",") + e;
  return text;
}

}  // namespace

std::vector<std::string> ParseExtensions(const std::string& text, const std::string& what) {
  std::vector<std::string> extensions;
  std::istringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    item = Trim(item);
    if (!item.empty() && item[0] == '.') item.erase(0, 1);
    if (item.empty()) throw InputError(what + " '" + text + "': an empty extension");
    extensions.push_back(Lower(item));
  }
  if (extensions.empty()) throw InputError(what + " '" + text + "': no extension");
  return extensions;
}

std::vector<BenchObject> ListBenchObjects(const std::string& source,
                                          const std::vector<std::string>& extensions,
                                          const std::string& what) {
  std::error_code error;
  const fs::path root(source);
  std::vector<BenchObject> objects;
  if (fs::is_directory(root, error)) {
    // the directory, recursively, sorted by relative path
    std::vector<fs::path> relative;
    try {
      for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        const std::string ext = Lower(entry.path().extension().string());
        if (ext.size() < 2) continue;
        if (std::find(extensions.begin(), extensions.end(), ext.substr(1)) == extensions.end()) {
          continue;
        }
        relative.push_back(entry.path().lexically_relative(root));
      }
    } catch (const fs::filesystem_error& e) {
      throw InputError(what + " '" + source + "': cannot be read (" + e.code().message() + ")");
    }
    std::sort(relative.begin(), relative.end(), [](const fs::path& x, const fs::path& y) {
      return x.generic_string() < y.generic_string();
    });
    for (const fs::path& r : relative) objects.push_back({NameOf(r), (root / r).string()});
    if (objects.empty()) {
      throw InputError(what + " '" + source + "': no mesh file with extension " +
                       JoinExtensions(extensions) + " (see --ext)");
    }
    return objects;
  }
  if (!fs::exists(root, error)) throw InputError(what + " '" + source + "' does not exist");

  // one mesh file
  const std::string ext = Lower(root.extension().string());
  if (ext.size() > 1 &&
      std::find(extensions.begin(), extensions.end(), ext.substr(1)) != extensions.end()) {
    return {{root.stem().string(), source}};
  }

  // a list file: one path per line, relative to the list's directory
  std::ifstream in(source);
  if (!in) throw InputError(what + " '" + source + "': cannot be read");
  const fs::path base = root.parent_path();
  std::string line;
  while (std::getline(in, line)) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = Trim(line);
    if (line.empty()) continue;
    const fs::path listed(line);
    const fs::path path = listed.is_absolute() ? listed : base / listed;
    objects.push_back({NameOf(listed.is_absolute() ? listed.filename() : listed), path.string()});
  }
  if (objects.empty()) throw InputError(what + " '" + source + "': the list names no mesh file");
  return objects;
}

}  // namespace grasp::apps
