#include "validate/settle.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "geometry/convex_hull.h"
#include "validate/mjcf_scene.h"
#include "validate/mjcf_text.h"
#include "validate/mujoco_model.h"

namespace grasp::validate {
namespace {

/// m, torsional and rolling friction (condim 6): a round object rolling on the table slows and
/// stops, as a real one does on a real table (MuJoCo has no rolling resistance otherwise; with
/// 1 mm a 24-sided cylinder on its side still rocked after 10 s).
constexpr double kSettleSpin = 0.005;
constexpr double kSettleRoll = 0.005;

/// The settling scene: the table as a plane at z = 0 of W, each object a free body whose frame
/// is its O, colliding as the convex hull of its mesh; gravity along -z. Elliptic cones and a
/// high impratio (as in the grasp trials) and MuJoCo's noslip solver keep resting objects from
/// creeping; condim 6 adds the spin and rolling friction.
std::string SettleMjcf(const SettleRequest& request, const std::vector<RigidInertia>& inertias) {
  const SettleParams& p = request.params;
  std::ostringstream out;
  out << "<mujoco model=\"grasp_settle\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\"/>\n"
      << "  <option timestep=\"" << Num(p.timestep)
      << "\" gravity=\"0 0 -9.81\" cone=\"elliptic\" impratio=\"" << Num(kImpRatio)
      << "\" iterations=\"50\" tolerance=\"1e-8\" noslip_iterations=\"20\"/>\n"
      << "  <default>\n    <geom solref=\"0.01 1\" solimp=\"0.99 0.999 0.001 0.5 2\" "
         "condim=\"6\" friction=\""
      << Num(p.mu) << " " << Num(kSettleSpin) << " " << Num(kSettleRoll)
      << "\"/>\n  </default>\n  <asset>\n";
  for (std::size_t i = 0; i < request.meshes.size(); ++i) {
    const geometry::TriangleMesh& mesh = *request.meshes[i];
    const std::optional<geometry::ConvexHull3> hull = geometry::ComputeConvexHull(mesh.vertices);
    if (!hull || !(hull->volume > 0.0)) {
      throw std::invalid_argument("object " + std::to_string(i + 1) +
                                  " is flat: it cannot be simulated");
    }
    out << "    <mesh name=\"object" << i << "\" vertex=\"";
    for (std::size_t k = 0; k < hull->vertex_indices.size(); ++k) {
      out << (k ? " " : "") << Vec(mesh.vertices.row(hull->vertex_indices[k]).transpose());
    }
    out << "\"/>\n";
  }
  out << "  </asset>\n  <worldbody>\n    <geom name=\"table\" type=\"plane\" size=\"0 0 1\"/>\n";
  for (std::size_t i = 0; i < request.meshes.size(); ++i) {
    const RigidInertia& m = inertias[i];
    const Eigen::Isometry3d& X = request.X_WO[i];
    out << "    <body name=\"object" << i << "\" pos=\"" << Vec(X.translation()) << "\" quat=\""
        << Quat(X.linear()) << "\">\n      <freejoint/>\n      <inertial pos=\""
        << Vec(m.p_OCm) << "\" mass=\"" << Num(m.mass) << "\" fullinertia=\"" << Num(m.I_Cm(0, 0))
        << " " << Num(m.I_Cm(1, 1)) << " " << Num(m.I_Cm(2, 2)) << " " << Num(m.I_Cm(0, 1))
        << " " << Num(m.I_Cm(0, 2)) << " " << Num(m.I_Cm(1, 2)) << "\"/>\n"
        << "      <geom type=\"mesh\" mesh=\"object" << i << "\"/>\n    </body>\n";
  }
  out << "  </worldbody>\n</mujoco>\n";
  return out.str();
}

}  // namespace

SettleResult Settle(const SettleRequest& request) {
  const SettleParams& p = request.params;
  if (request.meshes.size() != request.X_WO.size()) {
    throw std::invalid_argument("settle: one start pose per mesh");
  }
  if (!(p.timestep > 0.0) || !(p.max_time >= 0.0) || !(p.density > 0.0) || !(p.mu >= 0.0)) {
    throw std::invalid_argument("settle: timestep, density > 0 and max_time, mu >= 0");
  }
  std::vector<RigidInertia> inertias;
  for (const geometry::TriangleMesh* mesh : request.meshes) {
    inertias.push_back(ComputeRigidInertia(*mesh, p.density));
  }
  InstallMujocoHandlers();
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  std::unique_ptr<mjModel, ModelDeleter> m(CompileMjcf(SettleMjcf(request, inertias)));
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int n = static_cast<int>(request.meshes.size());
  const long steps = std::lround(p.max_time / p.timestep);
  const long rest_steps = std::max(1L, std::lround(p.rest_time / p.timestep));
  long resting = 0;
  SettleResult result;
  for (long step = 0; step < steps; ++step) {
    mj_step(m.get(), d.get());
    bool still = true;
    for (int i = 0; i < n && still; ++i) {
      // a free joint's velocity: linear (of the body's origin, in W) then angular (in the body)
      const mjtNum* v = d->qvel + m->jnt_dofadr[m->body_jntadr[i + 1]];
      still = std::hypot(v[0], v[1], v[2]) < p.rest_speed && std::hypot(v[3], v[4], v[5]) < p.rest_spin;
    }
    resting = still ? resting + 1 : 0;
    result.at_rest = resting >= rest_steps;
    if (result.at_rest && p.stop_at_rest) break;
  }
  result.sim_seconds = d->time;
  for (int i = 0; i < n; ++i) result.X_WO.push_back(BodyPose(d.get(), i + 1));
  return result;
}

}  // namespace grasp::validate
