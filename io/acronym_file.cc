#include "io/acronym_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gripper/kinematic_gripper.h"
#include "io/database_records.h"
#include "io/input_error.h"
#include "io/json.h"
#include "io/object_loader.h"

namespace grasp::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Writes datasets into an HDF5 file held in memory (the core driver, no backing file).
class Writer {
 public:
  explicit Writer(const std::string& where) : where_(where) {
    // HDF5 prints its error stack by default: failures become one-line errors instead
    H5Eget_auto2(H5E_DEFAULT, &saved_handler_, &saved_data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    fapl_ = Check(H5Pcreate(H5P_FILE_ACCESS), "file access list");
    Check(H5Pset_fapl_core(fapl_, 1 << 20, 0), "core driver");
    file_ = Check(H5Fcreate("acronym.h5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl_), "file");
    lcpl_ = Check(H5Pcreate(H5P_LINK_CREATE), "link list");
    Check(H5Pset_create_intermediate_group(lcpl_, 1), "intermediate groups");
  }
  ~Writer() {
    if (lcpl_ >= 0) H5Pclose(lcpl_);
    if (file_ >= 0) H5Fclose(file_);
    if (fapl_ >= 0) H5Pclose(fapl_);
    H5Eset_auto2(H5E_DEFAULT, saved_handler_, saved_data_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  void Doubles(const std::string& path, const std::vector<hsize_t>& dims,
               const std::vector<double>& data) {
    Write(path, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data.data(), data.size());
  }
  void Ints(const std::string& path, const std::vector<std::int64_t>& data) {
    Write(path, {data.size()}, H5T_STD_I64LE, H5T_NATIVE_INT64, data.data(), data.size());
  }
  void Bytes(const std::string& path, const std::vector<std::int8_t>& data) {
    Write(path, {data.size()}, H5T_STD_I8LE, H5T_NATIVE_INT8, data.data(), data.size());
  }
  void Double(const std::string& path, double value) { Doubles(path, {}, {value}); }

  /// A scalar variable-length UTF-8 string, as h5py writes Python strings.
  void String(const std::string& path, const std::string& value) {
    const hid_t type = Check(H5Tcopy(H5T_C_S1), path);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t set = H5Dcreate2(file_, path.c_str(), type, space, lcpl_, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = value.c_str();
    const herr_t status = set >= 0 ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text) : -1;
    if (set >= 0) H5Dclose(set);
    H5Sclose(space);
    H5Tclose(type);
    Check(status, path);
  }

  /// A 1-D dataset of variable-length UTF-8 strings.
  void Strings(const std::string& path, const std::vector<std::string>& values) {
    const hid_t type = Check(H5Tcopy(H5T_C_S1), path);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    std::vector<const char*> texts;
    for (const std::string& v : values) texts.push_back(v.c_str());
    const hsize_t dims[1] = {values.size()};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t set = H5Dcreate2(file_, path.c_str(), type, space, lcpl_, H5P_DEFAULT, H5P_DEFAULT);
    herr_t status = set;
    if (set >= 0 && !texts.empty()) {
      status = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, texts.data());
    }
    if (set >= 0) H5Dclose(set);
    H5Sclose(space);
    H5Tclose(type);
    Check(status, path);
  }

  /// The file's bytes.
  std::string Image() {
    Check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
    const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
    Check(size, "image");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    Check(H5Fget_file_image(file_, bytes.data(), bytes.size()), "image");
    return bytes;
  }

 private:
  template <typename T>
  T Check(T status, const std::string& what) const {
    if (status < 0) throw InputError(where_ + ": HDF5 failed to write " + what);
    return status;
  }
  void Write(const std::string& path, const std::vector<hsize_t>& dims, hid_t file_type,
             hid_t memory_type, const void* data, std::size_t count) {
    const hid_t space = dims.empty()
                            ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    Check(space, path);
    const hid_t set =
        H5Dcreate2(file_, path.c_str(), file_type, space, lcpl_, H5P_DEFAULT, H5P_DEFAULT);
    herr_t status = set;
    if (set >= 0 && count > 0) {
      status = H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    }
    if (set >= 0) H5Dclose(set);
    H5Sclose(space);
    Check(status, path);
  }

  std::string where_;
  H5E_auto2_t saved_handler_ = nullptr;
  void* saved_data_ = nullptr;
  hid_t fapl_ = -1;
  hid_t file_ = -1;
  hid_t lcpl_ = -1;
};

/// The 16 entries of a pose, row by row.
void AppendMatrix(const Eigen::Isometry3d& X, std::vector<double>* out) {
  const Eigen::Matrix4d m = X.matrix();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out->push_back(m(i, j));
  }
}

/// A 4 x 4 pose written as rows (the plan JSON's `root_pose`).
Eigen::Isometry3d PoseOfRows(const Json& rows, const std::string& where) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (!rows.is_array() || rows.size() != 4) throw InputError(where + ": root_pose is not 4 x 4");
  for (int i = 0; i < 3; ++i) {
    if (!rows[i].is_array() || rows[i].size() != 4) {
      throw InputError(where + ": root_pose is not 4 x 4");
    }
    for (int j = 0; j < 4; ++j) {
      if (!rows[i][j].is_number()) throw InputError(where + ": root_pose holds a non-number");
      X.matrix()(i, j) = rows[i][j].get<double>();
    }
  }
  return X;
}

}  // namespace

double AcronymTcpOffset(const std::string& gripper_name) {
  return gripper_name == "panda" ? kPandaTcpOffset : 0.0;
}

double AcronymTcpOffset(const gripper::Gripper& gripper) {
  if (gripper.kinematic) return -gripper.kinematic->X_GRoot.translation().z();
  return AcronymTcpOffset(gripper.name());
}

Eigen::Isometry3d AcronymRootFrame(double tcp_offset) {
  Eigen::Isometry3d X_GH = Eigen::Isometry3d::Identity();
  // x_H = y_G (closing), y_H = -x_G, z_H = z_G (approach)
  X_GH.linear().col(0) = Eigen::Vector3d::UnitY();
  X_GH.linear().col(1) = -Eigen::Vector3d::UnitX();
  X_GH.linear().col(2) = Eigen::Vector3d::UnitZ();
  X_GH.translation() = Eigen::Vector3d(0, 0, -tcp_offset);
  return X_GH;
}

namespace {

/// URDF grippers: the root link's poses (X_ORoot, one per grasp) and the joints by name.
void WriteUrdfJoints(const std::vector<Json>& stored_grasps,
                     const std::vector<Eigen::Isometry3d>& X_ORoot, Writer* file) {
  const std::size_t n = X_ORoot.size();
  std::vector<double> root_transforms;
  for (const Eigen::Isometry3d& X : X_ORoot) AppendMatrix(X, &root_transforms);
  file->Doubles("grasps/root_transforms", {n, 4, 4}, root_transforms);
  std::vector<std::string> names;
  const Json first_joints = stored_grasps[0].value("joints", Json::object());
  for (const auto& [name, value] : first_joints.items()) names.push_back(name);
  std::vector<double> joints(n * names.size(), kNaN), open_joints(n * names.size(), kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < names.size(); ++j) {
      const Json q = stored_grasps[i].value("joints", Json::object());
      const Json q_open = stored_grasps[i].value("open_joints", Json::object());
      if (q.contains(names[j]) && q[names[j]].is_number()) {
        joints[i * names.size() + j] = q[names[j]].get<double>();
      }
      if (q_open.contains(names[j]) && q_open[names[j]].is_number()) {
        open_joints[i * names.size() + j] = q_open[names[j]].get<double>();
      }
    }
  }
  file->Doubles("grasps/joints", {n, names.size()}, joints);
  file->Doubles("grasps/open_joints", {n, names.size()}, open_joints);
  file->Strings("gripper/joint_names", names);
}

/// Our scores of the n grasps; ACRONYM's grasps/qualities/flex/... are left out (nothing here ran
/// FleX).
void WriteQualities(const database::StoredResult& stored, std::size_t n, Writer* file) {
  const std::string qualities = "grasps/qualities/disturbance/";
  std::vector<double> min_radius_exact, min_radius, volume, epsilon, gws_volume;
  std::vector<std::int8_t> force_closure;
  for (const database::GraspRecord& record : stored.result.grasps) {
    min_radius_exact.push_back(record.scores.min_radius_exact);
    min_radius.push_back(record.scores.min_radius);
    volume.push_back(record.scores.volume);
    epsilon.push_back(record.scores.epsilon);
    gws_volume.push_back(record.scores.gws_volume);
    force_closure.push_back(record.scores.force_closure ? 1 : 0);
  }
  file->Doubles(qualities + "min_radius_exact", {n}, min_radius_exact);
  file->Doubles(qualities + "min_radius", {n}, min_radius);
  file->Doubles(qualities + "volume", {n}, volume);
  file->Doubles(qualities + "epsilon", {n}, epsilon);
  file->Doubles(qualities + "gws_volume", {n}, gws_volume);
  file->Bytes(qualities + "force_closure", force_closure);
}

/// The physics validations of the n grasps (grasp validate --db), where there are any.
void WriteValidations(const database::StoredResult& stored, std::size_t n, Writer* file) {
  const bool validated =
      std::any_of(stored.result.grasps.begin(), stored.result.grasps.end(),
                  [](const database::GraspRecord& g) { return g.validation.has_value(); });
  if (validated) {
    const std::string mujoco = "grasps/qualities/mujoco/";
    std::vector<std::int8_t> in_gripper;
    std::vector<double> breaking, predicted, ratio;
    for (const database::GraspRecord& record : stored.result.grasps) {
      const std::optional<database::ValidationRecord>& v = record.validation;
      in_gripper.push_back(v ? (v->hold_success ? 1 : 0) : -1);
      // +inf: no slip up to the push limit; NaN: no push ran
      const bool pushed = v && v->status == "ok";
      breaking.push_back(!pushed ? kNaN : v->breaking_force ? *v->breaking_force : kInf);
      predicted.push_back(v && v->status != "no_prediction" ? v->predicted_force : kNaN);
      ratio.push_back(v && v->force_ratio ? *v->force_ratio : kNaN);
    }
    file->Bytes(mujoco + "object_in_gripper", in_gripper);
    file->Doubles(mujoco + "breaking_force", {n}, breaking);
    file->Doubles(mujoco + "predicted_force", {n}, predicted);
    file->Doubles(mujoco + "force_ratio", {n}, ratio);
  }
}

}  // namespace

std::string AcronymFile(const database::StoredResult& stored) {
  const std::string where = "object '" + stored.object.name + "'";
  const std::vector<planner::PlannedGrasp> grasps = StoredGrasps(stored);
  const std::size_t n = grasps.size();

  // URDF grippers carry the pose of the URDF's root link (root_pose) and their joints
  std::vector<Json> stored_grasps;
  for (const database::GraspRecord& record : stored.result.grasps) {
    try {
      stored_grasps.push_back(Json::parse(record.grasp_json));
    } catch (const Json::exception&) {
      throw InputError(where + ": a stored grasp's JSON is malformed");
    }
  }
  const bool urdf = n > 0 && std::all_of(stored_grasps.begin(), stored_grasps.end(),
                                         [](const Json& g) { return g.contains("root_pose"); });
  std::vector<Eigen::Isometry3d> X_ORoot;
  for (std::size_t i = 0; urdf && i < n; ++i) {
    X_ORoot.push_back(PoseOfRows(stored_grasps[i]["root_pose"], where));
  }
  // H's origin is the root link's distance behind the TCP along z_G (URDF), else by name
  const double tcp_offset =
      urdf ? -(grasps[0].candidate.X_OG.inverse() * X_ORoot[0]).translation().z()
           : AcronymTcpOffset(stored.gripper.name);
  const Eigen::Isometry3d X_GH = AcronymRootFrame(tcp_offset);
  std::size_t k = 0;
  for (const planner::PlannedGrasp& g : grasps) k = std::max(k, g.candidate.contacts.size());

  // meters per mesh unit
  const double scale = 1.0 / UnitsPerMeter(StoredUnits(stored));

  Writer file(where);
  std::vector<double> transforms, tcp_transforms, widths, openings, scores;
  std::vector<std::int64_t> ranks, draws, num_contacts;
  std::vector<double> positions(n * k * 3, kNaN), normals(n * k * 3, kNaN),
      tangents(n * k * 3, kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    const planner::PlannedGrasp& g = grasps[i];
    AppendMatrix(g.candidate.X_OG * X_GH, &transforms);
    AppendMatrix(g.candidate.X_OG, &tcp_transforms);
    widths.push_back(g.candidate.width);
    openings.push_back(g.candidate.opening > 0.0 ? g.candidate.opening : kNaN);
    scores.push_back(stored.result.grasps[i].score);
    ranks.push_back(g.rank);
    draws.push_back(g.candidate.draw);
    num_contacts.push_back(static_cast<std::int64_t>(g.candidate.contacts.size()));
    for (std::size_t c = 0; c < g.candidate.contacts.size(); ++c) {
      const evaluator::Contact& contact = g.candidate.contacts[c];
      for (int d = 0; d < 3; ++d) {
        positions[(i * k + c) * 3 + d] = contact.p_OC[d];
        normals[(i * k + c) * 3 + d] = contact.n_C[d];
        tangents[(i * k + c) * 3 + d] = contact.t_C[d];
      }
    }
  }
  if (urdf) WriteUrdfJoints(stored_grasps, X_ORoot, &file);
  file.Doubles("grasps/transforms", {n, 4, 4}, transforms);
  file.Doubles("grasps/tcp_transforms", {n, 4, 4}, tcp_transforms);
  file.Doubles("grasps/widths", {n}, widths);
  file.Doubles("grasps/openings", {n}, openings);
  file.Doubles("grasps/scores", {n}, scores);
  file.Ints("grasps/ranks", ranks);
  file.Ints("grasps/draws", draws);
  file.Ints("grasps/num_contacts", num_contacts);
  file.Doubles("grasps/contacts/positions", {n, k, 3}, positions);
  file.Doubles("grasps/contacts/normals", {n, k, 3}, normals);
  file.Doubles("grasps/contacts/tangents", {n, k, 3}, tangents);

  WriteQualities(stored, n, &file);
  WriteValidations(stored, n, &file);

  file.String("object/file", stored.object.path);
  file.String("object/name", stored.object.name);
  file.Double("object/scale", scale);
  if (stored.object.volume) file.Double("object/volume", *stored.object.volume);
  file.String("gripper/type", stored.gripper.name);
  file.String("gripper/kind", stored.gripper.type);
  file.Double("gripper/tcp_offset", tcp_offset);
  file.String("gripper/yaml", stored.gripper.yaml);
  return file.Image();
}

}  // namespace grasp::io
