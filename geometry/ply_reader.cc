#include "geometry/ply_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <vector>

#include "geometry/mesh_file_text.h"

namespace grasp::geometry::internal {
namespace {

/// A PLY scalar type, resolved once from its name.
struct PlyType {
  int size = 0;  ///< bytes; 0 for an unknown type
  bool is_signed = false, is_float = false;
};

/// The type named `name` ("uchar", "float32", ...).
PlyType ResolvePlyType(const std::string& name) {
  PlyType type;
  if (name == "char" || name == "uchar" || name == "int8" || name == "uint8") type.size = 1;
  if (name == "short" || name == "ushort" || name == "int16" || name == "uint16") type.size = 2;
  if (name == "int" || name == "uint" || name == "int32" || name == "uint32" || name == "float" ||
      name == "float32") {
    type.size = 4;
  }
  if (name == "double" || name == "float64") type.size = 8;
  type.is_signed = name == "char" || name == "int8" || name == "short" || name == "int16" ||
                   name == "int" || name == "int32";
  type.is_float = name == "float" || name == "float32" || name == "double" || name == "float64";
  return type;
}

/// What a property holds for the reader.
enum class PlyRole { kOther, kX, kY, kZ, kCorners };

/// A PLY property: a scalar, or a list (count type, item type).
struct PlyProperty {
  std::string name;
  std::string type;        ///< the scalar's or the list items' type
  std::string count_type;  ///< empty for a scalar
  PlyType item;            ///< `type`, resolved
  PlyType count;           ///< `count_type`, resolved
  PlyRole role = PlyRole::kOther;
};

/// A PLY element and its properties.
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

/// Reads PLY values from an ascii or binary body, one at a time.
class PlyBody {
 public:
  PlyBody(std::string data, std::size_t start, int format)
      : data_(std::move(data)), at_(start), format_(format) {}

  /// The next value of `type`; false at the end of the data or on a malformed ascii number.
  bool Read(const PlyType& type, double* value) {
    if (format_ == 0) {
      while (at_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[at_]))) ++at_;
      if (at_ >= data_.size()) return false;
      // strtod stops at the token's end at the latest (the data ends with a NUL)
      const char* begin = data_.c_str() + at_;
      char* stop = nullptr;
      *value = std::strtod(begin, &stop);
      const std::size_t end = data_.find_first_of(" \t\r\n\v\f", at_);
      at_ = end == std::string::npos ? data_.size() : end;
      return stop == data_.c_str() + at_;
    }
    const int size = type.size;
    if (size == 0 || data_.size() - at_ < static_cast<std::size_t>(size)) return false;
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + at_, static_cast<std::size_t>(size));
    at_ += static_cast<std::size_t>(size);
    const bool little = format_ == 1;
    std::uint64_t bits = 0;
    for (int k = 0; k < size; ++k) {
      bits |= static_cast<std::uint64_t>(bytes[little ? k : size - 1 - k]) << (8 * k);
    }
    if (type.is_float && size == 4) {
      float f;
      const auto b32 = static_cast<std::uint32_t>(bits);
      std::memcpy(&f, &b32, 4);
      *value = f;
    } else if (type.is_float) {
      std::memcpy(value, &bits, 8);
    } else if (type.is_signed) {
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

/// A PLY header: its format (0 ascii, 1 binary little endian, 2 binary big endian) and
/// elements.
struct PlyHeader {
  int format = 0;
  std::vector<PlyElement> elements;
};

/// Parses the header lines (checked by CheckHeader) before the body.
PlyHeader ParsePlyHeader(const std::string& text) {
  PlyHeader header;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    if (w[0] == "format" && w.size() >= 2) {
      header.format = w[1] == "ascii" ? 0 : w[1] == "binary_little_endian" ? 1 : 2;
    } else if (w[0] == "element" && w.size() == 3) {
      header.elements.push_back({w[1], ParseCount(w[2]).value_or(0), {}});
    } else if (w[0] == "property" && !header.elements.empty()) {
      PlyElement& element = header.elements.back();
      if (w.size() == 5 && w[1] == "list") {
        element.properties.push_back({w[4], w[3], w[2], ResolvePlyType(w[3]),
                                      ResolvePlyType(w[2]), PlyRole::kOther});
        if (element.name == "face" && (w[4] == "vertex_indices" || w[4] == "vertex_index")) {
          element.properties.back().role = PlyRole::kCorners;
        }
      } else if (w.size() == 3) {
        element.properties.push_back({w[2], w[1], "", ResolvePlyType(w[1]), {}, PlyRole::kOther});
        if (element.name == "vertex") {
          element.properties.back().role = w[2] == "x"   ? PlyRole::kX
                                           : w[2] == "y" ? PlyRole::kY
                                           : w[2] == "z" ? PlyRole::kZ
                                                         : PlyRole::kOther;
        }
      }
    }
  }
  return header;
}

/// Reads list property p of element e of `element` (a face's corners into `raw`: a point, a
/// line, or a polygon fanned into triangles; other lists skipped).
bool ReadPlyList(PlyBody* values, const PlyElement& element, std::uint64_t e, const PlyProperty& p,
                 std::uint64_t vertices, const MeshLoadParams& params, RawMesh* raw,
                 std::vector<int>* corner_buffer, std::string* error) {
  auto fail = [&](const std::string& what) {
    *error = "PLY " + what;
    return false;
  };
  const auto where = [&] { return element.name + " " + std::to_string(e) + ": "; };
  double count = 0.0, value = 0.0;
  if (!values->Read(p.count, &count) || !(count >= 0.0) || count != std::floor(count)) {
    return fail(where() + "cannot read the length of " + p.name);
  }
  const bool corners = p.role == PlyRole::kCorners;
  if (corners && count > params.max_polygon_vertices) {
    std::ostringstream shown;
    shown << count;
    *error = "face " + std::to_string(e) + " has " + shown.str() + " corners (at most " +
             std::to_string(params.max_polygon_vertices) + " are read)";
    return false;
  }
  // each item takes at least one byte
  if (count > static_cast<double>(values->remaining())) {
    return fail(where() + "the list " + p.name + " is longer than the file");
  }
  std::vector<int>& index = *corner_buffer;
  index.clear();
  for (long k = 0; k < static_cast<long>(count); ++k) {
    if (!values->Read(p.item, &value)) return fail(where() + "cannot read " + p.name);
    if (!corners) continue;
    if (!(value >= 0.0 && value < static_cast<double>(vertices)) || value != std::floor(value)) {
      std::ostringstream shown;
      shown << value;
      return fail(where() + "vertex index " + shown.str() + " out of range for " +
                  std::to_string(vertices) + " vertices");
    }
    index.push_back(static_cast<int>(value));
  }
  if (!corners) return true;
  if (index.size() == 1) {
    ++raw->points;
  } else if (index.size() == 2) {
    ++raw->lines;
  } else {
    for (std::size_t k = 1; k + 1 < index.size(); ++k) {
      raw->triangles.push_back({index[0], index[k], index[k + 1]});
    }
  }
  return true;
}

}  // namespace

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
  const PlyHeader header = ParsePlyHeader(data.substr(0, body));
  PlyBody values(std::move(data), body + 1, header.format);
  auto fail = [&](const std::string& what) {
    *error = "PLY " + what;
    return false;
  };
  std::uint64_t vertices = 0;
  bool have_faces = false;
  for (const PlyElement& element : header.elements) {
    const bool vertex = element.name == "vertex", face = element.name == "face";
    if (vertex) {
      int found = 0;
      for (const PlyProperty& p : element.properties) found += p.role != PlyRole::kOther;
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
    if (vertex) raw->positions.reserve(element.count);
    if (face) raw->triangles.reserve(std::min<std::uint64_t>(element.count, values.remaining()));
    std::vector<int> corners;
    for (std::uint64_t e = 0; e < element.count; ++e) {
      Eigen::Vector3d position = Eigen::Vector3d::Zero();
      for (const PlyProperty& p : element.properties) {
        double value = 0.0;
        if (p.count_type.empty()) {
          if (!values.Read(p.item, &value)) {
            return fail(element.name + " " + std::to_string(e) + ": cannot read " + p.name);
          }
          if (p.role == PlyRole::kX) position.x() = value;
          if (p.role == PlyRole::kY) position.y() = value;
          if (p.role == PlyRole::kZ) position.z() = value;
          continue;
        }
        if (!ReadPlyList(&values, element, e, p, vertices, params, raw, &corners, error)) {
          return false;
        }
      }
      if (vertex) raw->positions.push_back(position);
    }
  }
  // a file of vertices alone is a point cloud
  if (!have_faces) raw->points = static_cast<int>(vertices);
  return true;
}

}  // namespace grasp::geometry::internal
