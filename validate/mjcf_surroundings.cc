#include "validate/mjcf_surroundings.h"

#include "validate/mjcf_text.h"

namespace grasp::validate {

void SurroundingsAssets(std::ostringstream& out, const SceneInput& in) {
  for (std::size_t k = 0; k < in.obstacles.size(); ++k) {
    out << "    <mesh name=\"" << kObstaclePrefix << k << "\" vertex=\"";
    for (int i = 0; i < in.obstacles[k].rows(); ++i) {
      out << (i ? " " : "") << Vec(in.obstacles[k].row(i).transpose());
    }
    out << "\"/>\n";
  }
}

void SurroundingsGeoms(std::ostringstream& out, const SceneInput& in) {
  for (std::size_t k = 0; k < in.obstacles.size(); ++k) {
    out << "    <geom name=\"" << kObstaclePrefix << k << "\" class=\"" << kObstacleClass
        << "\" type=\"mesh\" mesh=\"" << kObstaclePrefix << k << "\"/>\n";
  }
  if (in.support) {
    // a plane geom's normal is its z axis; its frame's origin is the plane's point nearest O
    const Eigen::Vector3d n_O = in.support->normal.normalized();
    const Eigen::Matrix3d R_OP =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n_O).toRotationMatrix();
    out << "    <geom name=\"" << kSupportGeom << "\" class=\"" << kObstacleClass
        << "\" type=\"plane\" size=\"0 0 1\" pos=\"" << Vec(in.support->offset * n_O)
        << "\" quat=\"" << Quat(R_OP) << "\"/>\n";
  }
}

}  // namespace grasp::validate
