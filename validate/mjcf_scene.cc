#include "validate/mjcf_scene.h"

#include <cstdio>
#include <sstream>

#include <stdexcept>
#include "planner/forward_kinematics.h"
#include "planner/kinematic_gripper.h"
#include "planner/tree_collision.h"

namespace grasp::validate {
namespace {

/// A number with every bit kept.
std::string Num(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

std::string Vec(const Eigen::Vector3d& v) {
  return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z());
}

/// MuJoCo's quaternion order: w x y z.
std::string Quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " + Num(q.z());
}

/// A box geom of full extents `size` centred at `p`, colliding with the object only.
void Box(std::ostringstream& out, const Eigen::Vector3d& size, const Eigen::Vector3d& p,
         const char* cls) {
  out << "        <geom class=\"" << cls << "\" type=\"box\" size=\"" << Vec(0.5 * size)
      << "\" pos=\"" << Vec(p) << "\"/>\n";
}

/// A finger body: pads (a grid of small boxes) in front, the finger box behind them. `side`
/// is +1 (left, +y_G) or -1 (right).
void Finger(std::ostringstream& out, const SceneInput& in, int side, const char* name) {
  const planner::ParallelJawParams& jaw = in.gripper.jaw;
  const ValidateParams& p = in.params;
  const double y0 = side * 0.5 * in.opening;
  // the joint opens the finger along +-y_G; closing to the centre is its lower limit
  const double close = -0.5 * in.opening;
  const double open = 0.5 * std::max(jaw.max_opening - in.opening, 0.0);
  const double damping = in.squeeze / p.finger_speed;
  out << "      <body name=\"" << name << "\" pos=\"0 " << Num(y0) << " 0\">\n"
      << "        <joint name=\"" << name << "\" type=\"slide\" axis=\"0 " << side
      << " 0\" limited=\"true\" range=\"" << Num(close) << " " << Num(open) << "\" damping=\""
      << Num(damping) << "\"/>\n"
      << "        <inertial pos=\"0 " << Num(side * 0.5 * jaw.finger_thickness) << " 0\" mass=\""
      << Num(kFingerMass) << "\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n";
  // pads: pad_grid^2 boxes tiling the pad face, the face at the body origin (each touches
  // the object in at most one point, so a flat face is touched in several)
  const int n = p.pad_grid;
  const double r = p.pad_depth;
  const Eigen::Vector3d cell(jaw.pad_width / n, r, jaw.pad_height / n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d c(-0.5 * jaw.pad_width + (i + 0.5) * cell.x(), side * 0.5 * r,
                              -0.5 * jaw.pad_height + (j + 0.5) * cell.z());
      Box(out, cell, c, "pad");
    }
  }
  // the finger box behind the pads, from the fingertip back
  const double tip_z = 0.5 * jaw.pad_height;
  const Eigen::Vector3d finger(jaw.pad_width, jaw.finger_thickness, jaw.finger_length);
  Box(out, finger,
      Eigen::Vector3d(0.0, side * (r + 0.5 * jaw.finger_thickness),
                      tip_z - 0.5 * jaw.finger_length),
      "hand");
  out << "      </body>\n";
}

/// A hand's fingertip: a sphere on a slide joint along its closing path, from the start
/// position to the closed end; fixed when it starts there.
void Fingertip(std::ostringstream& out, const SceneInput& in, int i) {
  const planner::FingerParams& finger = in.gripper.hand.fingers[i];
  const Eigen::Vector3d start = in.p_GTips[i];
  const Eigen::Vector3d path = finger.p_GClosed - finger.p_GOpen;
  const Eigen::Vector3d axis = path.normalized();
  const std::string name = kFingerPrefix + std::to_string(i);
  out << "      <body name=\"" << name << "\" pos=\"" << Vec(start) << "\">\n";
  if (FingerMoves(finger, start)) {
    const double back = (finger.p_GOpen - start).dot(axis);
    const double ahead = (finger.p_GClosed - start).dot(axis);
    out << "        <joint name=\"" << name << "\" type=\"slide\" axis=\"" << Vec(axis)
        << "\" limited=\"true\" range=\"" << Num(std::min(back, 0.0)) << " "
        << Num(std::max(ahead, 0.0)) << "\" damping=\"" << Num(in.squeeze / in.params.finger_speed)
        << "\"/>\n";
  }
  out << "        <inertial pos=\"0 0 0\" mass=\"" << Num(kFingerMass)
      << "\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n"
      << "        <geom class=\"pad\" type=\"sphere\" size=\"" << Num(in.gripper.hand.tip_radius)
      << "\"/>\n      </body>\n";
}

/// A posed collision shape as a geom of class `cls`; meshes become assets "m<index>" (their
/// points in G, MuJoCo takes the hull).
void ShapeGeom(std::ostringstream& out, std::ostringstream& assets, int* mesh_count,
               const planner::CollisionShape& shape, const char* cls) {
  const std::string pose =
      "pos=\"" + Vec(shape.X_GS.translation()) + "\" quat=\"" + Quat(shape.X_GS.linear()) + "\"";
  switch (shape.kind) {
    case planner::ShapeKind::kBox:
      out << "        <geom class=\"" << cls << "\" type=\"box\" size=\"" << Vec(0.5 * shape.size)
          << "\" " << pose << "/>\n";
      break;
    case planner::ShapeKind::kSphere:
      out << "        <geom class=\"" << cls << "\" type=\"sphere\" size=\"" << Num(shape.size.x())
          << "\" " << pose << "/>\n";
      break;
    case planner::ShapeKind::kCapsule:
    case planner::ShapeKind::kCylinder:
      out << "        <geom class=\"" << cls << "\" type=\""
          << (shape.kind == planner::ShapeKind::kCapsule ? "capsule" : "cylinder") << "\" size=\""
          << Num(shape.size.x()) << " " << Num(0.5 * shape.size.y()) << "\" " << pose << "/>\n";
      break;
    case planner::ShapeKind::kMesh: {
      if (shape.mesh == nullptr) break;
      const Points3& v = shape.mesh->mesh().vertices;
      assets << "    <mesh name=\"m" << *mesh_count << "\" vertex=\"";
      for (int i = 0; i < v.rows(); ++i) {
        assets << (i ? " " : "") << Vec(shape.X_GS * Eigen::Vector3d(v.row(i).transpose()));
      }
      assets << "\"/>\n";
      out << "        <geom class=\"" << cls << "\" type=\"mesh\" mesh=\"m" << *mesh_count
          << "\"/>\n";
      ++*mesh_count;
      break;
    }
  }
}

/// m, a URDF jaw's fingers start this far (plus the pad grid) outside their touch.
constexpr double kBackOff = 0.002;

/// A URDF jaw at the grasp configuration: the links that do not move on the palm, the moving
/// ones on the left or right finger body (by the side of y_G they are on), each finger on a
/// slide joint along y_G, with a grid of pad boxes in front of its pad face. Returns the
/// finger bodies' XML; the palm's geoms go to `palm`.
void UrdfJaw(const SceneInput& in, std::ostringstream& palm, std::ostringstream& fingers,
             std::ostringstream& assets) {
  const planner::KinematicGripper& k = *in.gripper.kinematic;
  const planner::KinematicTree& tree = k.tree();
  const std::vector<Eigen::Isometry3d> X_RL = planner::ComputeLinkPoses(tree, in.q);
  const std::vector<Eigen::Isometry3d> X_RL_open = planner::ComputeLinkPoses(tree, in.q_open);
  std::vector<planner::CollisionShape> shapes;
  planner::PoseCollisionShapes(k.collision, X_RL, k.X_GR, &shapes);
  // which side each link rides on: 0 palm, +1 left, -1 right
  std::vector<int> side(tree.num_links(), 0);
  for (int l = 0; l < tree.num_links(); ++l) {
    const Eigen::Isometry3d delta = X_RL[l].inverse() * X_RL_open[l];
    const bool moves =
        delta.translation().norm() > 1e-9 || Eigen::AngleAxisd(delta.linear()).angle() > 1e-9;
    if (moves) side[l] = (k.X_GR * X_RL[l]).translation().y() >= 0.0 ? 1 : -1;
  }
  for (int p = 0; p < 2; ++p) {
    if (k.pads[p].link >= 0) side[k.pads[p].link] = p == 0 ? 1 : -1;
  }
  int meshes = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (side[k.collision.shapes[i].link] == 0) ShapeGeom(palm, assets, &meshes, shapes[i], "hand");
  }
  const ValidateParams& p = in.params;
  const double damping = in.squeeze / p.finger_speed;
  for (int f = 0; f < 2; ++f) {
    const int s = f == 0 ? 1 : -1;
    const char* name = f == 0 ? kLeftBody : kRightBody;
    // the fingers close along y_G from the grasp configuration (where the links touch) backed
    // off by the pad grid and 2 mm; the linkage itself is not simulated
    fingers << "      <body name=\"" << name << "\" pos=\"0 " << Num(s * (p.pad_depth + kBackOff))
            << " 0\">\n"
            << "        <joint name=\"" << name << "\" type=\"slide\" axis=\"0 " << s
            << " 0\" limited=\"true\" range=\"" << Num(-0.5 * k.max_span) << " 0.01\" damping=\""
            << Num(damping) << "\"/>\n"
            << "        <inertial pos=\"0 " << Num(s * 0.02) << " 0\" mass=\"" << Num(kFingerMass)
            << "\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n";
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (side[k.collision.shapes[i].link] == s) {
        ShapeGeom(fingers, assets, &meshes, shapes[i], "hand");
      }
    }
    // the pad grid on the pad face, standing pad_depth out of it towards the other pad
    const planner::PadFace& pad = k.pads[f];
    if (pad.link >= 0) {
      const Eigen::Isometry3d X_GF = k.X_GR * X_RL[pad.link] * pad.X_LF;
      const int n = p.pad_grid;
      const Eigen::Vector3d cell(2.0 * pad.half_size.x() / n, p.pad_depth,
                                 2.0 * pad.half_size.y() / n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          planner::CollisionShape box;
          box.kind = planner::ShapeKind::kBox;
          box.size = cell;
          box.X_GS = X_GF;
          box.X_GS.translate(Eigen::Vector3d(-pad.half_size.x() + (i + 0.5) * cell.x(),
                                             0.5 * p.pad_depth,
                                             -pad.half_size.y() + (j + 0.5) * cell.z()));
          ShapeGeom(fingers, assets, &meshes, box, "pad");
        }
      }
    }
    fingers << "      </body>\n";
  }
}

}  // namespace

bool FingerMoves(const planner::FingerParams& finger, const Eigen::Vector3d& p_GTip) {
  return (finger.p_GClosed - p_GTip).norm() > 1e-9;
}

RigidInertia ComputeRigidInertia(const geometry::TriangleMesh& mesh, double density, double mass) {
  // signed tetrahedra from the origin: volume, first and second moments
  double volume = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  const Eigen::Vector3d shift = mesh.vertices.colwise().mean().transpose();
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).transpose() - shift;
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).transpose() - shift;
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).transpose() - shift;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    const Eigen::Vector3d s = a + b + c;
    second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(volume > 0.0)) {
    throw std::invalid_argument("the object encloses no volume (" + Num(volume) +
                                " m^3): it cannot be simulated as a solid");
  }
  RigidInertia r;
  r.volume = volume;
  const Eigen::Vector3d centre = first / volume;
  const double rho = mass > 0.0 ? mass / volume : density;
  r.mass = rho * volume;
  r.p_OCm = centre + shift;
  // second moment about the centre of mass, then the inertia tensor
  const Eigen::Matrix3d C = rho * (second - volume * centre * centre.transpose());
  r.I_Cm = C.trace() * Eigen::Matrix3d::Identity() - C;
  return r;
}

std::string BuildSceneMjcf(const SceneInput& in) {
  const ValidateParams& p = in.params;
  const planner::ParallelJawParams& jaw = in.gripper.jaw;
  std::ostringstream out;
  // stiff contacts: solref time constant contact_time, critical damping; solimp from 0.99 at
  // contact to 0.999 at 1 mm penetration; elliptic cones and noslip iterations against creep
  out << "<mujoco model=\"grasp_validate\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\"/>\n"
      << "  <option timestep=\"" << Num(p.timestep)
      << "\" gravity=\"0 0 0\" cone=\"elliptic\" impratio=\"10\" iterations=\"50\" "
         "tolerance=\"1e-8\" noslip_iterations=\"10\"/>\n"
      << "  <size nconmax=\"500\" njmax=\"3000\"/>\n"
      << "  <default>\n"
      << "    <geom solref=\"" << Num(p.contact_time)
      << " 1\" solimp=\"0.99 0.999 0.001 0.5 2\" condim=\"3\" friction=\"" << Num(p.mu)
      << " 0 0\"/>\n"
      << "    <default class=\"object\"><geom contype=\"1\" conaffinity=\"2\"/></default>\n"
      << "    <default class=\"pad\"><geom contype=\"2\" conaffinity=\"1\"/></default>\n"
      << "    <default class=\"hand\"><geom contype=\"2\" conaffinity=\"1\"/></default>\n"
      << "  </default>\n";

  // the object's pieces as meshes of points (MuJoCo takes their convex hulls)
  out << "  <asset>\n";
  for (std::size_t k = 0; k < in.parts.size(); ++k) {
    out << "    <mesh name=\"part" << k << "\" vertex=\"";
    for (int i = 0; i < in.parts[k].rows(); ++i) {
      out << (i ? " " : "") << Vec(in.parts[k].row(i).transpose());
    }
    out << "\"/>\n";
  }
  // a URDF jaw's link meshes join the assets
  std::ostringstream urdf_palm, urdf_fingers;
  const bool urdf = in.gripper.kinematic != nullptr;
  if (urdf) UrdfJaw(in, urdf_palm, urdf_fingers, out);
  out << "  </asset>\n  <worldbody>\n";

  // the object: a free body whose frame is O
  const RigidInertia& m = in.inertia;
  out << "    <body name=\"" << kObjectBody << "\">\n"
      << "      <freejoint name=\"object\"/>\n"
      << "      <inertial pos=\"" << Vec(m.p_OCm) << "\" mass=\"" << Num(m.mass)
      << "\" fullinertia=\"" << Num(m.I_Cm(0, 0)) << " " << Num(m.I_Cm(1, 1)) << " "
      << Num(m.I_Cm(2, 2)) << " " << Num(m.I_Cm(0, 1)) << " " << Num(m.I_Cm(0, 2)) << " "
      << Num(m.I_Cm(1, 2)) << "\"/>\n";
  for (std::size_t k = 0; k < in.parts.size(); ++k) {
    out << "      <geom class=\"object\" type=\"mesh\" mesh=\"part" << k << "\"/>\n";
  }
  out << "    </body>\n";

  // the hand: a mocap target and the palm welded to it, both at X_OG
  const std::string pose =
      "pos=\"" + Vec(in.X_OG.translation()) + "\" quat=\"" + Quat(in.X_OG.linear()) + "\"";
  out << "    <body name=\"" << kTargetBody << "\" mocap=\"true\" " << pose << "/>\n"
      << "    <body name=\"" << kPalmBody << "\" " << pose << ">\n"
      << "      <freejoint name=\"palm\"/>\n";
  const bool hand = in.gripper.kind == planner::GripperKind::kMultiFinger;
  const double tip_z = 0.5 * jaw.pad_height;
  const double palm_z =
      hand ? -in.gripper.hand.palm_offset : tip_z - jaw.finger_length - 0.5 * jaw.palm_size.z();
  out << "      <inertial pos=\"0 0 " << Num(palm_z) << "\" mass=\"" << Num(kPalmMass)
      << "\" diaginertia=\"0.01 0.01 0.01\"/>\n";
  if (!urdf) {
    Box(out, hand ? in.gripper.hand.palm_size : jaw.palm_size, Eigen::Vector3d(0.0, 0.0, palm_z),
        "hand");
  }
  std::vector<std::string> moving;
  if (urdf) {
    out << urdf_palm.str() << urdf_fingers.str();
    moving = {kLeftBody, kRightBody};
  } else if (hand) {
    // fingertips only: the planner's link capsules stretch with the finger, a rigid body cannot
    for (std::size_t i = 0; i < in.gripper.hand.fingers.size(); ++i) {
      Fingertip(out, in, static_cast<int>(i));
      if (FingerMoves(in.gripper.hand.fingers[i], in.p_GTips[i])) {
        moving.push_back(kFingerPrefix + std::to_string(i));
      }
    }
  } else {
    Finger(out, in, +1, kLeftBody);
    Finger(out, in, -1, kRightBody);
    moving = {kLeftBody, kRightBody};
  }
  out << "    </body>\n  </worldbody>\n";

  // the weld holding the palm at the target; the moving fingers coupled (one closing
  // parameter, as the Panda's two fingers are), so that a push shifts the squeeze between them
  // while their sum stays constant; a motor per finger
  const std::string stiff = "solref=\"0.004 1\" solimp=\"0.99 0.999 0.001 0.5 2\"";
  out << "  <equality>\n    <weld body1=\"" << kPalmBody << "\" body2=\"" << kTargetBody << "\" "
      << stiff << "/>\n";
  for (std::size_t i = 1; i < moving.size(); ++i) {
    out << "    <joint joint1=\"" << moving[0] << "\" joint2=\"" << moving[i]
        << "\" polycoef=\"0 1 0 0 0\" " << stiff << "/>\n";
  }
  out << "  </equality>\n  <actuator>\n";
  for (const std::string& joint : moving) {
    out << "    <motor name=\"" << joint << "\" joint=\"" << joint << "\"/>\n";
  }
  out << "  </actuator>\n</mujoco>\n";
  return out.str();
}

}  // namespace grasp::validate
