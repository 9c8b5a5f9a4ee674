#include "io/mesh_list.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/input_error.h"
#include "io/input_file.h"

namespace grasp::io {
namespace {

namespace fs = std::filesystem;

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

/// The name of a mesh: its path relative to `base` without the extension, with '/'.
std::string NameOf(const fs::path& file, const fs::path& base) {
  fs::path relative = file.lexically_relative(base);
  // a file outside: its directory's name and its own (".../011_banana/textured.obj")
  if (relative.empty() || *relative.begin() == "..") {
    relative = file.parent_path().filename() / file.filename();
  }
  relative.replace_extension();
  return relative.generic_string();
}

/// True for a file whose extension is one of `extensions`.
bool IsMeshFile(const fs::path& file, const std::vector<std::string>& extensions) {
  std::string ext = Lower(file.extension().string());
  if (!ext.empty()) ext.erase(0, 1);
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

}  // namespace

std::vector<std::string> ParseExtensions(const std::string& text, const std::string& option) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    item = Lower(Trim(item));
    if (!item.empty() && item[0] == '.') item.erase(0, 1);
    if (item.empty()) throw InputError(option + " '" + text + "': an empty extension");
    out.push_back(item);
  }
  if (out.empty()) throw InputError(option + " '" + text + "': no extension given");
  return out;
}

bool IsGenericMeshName(const std::string& stem) {
  for (const char* generic : {"textured", "nontextured", "textured_simple", "model", "mesh",
                              "object", "untitled", "google_16k", "poisson", "tsdf"}) {
    if (stem == generic) return true;
  }
  return false;
}

std::string ObjectNameOf(const std::string& path) {
  const fs::path file(path);
  const std::string stem = file.stem().string();
  if (!IsGenericMeshName(stem)) return stem;
  const std::string folder =
      fs::absolute(file).lexically_normal().parent_path().filename().string();
  return folder.empty() ? stem : folder;
}

std::vector<MeshEntry> ListMeshes(const std::string& source,
                                  const std::vector<std::string>& extensions,
                                  const std::string& option) {
  const std::string where = option + " '" + source + "'";
  std::error_code ec;
  if (!fs::exists(source, ec)) throw InputError(where + ": no such file or directory");
  std::vector<MeshEntry> out;
  if (fs::is_directory(source, ec)) {
    const fs::path base = fs::absolute(source).lexically_normal();
    fs::recursive_directory_iterator it(base, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw InputError(where + ": cannot list (" + ec.message() + ")");
    for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) throw InputError(where + ": cannot list (" + ec.message() + ")");
      if (!it->is_regular_file(ec) || !IsMeshFile(it->path(), extensions)) continue;
      out.push_back({NameOf(it->path(), base), it->path().string()});
    }
    std::sort(out.begin(), out.end(),
              [](const MeshEntry& a, const MeshEntry& b) { return a.path < b.path; });
  } else if (IsMeshFile(source, extensions)) {
    // one mesh, named by its stem (or folder)
    const fs::path file = fs::absolute(source).lexically_normal();
    out.push_back({ObjectNameOf(file.string()), file.string()});
  } else {
    CheckInputFile(source, "mesh list");
    std::ifstream in(source);
    if (!in) throw InputError(where + ": cannot read the list file");
    const fs::path base = fs::absolute(source).parent_path().lexically_normal();
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      line = Trim(line);
      if (line.empty() || line[0] == '#') continue;
      fs::path file = line;
      if (file.is_relative()) file = base / file;
      file = file.lexically_normal();
      if (!fs::is_regular_file(file, ec)) {
        throw InputError(where + " line " + std::to_string(number) + ": '" + line +
                         "' is not a file");
      }
      out.push_back({NameOf(file, base), file.string()});
    }
  }
  if (out.empty()) {
    std::string list;
    for (const std::string& e : extensions) list += (list.empty() ? "." : ", .") + e;
    throw InputError(where + ": no mesh file found (extensions " + list + ")");
  }
  std::set<std::string> names;
  for (const MeshEntry& e : out) {
    if (!names.insert(e.name).second) {
      throw InputError(where + ": two meshes are named '" + e.name +
                       "' (e.g. box.obj and box.stl): keep one or use a list file");
    }
  }
  return out;
}

}  // namespace grasp::io
