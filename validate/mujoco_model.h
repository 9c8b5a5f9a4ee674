#pragma once
/// @file
/// MJCF text compiled by MuJoCo (internal to validate/; MuJoCo's headers stay in its .cc
/// files: the model type is declared as MuJoCo declares it).

#include <string>

#include <Eigen/Geometry>

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace grasp::validate {

/// Makes MuJoCo's errors exceptions ("MuJoCo: ...", never its print and exit) and drops its
/// warnings (they are read from mjData); once per process.
void InstallMujocoHandlers();

/// Compiles `xml` through MuJoCo's virtual file system (nothing touches the disk). The caller
/// owns the model (mj_deleteModel).
/// @throws std::runtime_error "MuJoCo: cannot compile the scene: ..." (one line).
mjModel* CompileMjcf(const std::string& xml);

/// Body `body`'s pose in the world, from mjData's positions and rotation matrices.
Eigen::Isometry3d BodyPose(const mjData* d, int body);

}  // namespace grasp::validate
