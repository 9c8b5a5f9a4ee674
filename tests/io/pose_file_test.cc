// Poses files (io/pose_file.h): JSON lists and plan documents, NumPy .npy arrays written byte
// by byte here, ACRONYM HDF5 files written with HDF5's own API; the acronym frame's
// conversion; one-line errors for every malformed file.

#include "io/pose_file.h"

#include <hdf5.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "common/format.h"
#include "io/acronym_file.h"
#include "io/io_test_common.h"

namespace grasp::io {
namespace {

using testing::CheckMessage;
using testing::InputErrorOf;
using testing::ScratchDir;

/// Two rigid poses.
std::vector<Eigen::Isometry3d> TwoPoses() {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  a.translation() = Eigen::Vector3d(0.01, -0.02, 0.03);
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -1, 2).normalized()).matrix();
  b.translation() = Eigen::Vector3d(-0.1, 0.2, 0.05);
  return {a, b};
}

/// The entries of poses row by row.
std::vector<double> Rows(const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<double> out;
  for (const Eigen::Isometry3d& X : poses) {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) out.push_back(X.matrix()(i, j));
    }
  }
  return out;
}

/// 4 rows of 4 as JSON text.
std::string JsonRows(const Eigen::Isometry3d& X) {
  std::string out = "[";
  for (int i = 0; i < 4; ++i) {
    out += i ? ",[" : "[";
    for (int j = 0; j < 4; ++j) out += (j ? "," : "") + FormatNumber(X.matrix()(i, j));
    out += "]";
  }
  return out + "]";
}

/// A .npy file's bytes: format version 1.0 (or 2.0), the header padded to 64 bytes, data.
std::string Npy(const std::string& descr, const std::string& shape, const std::string& data,
                bool fortran = false, int version = 1) {
  std::string header = "{'descr': '" + descr +
                       "', 'fortran_order': " + (fortran ? "True" : "False") +
                       ", 'shape': " + shape + ", }";
  const std::size_t prefix = version == 1 ? 10 : 12;
  header.append((64 - (prefix + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(version);
  out += '\0';
  const std::size_t n = header.size();
  out += static_cast<char>(n & 0xff);
  out += static_cast<char>((n >> 8) & 0xff);
  if (version != 1) out += std::string(2, '\0');
  return out + header + data;
}

std::string Doubles(const std::vector<double>& values) {
  std::string out(8 * values.size(), '\0');
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

std::string Floats(const std::vector<double>& values) {
  std::vector<float> f(values.begin(), values.end());
  std::string out(4 * f.size(), '\0');
  std::memcpy(out.data(), f.data(), out.size());
  return out;
}

/// An HDF5 file with `grasps/transforms` of these dims and values and, when tcp_offset >= 0,
/// a scalar `gripper/tcp_offset`.
void WriteHdf5(const std::string& path, const std::vector<hsize_t>& dims,
               const std::vector<double>& values, double tcp_offset = -1.0) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(file >= 0);
  const hid_t groups = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(groups, 1);
  auto write = [&](const char* name, const std::vector<hsize_t>& shape, const double* data) {
    const hid_t space =
        shape.empty() ? H5Screate(H5S_SCALAR)
                      : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
    const hid_t set =
        H5Dcreate2(file, name, H5T_IEEE_F64LE, space, groups, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(set >= 0);
    REQUIRE(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
    H5Dclose(set);
    H5Sclose(space);
  };
  write("grasps/transforms", dims, values.data());
  if (tcp_offset >= 0.0) write("gripper/tcp_offset", {}, &tcp_offset);
  H5Pclose(groups);
  H5Fclose(file);
}

void CheckPoses(const std::vector<Eigen::Isometry3d>& read,
                const std::vector<Eigen::Isometry3d>& expected, double tolerance = 1e-15) {
  REQUIRE(read.size() == expected.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    INFO("pose " << i);
    CHECK((read[i].matrix() - expected[i].matrix()).cwiseAbs().maxCoeff() <= tolerance);
  }
}

PoseFile Read(const std::string& path, std::optional<PoseFrame> frame = std::nullopt,
              double tcp_offset = 0.0) {
  PoseFileRequest request;
  request.path = path;
  request.frame = frame;
  request.tcp_offset = tcp_offset;
  return ReadPoseFile(request);
}

TEST_CASE("ReadPoseFile: JSON poses and plan documents", "[io][poses]") {
  ScratchDir dir;
  const std::vector<Eigen::Isometry3d> poses = TwoPoses();
  const std::string list = dir.Write(
      "poses.json", "{\"poses\": [" + JsonRows(poses[0]) + ", " + JsonRows(poses[1]) + "]}");
  const PoseFile a = Read(list);
  CHECK(a.format == "json");
  CHECK(a.frame == PoseFrame::kGrasp);
  CheckPoses(a.X_OG, poses);

  const std::string plan = dir.Write(
      "plan.json", "{\"grasps\": [{\"rank\": 0, \"pose\": {\"matrix\": " + JsonRows(poses[1]) +
                       "}}, {\"rank\": 1, \"pose\": {\"matrix\": " + JsonRows(poses[0]) + "}}]}");
  const PoseFile b = Read(plan);
  CHECK(b.format == "plan");
  CheckPoses(b.X_OG, {poses[1], poses[0]});
}

TEST_CASE("ReadPoseFile: .npy float64 and float32, (N, 4, 4) and (4, 4), versions 1 and 2",
          "[io][poses]") {
  ScratchDir dir;
  const std::vector<Eigen::Isometry3d> poses = TwoPoses();
  const std::vector<double> rows = Rows(poses);
  CheckPoses(Read(dir.Write("a.npy", Npy("<f8", "(2, 4, 4)", Doubles(rows)))).X_OG, poses);
  CheckPoses(Read(dir.Write("b.npy", Npy("<f8", "(2, 4, 4)", Doubles(rows), false, 2))).X_OG,
             poses);
  // float32: the rotation is within its round-off of a rigid motion
  const PoseFile f = Read(dir.Write("c.npy", Npy("<f4", "(2, 4, 4)", Floats(rows))));
  CHECK(f.format == "npy");
  CheckPoses(f.X_OG, poses, 1e-7);
  const std::vector<double> one(rows.begin() + 16, rows.end());
  CheckPoses(Read(dir.Write("d.npy", Npy("<f8", "(4, 4)", Doubles(one)))).X_OG, {poses[1]});
}

TEST_CASE("ReadPoseFile: ACRONYM HDF5 in H, converted to G with the file's TCP offset",
          "[io][poses]") {
  ScratchDir dir;
  const std::vector<Eigen::Isometry3d> X_OG = TwoPoses();
  // X_OH = X_OG X_GH, with the Panda's H 103.4 mm behind the TCP
  const Eigen::Isometry3d X_GH = AcronymRootFrame(kPandaTcpOffset);
  std::vector<Eigen::Isometry3d> X_OH;
  for (const Eigen::Isometry3d& X : X_OG) X_OH.push_back(X * X_GH);
  const std::string plain = dir.path("plain.h5");
  WriteHdf5(plain, {2, 4, 4}, Rows(X_OH));
  const PoseFile a = Read(plain, std::nullopt, kPandaTcpOffset);
  CHECK(a.format == "acronym_hdf5");
  CHECK(a.frame == PoseFrame::kAcronym);
  CheckPoses(a.X_OG, X_OG, 1e-15);
  // the same file taken as X_OG
  CheckPoses(Read(plain, PoseFrame::kGrasp, kPandaTcpOffset).X_OG, X_OH);
  // the file's own offset wins over the request's
  const std::string own = dir.path("own.h5");
  WriteHdf5(own, {2, 4, 4}, Rows(X_OH), kPandaTcpOffset);
  const PoseFile b = Read(own, std::nullopt, 0.0);
  CHECK(b.tcp_offset == kPandaTcpOffset);
  CheckPoses(b.X_OG, X_OG, 1e-15);
  // JSON in the acronym frame: the same conversion
  const std::string list =
      dir.Write("h.json", "{\"poses\": [" + JsonRows(X_OH[0]) + "," + JsonRows(X_OH[1]) + "]}");
  CheckPoses(Read(list, PoseFrame::kAcronym, kPandaTcpOffset).X_OG, X_OG, 1e-15);
}

TEST_CASE("ReadPoseFile: malformed files are refused in one line", "[io][poses]") {
  ScratchDir dir;
  const std::vector<double> rows = Rows(TwoPoses());
  struct Case {
    std::string name, bytes;
    std::vector<std::string> parts;
  };
  std::vector<double> scaled = rows;
  scaled[0] = 2.0;  // the first pose's x axis twice as long
  std::vector<double> bottom = rows;
  bottom[31] = 2.0;  // the second pose's bottom-right entry
  const std::vector<Case> cases = {
      {"fortran.npy", Npy("<f8", "(2, 4, 4)", Doubles(rows), true), {"Fortran"}},
      {"shape.npy",
       Npy("<f8", "(2, 3, 4)", Doubles(std::vector<double>(rows.begin(), rows.begin() + 24))),
       {"(2, 3, 4)", "(N, 4, 4)"}},
      {"endian.npy", Npy(">f8", "(2, 4, 4)", Doubles(rows)), {"'>f8'", "not supported"}},
      {"int.npy", Npy("<i8", "(2, 4, 4)", Doubles(rows)), {"'<i8'"}},
      {"short.npy", Npy("<f8", "(2, 4, 4)", Doubles(rows).substr(0, 100)), {"data bytes"}},
      {"empty.npy", Npy("<f8", "(0, 4, 4)", ""), {"holds no pose"}},
      {"version.npy",
       std::string("\x93NUMPY\x07\x00\x10\x00", 10) + std::string(16, ' '),
       {"version 7"}},
      {"header.npy", std::string("\x93NUMPY\x01\x00\xff\x00{", 11), {"truncated"}},
      {"scaled.npy", Npy("<f8", "(2, 4, 4)", Doubles(scaled)), {"pose 0", "not a rigid motion"}},
      {"bottom.npy", Npy("<f8", "(2, 4, 4)", Doubles(bottom)), {"pose 1", "bottom row"}},
      {"none.json", "{\"poses\": []}", {"holds no pose"}},
      {"neither.json", "{\"grips\": []}", {"no \"poses\""}},
      {"rows.json", "{\"poses\": [[[1,0,0,0],[0,1,0,0],[0,0,1,0]]]}", {"poses[0]", "4 rows"}},
      {"text.json", "{\"poses\": [\"x\"]}", {"poses[0]"}},
      {"array.json", "[1, 2]", {"JSON object"}},
      {"broken.json", "{\"poses\": [", {"poses file"}},
      {"plan.json", "{\"grasps\": [{\"rank\": 0}]}", {"grasps[0]", "pose"}},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const std::string path = dir.Write(c.name, c.bytes);
    const std::string message = InputErrorOf([&] { Read(path); });
    CheckMessage(message, c.parts);
    CHECK_THAT(message, Catch::Contains(c.name));
  }

  // HDF5: no dataset, a wrong shape, not a float
  const std::string shape = dir.path("shape.h5");
  WriteHdf5(shape, {2, 16}, rows);
  CheckMessage(InputErrorOf([&] { Read(shape); }), {"shape.h5", "(N, 4, 4)"});
  const hid_t file =
      H5Fcreate(dir.path("nothing.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose(file);
  CheckMessage(InputErrorOf([&] { Read(dir.path("nothing.h5")); }),
               {"nothing.h5", "grasps/transforms"});
  // an HDF5 signature and nothing after it
  const std::string fake = dir.Write("fake.h5", std::string("\x89HDF\r\n\x1a\n", 8) + "junk");
  CheckMessage(InputErrorOf([&] { Read(fake); }), {"fake.h5", "HDF5 cannot open it"});
  // a missing file, a directory
  CheckMessage(InputErrorOf([&] { Read(dir.path("missing.npy")); }), {"does not exist"});
  CheckMessage(InputErrorOf([&] { Read(dir.root()); }), {"directory"});
  CheckMessage(InputErrorOf([] { PoseFrameFromString("hand", "--pose-frame"); }),
               {"--pose-frame 'hand'", "grasp or acronym"});
}

}  // namespace
}  // namespace grasp::io
