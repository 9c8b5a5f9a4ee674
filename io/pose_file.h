#pragma once
/// @file
/// Gripper poses from other planners and datasets (`grasp eval --poses`): a JSON list, an
/// ACRONYM-layout HDF5 file, or a NumPy .npy array, read into X_OG (docs/formats/poses.md).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace grasp::io {

/// Most poses one file may hold.
constexpr std::size_t kMaxPoses = 1000000;

/// The frame a file's transforms place.
enum class PoseFrame {
  kGrasp,    ///< our gripper frame G: the transforms are X_OG
  kAcronym,  ///< ACRONYM's root frame H (io/acronym_file.h): X_OH, and X_OG = X_OH X_GH^-1
};

/// "grasp", "acronym".
const char* ToString(PoseFrame frame);

/// @throws InputError for another name (the message lists them).
PoseFrame PoseFrameFromString(const std::string& text, const std::string& option);

/// What to read.
struct PoseFileRequest {
  std::string path;
  /// The transforms' frame; nullopt: the format's own (JSON and .npy: grasp; HDF5: acronym).
  std::optional<PoseFrame> frame;
  /// m, H's origin behind G's along z_G for the acronym frame (AcronymTcpOffset, or a URDF
  /// gripper's root link). An HDF5 file's own `gripper/tcp_offset` takes its place.
  double tcp_offset = 0.0;
};

/// The poses of a file.
struct PoseFile {
  std::string format;  ///< "json", "plan" (a grasp plan document), "acronym_hdf5", "npy"
  PoseFrame frame = PoseFrame::kGrasp;  ///< the frame its transforms were read in
  double tcp_offset = 0.0;              ///< m, the offset used (acronym frame)
  std::vector<Eigen::Isometry3d> X_OG;  ///< gripper frame G in O, in the file's order
};

/// Reads the poses, by the file's content: HDF5's or NumPy's signature, else JSON, either
/// {"poses": [4 rows of 4, ...]} or a `grasp plan` document (its grasps' pose.matrix). HDF5:
/// the dataset `grasps/transforms` (N, 4, 4), float32 or float64. NumPy: (N, 4, 4) or (4, 4),
/// little-endian float32 or float64, C order. Every pose must be a rigid motion
/// (CheckRigidPose); at least one and at most kMaxPoses.
/// @throws InputError naming the file and the field or pose (one line).
PoseFile ReadPoseFile(const PoseFileRequest& request);

}  // namespace grasp::io
