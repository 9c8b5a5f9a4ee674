#include "geometry/mesh_io.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "geometry/mesh_orientation.h"

namespace grasp::geometry {
namespace {

/// Relative merge distance used when MeshLoadParams::merge_distance <= 0.
constexpr double kRelativeMergeDistance = 1e-9;

/// The triangles, positions and primitive counts gathered from an assimp scene.
struct RawMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
  int points = 0;
  int lines = 0;
};

/// Collapses an assimp error string onto one line.
std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "unknown error";
  const auto last = text.find_last_not_of(' ');
  return text.substr(first, last - first + 1);
}

/// Adds the vertices and faces of every mesh instance reachable from `node` to the counts,
/// the way aiProcess_PreTransformVertices will expand them.
void CountInstances(const aiScene& scene, const aiNode& node, int depth, int* vertices,
                    int* faces) {
  // a corrupt file could make the hierarchy arbitrarily deep
  if (depth > 1000) return;
  for (unsigned int i = 0; i < node.mNumMeshes; ++i) {
    const unsigned int index = node.mMeshes[i];
    if (index >= scene.mNumMeshes || scene.mMeshes[index] == nullptr) continue;
    *vertices += static_cast<int>(scene.mMeshes[index]->mNumVertices);
    *faces += static_cast<int>(scene.mMeshes[index]->mNumFaces);
  }
  for (unsigned int i = 0; i < node.mNumChildren; ++i) {
    if (node.mChildren[i] != nullptr) {
      CountInstances(scene, *node.mChildren[i], depth + 1, vertices, faces);
    }
  }
}

/// The count that `token`'s leading digits give, as assimp's readers take it (they stop at the
/// first other character: fuzz_mesh_off's "999\xff99999"), saturating instead of wrapping;
/// nullopt when it does not start with a digit.
std::optional<std::uint64_t> ParseCount(const std::string& token) {
  if (token.empty() || token[0] < '0' || token[0] > '9') return std::nullopt;
  std::uint64_t value = 0;
  for (char c : token) {
    if (c < '0' || c > '9') break;
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    value = value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10
                ? std::numeric_limits<std::uint64_t>::max()
                : value * 10 + digit;
  }
  return value;
}

/// At most 24 characters of a header token for a message, other than printable ASCII as '?'.
std::string Excerpt(const std::string& token) {
  std::string out = token.substr(0, 24);
  for (char& c : out) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  return token.size() > 24 ? out + "..." : out;
}

/// Lower-case copy of `text`.
std::string Lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// Checks an OFF or PLY header before assimp reads it. assimp allocates (and zeroes) the
/// declared element counts before reading, so a corrupt count would exhaust the memory instead
/// of failing: every element takes at least one byte. assimp's PLY reader (5.2) also never
/// returns from a header without its end_header line, and takes the leading digits of an
/// element name for its count (both found by fuzz_mesh_ply). Returns the
/// problem, or "" when the header is sound or the file is neither OFF nor PLY.
std::string CheckHeader(const std::string& path, std::uintmax_t file_size) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::string extension = Lower(std::filesystem::path(path).extension().string());
  std::istringstream lines(head);
  std::string line;

  // ply: only the header lines of the format, up to end_header (assimp's reader goes astray on
  // others); element counts against the file size
  if (extension == ".ply" || Lower(head.substr(0, 3)) == "ply") {
    static const char* const kTypes[] = {"char",  "uchar",  "short",   "ushort", "int",   "uint",
                                         "float", "double", "int8",    "uint8",  "int16", "uint16",
                                         "int32", "uint32", "float32", "float64"};
    const auto is_type = [](const std::string& t) {
      return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes);
    };
    const auto is_name = [](const std::string& name) {
      return !name.empty() &&
             (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') &&
             std::all_of(name.begin(), name.end(),
                         [](unsigned char c) { return c > 0x20 && c < 0x7f; });
    };
    std::uint64_t total = 0;
    int number = 0;
    bool element = false;
    while (std::getline(lines, line)) {
      ++number;
      std::istringstream words(line);
      std::vector<std::string> w;
      for (std::string word; words >> word;) w.push_back(word);
      const std::string where = "PLY header line " + std::to_string(number) + ": ";
      // assimp's reader splits lines on '\n' alone and takes other control characters for text
      // (a vertical tab after end_header made it read past the end forever: fuzz_mesh_ply)
      if (std::any_of(line.begin(), line.end(), [](unsigned char c) {
            return (c < 0x20 && c != '\t' && c != '\r') || c == 0x7f;
          })) {
        return where + "holds a control character";
      }
      const std::string keyword = w.empty() ? "" : w[0];
      if (number == 1) {
        if (keyword != "ply" || w.size() != 1) return where + "does not start with 'ply'";
        continue;
      }
      if (keyword == "end_header") return "";
      if (keyword == "comment" || keyword == "obj_info") continue;
      if (keyword == "format") {
        if (w.size() != 3 ||
            (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian")) {
          return where + "unknown format '" + Excerpt(line) + "'";
        }
        continue;
      }
      if (keyword == "property") {
        const bool list = w.size() == 5 && w[1] == "list" && is_type(w[2]) && is_type(w[3]);
        if (!element || !(list || (w.size() == 3 && is_type(w[1]))) || !is_name(w.back())) {
          return where + "'" + Excerpt(line) + "' is not a property of an element";
        }
        continue;
      }
      if (keyword != "element") return where + "'" + Excerpt(line) + "' is not a header line";
      element = true;
      // assimp reads a name's leading digits as the count (fuzz_mesh_ply: 22 GB for
      // "element 888...888vertex 8")
      if (w.size() >= 2 && !is_name(w[1])) {
        return "PLY header: element name '" + Excerpt(w[1]) + "' does not start with a letter";
      }
      if (w.size() != 3 || w[2].find_first_not_of("0123456789") != std::string::npos) {
        return where + "'" + Excerpt(line) + "' is not 'element NAME COUNT'";
      }
      const std::uint64_t value = ParseCount(w[2]).value_or(0);
      total = value > file_size ? file_size + 1 : total + value;
      if (total > file_size) {
        return "PLY header declares " + std::to_string(value) + " " + Excerpt(w[1]) +
               " elements, more than a " + std::to_string(file_size) + "-byte file can hold";
      }
    }
    return head.size() < file_size ? "PLY header has no end_header line in its first 64 KiB"
                                   : "PLY header has no end_header line";
  }

  // off: an optional [ST][C][N][4][n]OFF keyword, an optional dimension, then the counts
  std::vector<std::string> tokens;
  while (tokens.size() < 4 && std::getline(lines, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string word;
    while (tokens.size() < 4 && words >> word) tokens.push_back(word);
  }
  if (tokens.empty()) return "";
  const std::string& first = tokens[0];
  const bool keyword = first.size() >= 3 && first.compare(first.size() - 3, 3, "OFF") == 0;
  if (extension != ".off" && !keyword) return "";
  std::size_t at = keyword ? 1 : 0;
  if (keyword && first.size() >= 4 && first[first.size() - 4] == 'n') ++at;
  if (at + 1 >= tokens.size()) return "";
  const auto vertices = ParseCount(tokens[at]);
  const auto faces = ParseCount(tokens[at + 1]);
  if (!vertices) return "";
  if (*vertices > file_size || (faces && *faces > file_size - *vertices)) {
    return "OFF header declares " + std::to_string(*vertices) + " vertices and " +
           (faces ? std::to_string(*faces) : "?") + " faces, more than a " +
           std::to_string(file_size) + "-byte file can hold";
  }
  return "";
}

/// Checks what assimp's post-processing steps dereference: mesh, vertex, face and index
/// pointers and index ranges. Returns "" when the scene is safe to post-process.
/// (aiProcess_ValidateDataStructure is not used: it also rejects harmless empty sub-meshes,
/// such as the empty second solid of a multi-solid STL.)
std::string CheckScene(const aiScene& scene) {
  if (scene.mNumMeshes > 0 && scene.mMeshes == nullptr) return "invalid data (no mesh array)";
  for (unsigned int m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh* mesh = scene.mMeshes[m];
    const std::string where = "mesh " + std::to_string(m);
    if (mesh == nullptr) return "invalid data (" + where + " is missing)";
    if (mesh->mNumVertices > 0 && mesh->mVertices == nullptr) {
      return "invalid data (" + where + " has no vertex array)";
    }
    if (mesh->mNumFaces > 0 && mesh->mFaces == nullptr) {
      return "invalid data (" + where + " has no face array)";
    }
    for (unsigned int f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || face.mIndices == nullptr) {
        return "invalid data (face " + std::to_string(f) + " of " + where + " has no indices)";
      }
      for (unsigned int k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          return "invalid data (face " + std::to_string(f) + " of " + where +
                 " has a vertex index out of range)";
        }
      }
    }
  }
  return "";
}

/// Reads `path` with assimp into a RawMesh (node transforms applied) and fills the input
/// counts of `report`. Returns false with `error` set when assimp fails.
bool ImportWithAssimp(const std::string& path, const MeshLoadParams& params, RawMesh* raw,
                      MeshLoadReport* report, std::string* error) {
  const bool apply_collada_up_axis = params.apply_collada_up_axis;
  Assimp::Importer importer;
  // keep lines and points: they are counted, then dropped
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, 0);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, !apply_collada_up_axis);
  const aiScene* scene = importer.ReadFile(path.c_str(), 0);
  if (scene == nullptr) {
    *error = OneLine(importer.GetErrorString());
    return false;
  }
  *error = CheckScene(*scene);
  if (!error->empty()) return false;

  // count the input before post-processing joins anything
  if (scene->mRootNode != nullptr) {
    CountInstances(*scene, *scene->mRootNode, 0, &report->input_vertices, &report->input_faces);
  }

  // a file of points and lines only is refused before post-processing, which would fail on it
  int points = 0, lines = 0, polygons = 0;
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    // a mesh without faces is a point cloud
    if (mesh.mNumFaces == 0) points += static_cast<int>(mesh.mNumVertices);
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
      const unsigned int n = mesh.mFaces[f].mNumIndices;
      if (n > static_cast<unsigned int>(params.max_polygon_vertices)) {
        *error = "face " + std::to_string(f) + " has " + std::to_string(n) + " corners (at most " +
                 std::to_string(params.max_polygon_vertices) + " are read)";
        return false;
      }
      (n == 1 ? points : n == 2 ? lines : polygons) += 1;
    }
  }
  if (polygons == 0) {
    raw->points = points;
    raw->lines = lines;
    return true;
  }

  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                       aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    *error = OneLine(importer.GetErrorString());
    return false;
  }
  *error = CheckScene(*scene);
  if (!error->empty()) return false;

  // combine all sub-meshes into one vertex list
  for (unsigned int m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh == nullptr || mesh->mVertices == nullptr) continue;
    const int base = static_cast<int>(raw->positions.size());
    if (mesh->mNumFaces == 0) raw->points += static_cast<int>(mesh->mNumVertices);
    for (unsigned int v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      raw->positions.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned int f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 1) {
        ++raw->points;
      } else if (face.mNumIndices == 2) {
        ++raw->lines;
      } else if (face.mNumIndices == 3) {
        raw->triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                  base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2])});
      }
    }
  }
  return true;
}

/// Reads an OFF file (Princeton's format: an optional [ST][C][N][4][n]OFF keyword, an
/// optional dimension, the vertex, face and edge counts, one vertex per line, then one face per
/// line as its corner count and indices; anything after those on a line, such as colours, is
/// ignored; '#' starts a comment) into `raw`, polygons fanned into triangles. Our own reader:
/// assimp 5.2's crashes on malformed face lists (fuzz_mesh_off). Returns false with `error` set
/// for what it cannot read.
bool ReadOff(const std::string& path, const MeshLoadParams& params, RawMesh* raw,
             MeshLoadReport* report, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int line_number = 0;
  // the next line with a token, comments removed; false at the end of the file
  auto next_line = [&](std::istringstream* words) {
    while (std::getline(in, line)) {
      ++line_number;
      line = line.substr(0, line.find('#'));
      if (line.find_first_not_of(" \t\r\f\v") == std::string::npos) continue;
      words->clear();
      words->str(line);
      return true;
    }
    return false;
  };
  auto fail = [&](const std::string& what) {
    *error = "OFF line " + std::to_string(line_number) + ": " + what;
    return false;
  };
  std::istringstream words;
  if (!next_line(&words)) return fail("no header");
  std::string first;
  words >> first;
  bool homogeneous = false;
  const bool keyword = first.size() >= 3 && first.compare(first.size() - 3, 3, "OFF") == 0;
  if (keyword) {
    const std::string prefix = first.substr(0, first.size() - 3);
    if (prefix.find_first_not_of("STCN4n") != std::string::npos) {
      return fail("unknown keyword '" + Excerpt(first) + "'");
    }
    homogeneous = prefix.find('4') != std::string::npos;
    // the rest of the keyword's line: BINARY, the dimension (nOFF), the counts
    std::string rest, token;
    while (words >> token) rest += token + " ";
    if (Lower(rest).rfind("binary", 0) == 0) return fail("binary OFF is not supported");
    std::istringstream tail(rest);
    if (prefix.find('n') != std::string::npos) {
      long dimension = 0;
      if (!(tail >> dimension)) {
        if (!next_line(&words) || !(words >> dimension)) return fail("no dimension after nOFF");
        rest.clear();
        while (words >> token) rest += token + " ";
        tail.clear();
        tail.str(rest);
      }
      if (dimension != 3) return fail("dimension " + std::to_string(dimension) + ", not 3");
    }
    std::string counts;
    while (tail >> token) counts += token + " ";
    if (counts.empty()) {
      if (!next_line(&words)) return fail("no vertex and face counts");
    } else {
      words.clear();
      words.str(counts);
    }
  } else {
    words.clear();
    words.str(line);
  }
  long vertices = -1, faces = -1;
  if (!(words >> vertices >> faces) || vertices < 0 || faces < 0 ||
      vertices > std::numeric_limits<int>::max() || faces > std::numeric_limits<int>::max()) {
    return fail("expected the vertex and face counts");
  }
  // every vertex and face takes a line: more than the file holds is refused before allocating
  in.clear();
  const std::streamoff here = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(here);
  if (vertices > size || faces > size - vertices) {
    return fail("declares " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
                " faces, more than a " + std::to_string(size) + "-byte file can hold");
  }
  report->input_vertices = static_cast<int>(vertices);
  report->input_faces = static_cast<int>(faces);
  raw->positions.reserve(static_cast<std::size_t>(vertices));
  for (long v = 0; v < vertices; ++v) {
    if (!next_line(&words)) {
      return fail("the file ends after " + std::to_string(v) + " of " + std::to_string(vertices) +
                  " vertices");
    }
    double x[4] = {0.0, 0.0, 0.0, 1.0};
    const int needed = homogeneous ? 4 : 3;
    for (int k = 0; k < needed; ++k) {
      std::string token;
      char* end = nullptr;
      if (!(words >> token) || (x[k] = std::strtod(token.c_str(), &end), *end != '\0')) {
        return fail("vertex " + std::to_string(v) + " needs " + std::to_string(needed) +
                    " numbers");
      }
    }
    raw->positions.emplace_back(x[0] / x[3], x[1] / x[3], x[2] / x[3]);
  }
  for (long f = 0; f < faces; ++f) {
    if (!next_line(&words)) {
      return fail("the file ends after " + std::to_string(f) + " of " + std::to_string(faces) +
                  " faces");
    }
    long corners = 0;
    if (!(words >> corners)) return fail("face " + std::to_string(f) + " has no corner count");
    if (corners < 1) {
      return fail("face " + std::to_string(f) + " has " + std::to_string(corners) + " corners");
    }
    if (corners > params.max_polygon_vertices) {
      *error = "face " + std::to_string(f) + " has " + std::to_string(corners) +
               " corners (at most " + std::to_string(params.max_polygon_vertices) + " are read)";
      return false;
    }
    std::vector<int> index(static_cast<std::size_t>(corners));
    for (long k = 0; k < corners; ++k) {
      long i = -1;
      if (!(words >> i)) {
        return fail("face " + std::to_string(f) + " lists fewer than its " +
                    std::to_string(corners) + " corners");
      }
      if (i < 0 || i >= vertices) {
        return fail("face " + std::to_string(f) + " has vertex index " + std::to_string(i) +
                    ", out of range for " + std::to_string(vertices) + " vertices");
      }
      index[static_cast<std::size_t>(k)] = static_cast<int>(i);
    }
    if (corners == 1) {
      ++raw->points;
    } else if (corners == 2) {
      ++raw->lines;
    } else {
      for (long k = 1; k + 1 < corners; ++k) {
        raw->triangles.push_back(
            {index[0], index[static_cast<std::size_t>(k)], index[static_cast<std::size_t>(k + 1)]});
      }
    }
  }
  // a file of vertices alone is a point cloud
  if (faces == 0) raw->points = static_cast<int>(vertices);
  return true;
}

/// A PLY property: a scalar, or a list (count type, item type).
struct PlyProperty {
  std::string name;
  std::string type;        ///< the scalar's or the list items' type
  std::string count_type;  ///< empty for a scalar
};

/// A PLY element and its properties.
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

/// Bytes of a PLY scalar type (0 for an unknown one).
int PlyTypeSize(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 0;
}

/// Reads PLY values from an ascii or binary body, one at a time.
class PlyBody {
 public:
  PlyBody(std::string data, std::size_t start, int format)
      : data_(std::move(data)), at_(start), format_(format) {}

  /// The next value of `type`; false at the end of the data or on a malformed ascii number.
  bool Read(const std::string& type, double* value) {
    if (format_ == 0) {
      while (at_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[at_]))) ++at_;
      if (at_ >= data_.size()) return false;
      const std::size_t end = data_.find_first_of(" \t\r\n\v\f", at_);
      const std::string token =
          data_.substr(at_, end == std::string::npos ? std::string::npos : end - at_);
      at_ = end == std::string::npos ? data_.size() : end;
      char* stop = nullptr;
      *value = std::strtod(token.c_str(), &stop);
      return *stop == '\0';
    }
    const int size = PlyTypeSize(type);
    if (size == 0 || data_.size() - at_ < static_cast<std::size_t>(size)) return false;
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + at_, static_cast<std::size_t>(size));
    at_ += static_cast<std::size_t>(size);
    const bool little = format_ == 1;
    std::uint64_t bits = 0;
    for (int k = 0; k < size; ++k) {
      bits |= static_cast<std::uint64_t>(bytes[little ? k : size - 1 - k]) << (8 * k);
    }
    const bool is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" ||
                           type == "int" || type == "int32";
    if (type == "float" || type == "float32") {
      float f;
      const auto b32 = static_cast<std::uint32_t>(bits);
      std::memcpy(&f, &b32, 4);
      *value = f;
    } else if (type == "double" || type == "float64") {
      std::memcpy(value, &bits, 8);
    } else if (is_signed) {
      const int shift = 64 - 8 * size;
      *value = static_cast<double>(static_cast<std::int64_t>(bits << shift) >> shift);
    } else {
      *value = static_cast<double>(bits);
    }
    return true;
  }

  std::size_t remaining() const { return data_.size() - at_; }

 private:
  std::string data_;
  std::size_t at_;
  int format_;  ///< 0 ascii, 1 binary little endian, 2 binary big endian
};

/// Reads a PLY file (ascii or binary; the header was checked by CheckHeader) into `raw`: the
/// x, y, z of the "vertex" element and the "vertex_indices" (or "vertex_index") lists of the
/// "face" element, polygons fanned into triangles; other elements and properties are read and
/// skipped. Our own reader: assimp 5.2's allocates what malformed bodies declare and loops on
/// malformed headers (fuzz_mesh_ply). Returns false with `error` set for what it cannot read.
bool ReadPly(const std::string& path, const MeshLoadParams& params, RawMesh* raw,
             MeshLoadReport* report, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // the end_header line (not the words in a comment)
  const std::size_t marker = data.find("\nend_header");
  const std::size_t header_end = marker == std::string::npos ? marker : marker + 1;
  const std::size_t body =
      header_end == std::string::npos ? header_end : data.find('\n', header_end);
  if (body == std::string::npos) {
    *error = "PLY header has no end_header line";
    return false;
  }
  // the header
  std::istringstream lines(data.substr(0, body));
  std::string line;
  int format = 0;
  std::vector<PlyElement> elements;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    if (w[0] == "format" && w.size() >= 2) {
      format = w[1] == "ascii" ? 0 : w[1] == "binary_little_endian" ? 1 : 2;
    } else if (w[0] == "element" && w.size() == 3) {
      elements.push_back({w[1], ParseCount(w[2]).value_or(0), {}});
    } else if (w[0] == "property" && !elements.empty()) {
      if (w.size() == 5 && w[1] == "list") {
        elements.back().properties.push_back({w[4], w[3], w[2]});
      } else if (w.size() == 3) {
        elements.back().properties.push_back({w[2], w[1], ""});
      }
    }
  }
  PlyBody values(std::move(data), body + 1, format);
  auto fail = [&](const std::string& what) {
    *error = "PLY " + what;
    return false;
  };
  std::uint64_t vertices = 0;
  bool have_faces = false;
  for (const PlyElement& element : elements) {
    const bool vertex = element.name == "vertex", face = element.name == "face";
    if (vertex) {
      int found = 0;
      for (const PlyProperty& p : element.properties) {
        found += p.count_type.empty() && (p.name == "x" || p.name == "y" || p.name == "z");
      }
      if (found != 3) return fail("vertex element has no x, y and z");
      if (element.count > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
        return fail("vertex element has too many vertices");
      }
      vertices = element.count;
      report->input_vertices = static_cast<int>(element.count);
    }
    if (face) {
      have_faces = true;
      report->input_faces =
          static_cast<int>(std::min<std::uint64_t>(element.count, std::numeric_limits<int>::max()));
    }
    // every element takes at least one byte (CheckHeader compared the counts with the size)
    for (std::uint64_t e = 0; e < element.count; ++e) {
      Eigen::Vector3d position = Eigen::Vector3d::Zero();
      for (const PlyProperty& p : element.properties) {
        double value = 0.0;
        const std::string where = element.name + " " + std::to_string(e) + ": ";
        if (p.count_type.empty()) {
          if (!values.Read(p.type, &value)) return fail(where + "cannot read " + p.name);
          if (vertex && p.name == "x") position.x() = value;
          if (vertex && p.name == "y") position.y() = value;
          if (vertex && p.name == "z") position.z() = value;
          continue;
        }
        double count = 0.0;
        if (!values.Read(p.count_type, &count) || !(count >= 0.0) || count != std::floor(count)) {
          return fail(where + "cannot read the length of " + p.name);
        }
        const bool corners = face && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (corners && count > params.max_polygon_vertices) {
          std::ostringstream shown;
          shown << count;
          *error = "face " + std::to_string(e) + " has " + shown.str() + " corners (at most " +
                   std::to_string(params.max_polygon_vertices) + " are read)";
          return false;
        }
        // each item takes at least one byte
        if (count > static_cast<double>(values.remaining())) {
          return fail(where + "the list " + p.name + " is longer than the file");
        }
        std::vector<int> index;
        for (long k = 0; k < static_cast<long>(count); ++k) {
          if (!values.Read(p.type, &value)) return fail(where + "cannot read " + p.name);
          if (!corners) continue;
          if (!(value >= 0.0 && value < static_cast<double>(vertices)) ||
              value != std::floor(value)) {
            std::ostringstream shown;
            shown << value;
            return fail(where + "vertex index " + shown.str() + " out of range for " +
                        std::to_string(vertices) + " vertices");
          }
          index.push_back(static_cast<int>(value));
        }
        if (!corners) continue;
        if (index.size() == 1) {
          ++raw->points;
        } else if (index.size() == 2) {
          ++raw->lines;
        } else {
          for (std::size_t k = 1; k + 1 < index.size(); ++k) {
            raw->triangles.push_back({index[0], index[k], index[k + 1]});
          }
        }
      }
      if (vertex) raw->positions.push_back(position);
    }
  }
  // a file of vertices alone is a point cloud
  if (!have_faces) raw->points = static_cast<int>(vertices);
  return true;
}

/// Merges positions closer than `tolerance` (greedy, in input order, on a hash grid of cell
/// size >= tolerance). Returns the representative index of every position, the representatives
/// being the first position of each cluster.
std::vector<int> MergeByPosition(const std::vector<Eigen::Vector3d>& positions, double tolerance,
                                 double diagonal, const Eigen::Vector3d& lower) {
  const int n = static_cast<int>(positions.size());
  std::vector<int> representative(n);
  // a cell never smaller than the floating-point resolution keeps the cell indices in range
  const double cell = std::max({tolerance, diagonal * 1e-15, 1e-300});
  using Key = std::array<std::int64_t, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& key) const {
      std::size_t h = 0;
      for (std::int64_t k : key) {
        h ^= std::hash<std::int64_t>()(k) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      }
      return h;
    }
  };
  std::unordered_map<Key, std::vector<int>, KeyHash> grid;
  grid.reserve(positions.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d q = (positions[i] - lower) / cell;
    const Key key = {static_cast<std::int64_t>(std::floor(q.x())),
                     static_cast<std::int64_t>(std::floor(q.y())),
                     static_cast<std::int64_t>(std::floor(q.z()))};
    // look for an earlier representative in the 27 neighbouring cells
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (int r : it->second) {
            if ((positions[r] - positions[i]).norm() <= tolerance) {
              found = r;
              break;
            }
          }
        }
      }
    }
    if (found >= 0) {
      representative[i] = found;
    } else {
      representative[i] = i;
      grid[key].push_back(i);
    }
  }
  return representative;
}

/// Merges, drops degenerate and unused, checks finiteness and orients the triangles of `raw`
/// into `loaded` (whose report has its input counts); `path` names the mesh in errors.
void CleanRawMesh(const RawMesh& raw, const std::string& path, const MeshLoadParams& params,
                  LoadedMesh* loaded);

}  // namespace

LoadedMesh LoadMesh(const std::string& path, const MeshLoadParams& params) {
  namespace fs = std::filesystem;
  LoadedMesh result;
  MeshLoadReport& report = result.report;

  // check the path before assimp sees it
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw MeshError(path + ": file not found");
  if (fs::is_directory(status)) throw MeshError(path + ": is a directory, not a mesh file");
  // a FIFO or a device would block or never end
  if (!fs::is_regular_file(status)) throw MeshError(path + ": not a regular file");
  if (!std::ifstream(path, std::ios::binary).is_open()) {
    throw MeshError(path + ": cannot read: permission denied or not a regular file");
  }
  const std::uintmax_t file_size = fs::file_size(path, ec);
  if (ec) throw MeshError(path + ": cannot read: " + ec.message());
  if (const std::string problem = CheckHeader(path, file_size); !problem.empty()) {
    throw MeshError(path + ": cannot read: " + problem);
  }

  // import; assimp catches most loader exceptions itself, the rest are caught here
  RawMesh raw;
  std::string error;
  bool imported = false;
  const std::string extension = Lower(fs::path(path).extension().string());
  try {
    if (extension == ".off") {
      imported = ReadOff(path, params, &raw, &report, &error);
    } else if (extension == ".ply") {
      imported = ReadPly(path, params, &raw, &report, &error);
    } else {
      imported = ImportWithAssimp(path, params, &raw, &report, &error);
    }
  } catch (const std::bad_alloc&) {
    error = "out of memory";
  } catch (const std::exception& e) {
    error = OneLine(e.what());
  } catch (...) {
    error = "unknown error";
  }
  if (!imported) throw MeshError(path + ": cannot read: " + error);
  report.dropped_lines_points = raw.points + raw.lines;
  if (raw.triangles.empty()) {
    throw MeshError(path + ": no triangles (" + std::to_string(raw.points) + " points, " +
                    std::to_string(raw.lines) + " lines dropped)");
  }
  CleanRawMesh(raw, path, params, &result);
  return result;
}

LoadedMesh CleanMesh(const Points3& vertices, const Triangles& triangles, const std::string& name,
                     const MeshLoadParams& params) {
  LoadedMesh result;
  result.report.input_vertices = static_cast<int>(vertices.rows());
  result.report.input_faces = static_cast<int>(triangles.rows());
  RawMesh raw;
  raw.positions.reserve(vertices.rows());
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    raw.positions.push_back(vertices.row(i).transpose());
  }
  raw.triangles.reserve(triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (triangles(f, k) < 0 || triangles(f, k) >= vertices.rows()) {
        throw MeshError(name + ": face " + std::to_string(f) + " has vertex index " +
                        std::to_string(triangles(f, k)) + ", out of range for " +
                        std::to_string(vertices.rows()) + " vertices");
      }
    }
    raw.triangles.push_back({triangles(f, 0), triangles(f, 1), triangles(f, 2)});
  }
  if (raw.triangles.empty()) throw MeshError(name + ": no triangles (no faces given)");
  CleanRawMesh(raw, name, params, &result);
  return result;
}

namespace {

void CleanRawMesh(const RawMesh& raw, const std::string& path, const MeshLoadParams& params,
                  LoadedMesh* loaded) {
  LoadedMesh& result = *loaded;
  MeshLoadReport& report = result.report;

  // every vertex of a triangle must be finite
  std::vector<char> referenced(raw.positions.size(), 0);
  for (const auto& t : raw.triangles) {
    for (int k : t) referenced[k] = 1;
  }
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    if (referenced[i] && !raw.positions[i].allFinite()) {
      throw MeshError(path + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
  }

  // bounding box of the finite positions sets the default merge distance
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d upper = -lower;
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    if (!raw.positions[i].allFinite()) continue;
    lower = lower.cwiseMin(raw.positions[i]);
    upper = upper.cwiseMax(raw.positions[i]);
  }
  const double diagonal = (upper - lower).norm();
  const double tolerance =
      params.merge_distance > 0.0 ? params.merge_distance : kRelativeMergeDistance * diagonal;

  // merge by position; non-finite positions are unreferenced and merged with nothing
  std::vector<Eigen::Vector3d> finite = raw.positions;
  for (auto& p : finite) {
    if (!p.allFinite()) p = lower;
  }
  std::vector<int> representative = MergeByPosition(finite, tolerance, diagonal, lower);
  for (std::size_t i = 0; i < raw.positions.size(); ++i) {
    if (!raw.positions[i].allFinite()) representative[i] = static_cast<int>(i);
  }
  int distinct = 0;
  for (std::size_t i = 0; i < representative.size(); ++i) {
    if (representative[i] == static_cast<int>(i)) ++distinct;
  }
  report.merged_vertices = std::max(0, report.input_vertices - distinct);

  // drop triangles that became degenerate: repeated indices or a zero cross product
  std::vector<std::array<int, 3>> kept;
  kept.reserve(raw.triangles.size());
  for (const auto& t : raw.triangles) {
    const std::array<int, 3> m = {representative[t[0]], representative[t[1]], representative[t[2]]};
    if (m[0] == m[1] || m[1] == m[2] || m[2] == m[0]) {
      ++report.dropped_degenerate;
      continue;
    }
    const Eigen::Vector3d cross = (raw.positions[m[1]] - raw.positions[m[0]])
                                      .cross(raw.positions[m[2]] - raw.positions[m[0]]);
    if (cross.squaredNorm() == 0.0) {
      ++report.dropped_degenerate;
      continue;
    }
    kept.push_back(m);
  }
  if (kept.empty()) {
    throw MeshError(path + ": no triangles (all " + std::to_string(raw.triangles.size()) +
                    " triangles have zero area)");
  }

  // keep the referenced representatives, in input order
  std::vector<char> used(raw.positions.size(), 0);
  for (const auto& t : kept) {
    for (int k : t) used[k] = 1;
  }
  std::vector<int> new_index(raw.positions.size(), -1);
  int count = 0;
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (used[i]) new_index[i] = count++;
  }
  report.unused_vertices = distinct - count;

  TriangleMesh& mesh = result.mesh;
  mesh.vertices.resize(count, 3);
  for (std::size_t i = 0; i < new_index.size(); ++i) {
    if (new_index[i] >= 0) mesh.vertices.row(new_index[i]) = raw.positions[i].transpose();
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t f = 0; f < kept.size(); ++f) {
    for (int k = 0; k < 3; ++k) mesh.triangles(f, k) = new_index[kept[f][k]];
  }

  // consistent, outward windings
  if (params.orient_outward) {
    const OrientationReport orientation = OrientOutward(&mesh);
    report.flipped_triangles = orientation.flipped_triangles;
    report.inverted_components = orientation.inverted_components;
    report.conflicting_triangles = orientation.conflicting_triangles;
  }
}

}  // namespace

}  // namespace grasp::geometry
