#include "validate/mujoco_model.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace grasp::validate {
namespace {

// MuJoCo's errors become exceptions (never its printf and exit), its warnings are counted in
// mjData and otherwise dropped.
[[noreturn]] void ThrowMujocoError(const char* message) {
  std::string text = message;
  std::replace(text.begin(), text.end(), '\n', ' ');
  throw std::runtime_error("MuJoCo: " + text);
}
void IgnoreMujocoWarning(const char*) {}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = ThrowMujocoError;
    mju_user_warning = IgnoreMujocoWarning;
  });
}

mjModel* CompileMjcf(const std::string& xml) {
  // mjVFS holds every file name inline (megabytes): on the heap
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "grasp_validate.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot make the in-memory scene file");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = nullptr;
  {
    // the MJCF parser keeps global state
    static std::mutex parser;
    std::lock_guard<std::mutex> lock(parser);
    model = mj_loadXML(name, vfs.get(), error, sizeof(error));
  }
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    std::string text = error;
    std::replace(text.begin(), text.end(), '\n', ' ');
    throw std::runtime_error("MuJoCo: cannot compile the scene: " + text);
  }
  return model;
}

Eigen::Isometry3d BodyPose(const mjData* d, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() =
      Eigen::Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
  return X;
}

}  // namespace grasp::validate
