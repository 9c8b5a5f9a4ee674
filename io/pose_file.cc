#include "io/pose_file.h"

#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <regex>

#include "io/acronym_file.h"
#include "io/document_reader.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/json.h"
#include "io/plan_checks.h"
#include "io/plan_document.h"

namespace grasp::io {
namespace {

constexpr char kHdf5Signature[] = "\x89HDF\r\n\x1a\n";
constexpr char kNpySignature[] = "\x93NUMPY";

/// Poses from 16 numbers each, row by row.
std::vector<Eigen::Isometry3d> PosesOfRows(const std::vector<double>& values) {
  std::vector<Eigen::Isometry3d> poses(values.size() / 16);
  for (std::size_t p = 0; p < poses.size(); ++p) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m(i, j) = values[16 * p + 4 * i + j];
    }
    poses[p].matrix() = m;
  }
  return poses;
}

/// The count a file may hold.
void CheckCount(std::size_t count, const std::string& where) {
  if (count == 0) throw InputError(where + ": holds no pose");
  if (count > kMaxPoses) {
    throw InputError(where + ": holds " + std::to_string(count) + " poses, more than " +
                     std::to_string(kMaxPoses) + " (split the file)");
  }
}

/// {"poses": [...]} or a plan document's grasps.
std::vector<Eigen::Isometry3d> ReadJsonPoses(const std::string& text, const std::string& where,
                                             std::string* format) {
  const Json doc = ParseJson(text, where);
  if (!doc.is_object()) throw InputError(where + ": must hold a JSON object with \"poses\"");
  const DocumentNode root(doc, where);
  std::vector<Eigen::Isometry3d> poses;
  if (root.Has("poses")) {
    *format = "json";
    const DocumentNode list = root.Get("poses");
    const std::size_t n = list.Size("a list of 4x4 matrices");
    CheckCount(n, where);
    for (std::size_t i = 0; i < n; ++i) poses.push_back(MatrixFromRows(list.At(i)));
  } else if (root.Has("grasps")) {
    *format = "plan";
    const DocumentNode list = root.Get("grasps");
    const std::size_t n = list.Size("a list of grasps");
    CheckCount(n, where);
    for (std::size_t i = 0; i < n; ++i) {
      poses.push_back(MatrixFromRows(list.At(i).Get("pose").Get("matrix")));
    }
  } else {
    throw InputError(where + ": has no \"poses\" (nor the \"grasps\" of a plan document)");
  }
  return poses;
}

/// Silences HDF5's error printing while it lives, and closes what it opened.
class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::string& where) : where_(where) {
    H5Eget_auto2(H5E_DEFAULT, &saved_handler_, &saved_data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Hdf5Reader() {
    if (space_ >= 0) H5Sclose(space_);
    if (set_ >= 0) H5Dclose(set_);
    if (file_ >= 0) H5Fclose(file_);
    H5Eset_auto2(H5E_DEFAULT, saved_handler_, saved_data_);
  }
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  /// The (N, 4, 4) dataset `name`, row by row.
  std::vector<double> Transforms(const std::string& path, const char* name) {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file_ < 0) throw InputError(where_ + ": HDF5 cannot open it");
    if (H5Lexists(file_, "grasps", H5P_DEFAULT) <= 0 || H5Lexists(file_, name, H5P_DEFAULT) <= 0) {
      throw InputError(where_ + ": has no dataset '" + name + "' (the ACRONYM layout)");
    }
    set_ = H5Dopen2(file_, name, H5P_DEFAULT);
    if (set_ < 0) throw InputError(where_ + ": '" + name + "' is not a dataset");
    const hid_t type = H5Dget_type(set_);
    const H5T_class_t type_class = type >= 0 ? H5Tget_class(type) : H5T_NO_CLASS;
    if (type >= 0) H5Tclose(type);
    if (type_class != H5T_FLOAT) {
      throw InputError(where_ + ": '" + name + "' must hold floating-point numbers");
    }
    space_ = H5Dget_space(set_);
    hsize_t dims[3] = {0, 0, 0};
    if (space_ < 0 || H5Sget_simple_extent_ndims(space_) != 3 ||
        H5Sget_simple_extent_dims(space_, dims, nullptr) != 3 || dims[1] != 4 || dims[2] != 4) {
      throw InputError(where_ + ": '" + name + "' must have the shape (N, 4, 4)");
    }
    CheckCount(dims[0], where_);
    std::vector<double> values(dims[0] * 16);
    if (H5Dread(set_, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
      throw InputError(where_ + ": HDF5 cannot read '" + name + "'");
    }
    return values;
  }

  /// The scalar float dataset `name`, when the file has one.
  std::optional<double> Scalar(const char* name) {
    if (H5Lexists(file_, "gripper", H5P_DEFAULT) <= 0 || H5Lexists(file_, name, H5P_DEFAULT) <= 0) {
      return std::nullopt;
    }
    const hid_t set = H5Dopen2(file_, name, H5P_DEFAULT);
    if (set < 0) return std::nullopt;
    const hid_t space = H5Dget_space(set);
    double value = std::numeric_limits<double>::quiet_NaN();
    const bool ok = space >= 0 && H5Sget_simple_extent_npoints(space) == 1 &&
                    H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value) >= 0;
    if (space >= 0) H5Sclose(space);
    H5Dclose(set);
    if (!ok || !std::isfinite(value)) {
      throw InputError(where_ + ": '" + name + "' must be one finite number");
    }
    return value;
  }

 private:
  std::string where_;
  H5E_auto2_t saved_handler_ = nullptr;
  void* saved_data_ = nullptr;
  hid_t file_ = -1;
  hid_t set_ = -1;
  hid_t space_ = -1;
};

/// The value of `key` in a .npy header's dictionary (the text after "'key':").
std::string NpyField(const std::string& header, const std::string& key, const std::string& where) {
  const std::regex pattern("['\"]" + key + "['\"]\\s*:\\s*('[^']*'|\"[^\"]*\"|\\([^)]*\\)|\\w+)");
  std::smatch match;
  if (!std::regex_search(header, match, pattern)) {
    throw InputError(where + ": the .npy header has no '" + key + "'");
  }
  return match[1].str();
}

/// A .npy file's (N, 4, 4) or (4, 4) array, row by row.
std::vector<double> ReadNpy(const std::string& bytes, const std::string& where) {
  // magic, version, header length, header, data
  if (bytes.size() < 10) throw InputError(where + ": truncated .npy header");
  const int major = static_cast<unsigned char>(bytes[6]);
  std::size_t length = 0, offset = 0;
  if (major == 1) {
    length = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw InputError(where + ": truncated .npy header");
    for (int i = 3; i >= 0; --i) length = (length << 8) | static_cast<unsigned char>(bytes[8 + i]);
    offset = 12;
  } else {
    throw InputError(where + ": .npy format version " + std::to_string(major) +
                     " is not supported (1, 2 or 3)");
  }
  if (length > bytes.size() - offset) throw InputError(where + ": truncated .npy header");
  const std::string header = bytes.substr(offset, length);
  offset += length;

  std::string descr = NpyField(header, "descr", where);
  descr = descr.substr(1, descr.size() - 2);
  std::size_t item = 0;
  if (descr == "<f8") {
    item = 8;
  } else if (descr == "<f4") {
    item = 4;
  } else {
    throw InputError(where + ": dtype '" + descr +
                     "' is not supported (little-endian float64 '<f8' or float32 '<f4')");
  }
  if (NpyField(header, "fortran_order", where) != "False") {
    throw InputError(where + ": a Fortran-order array is not supported (save it in C order)");
  }
  const std::string shape_text = NpyField(header, "shape", where);
  std::vector<std::size_t> shape;
  const std::regex number("\\d+");
  for (auto it = std::sregex_iterator(shape_text.begin(), shape_text.end(), number);
       it != std::sregex_iterator(); ++it) {
    const std::string digits = it->str();
    if (digits.size() > 12) throw InputError(where + ": shape " + shape_text + " is too large");
    shape.push_back(std::stoull(digits));
  }
  if (shape.size() == 2) shape.insert(shape.begin(), 1);
  if (shape.size() != 3 || shape[1] != 4 || shape[2] != 4) {
    throw InputError(where + ": shape " + shape_text + " must be (N, 4, 4) or (4, 4)");
  }
  CheckCount(shape[0], where);
  const std::size_t count = shape[0] * 16;
  if (bytes.size() - offset != count * item) {
    throw InputError(where + ": holds " + std::to_string(bytes.size() - offset) +
                     " data bytes where shape " + shape_text + " needs " +
                     std::to_string(count * item));
  }
  std::vector<double> values(count);
  const char* data = bytes.data() + offset;
  for (std::size_t i = 0; i < count; ++i) {
    if (item == 8) {
      double v;
      std::memcpy(&v, data + 8 * i, 8);
      values[i] = v;
    } else {
      float v;
      std::memcpy(&v, data + 4 * i, 4);
      values[i] = v;
    }
  }
  return values;
}

}  // namespace

const char* ToString(PoseFrame frame) { return frame == PoseFrame::kAcronym ? "acronym" : "grasp"; }

PoseFrame PoseFrameFromString(const std::string& text, const std::string& option) {
  if (text == "grasp") return PoseFrame::kGrasp;
  if (text == "acronym") return PoseFrame::kAcronym;
  throw InputError(option + " '" + text + "': must be grasp or acronym");
}

PoseFile ReadPoseFile(const PoseFileRequest& request) {
  const std::string where = "poses file '" + request.path + "'";
  CheckInputFile(request.path, "poses file");
  PoseFile out;
  out.tcp_offset = request.tcp_offset;
  std::vector<Eigen::Isometry3d> poses;
  std::string head(8, '\0');
  {
    std::ifstream in(request.path, std::ios::binary);
    if (!in) throw InputError(where + ": cannot be opened");
    in.read(head.data(), 8);
    head.resize(static_cast<std::size_t>(in.gcount()));
  }
  if (head.size() == 8 && head.compare(0, 8, kHdf5Signature, 8) == 0) {
    out.format = "acronym_hdf5";
    out.frame = request.frame.value_or(PoseFrame::kAcronym);
    Hdf5Reader reader(where);
    poses = PosesOfRows(reader.Transforms(request.path, "grasps/transforms"));
    if (const std::optional<double> offset = reader.Scalar("gripper/tcp_offset")) {
      out.tcp_offset = *offset;
    }
  } else if (head.size() >= 6 && head.compare(0, 6, kNpySignature, 6) == 0) {
    out.format = "npy";
    out.frame = request.frame.value_or(PoseFrame::kGrasp);
    poses =
        PosesOfRows(ReadNpy(ReadInputFile(request.path, "poses file", kMaxInputFileBytes), where));
  } else {
    out.frame = request.frame.value_or(PoseFrame::kGrasp);
    poses = ReadJsonPoses(ReadInputFile(request.path, "poses file"), where, &out.format);
  }

  const Eigen::Isometry3d X_HG = AcronymRootFrame(out.tcp_offset).inverse();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    CheckRigidPose(poses[i], where + ": pose " + std::to_string(i));
    out.X_OG.push_back(out.frame == PoseFrame::kAcronym ? poses[i] * X_HG : poses[i]);
  }
  return out;
}

}  // namespace grasp::io
