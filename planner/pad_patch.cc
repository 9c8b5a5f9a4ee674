#include "planner/pad_patch.h"

#include <cmath>
#include <utility>

#include "common/assert.h"
#include "evaluator/pad_contact.h"

namespace grasp::planner {
namespace {

/// Elements carrying less than this share of their patch's force are dropped (not touching).
constexpr double kMinShare = 1e-9;

/// The elements of patch `patch_id` from the hits and the foundation's forces.
std::vector<evaluator::Contact> Elements(const std::vector<PatchHit>& hits,
                                         const std::vector<double>& force, int patch_id) {
  double total = 0.0;
  for (double f : force) total += f;
  std::vector<evaluator::Contact> out;
  double kept = 0.0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!(force[i] > kMinShare * total)) continue;
    kept += force[i];
  }
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!(force[i] > kMinShare * total)) continue;
    evaluator::Contact c = hits[i].contact;
    c.patch = patch_id;
    c.share = force[i] / kept;
    out.push_back(c);
  }
  return out;
}

/// The hits a pad can press: the layer compresses at most its thickness, so points further
/// than that behind the first touch are out of its reach (the finger behind it bottoms out).
std::vector<PatchHit> Reachable(const std::vector<PatchHit>& hits, double thickness) {
  std::vector<PatchHit> out;
  for (const PatchHit& h : hits) {
    if (h.gap <= thickness) out.push_back(h);
  }
  return out;
}

}  // namespace

const char* ToString(ContactModel model) {
  switch (model) {
    case ContactModel::kPatch:
      return "patch";
    case ContactModel::kCorners:
      return "corners";
  }
  return "?";
}

double PadLoad(const gripper::Gripper& gripper) {
  return 0.5 * (gripper.grip_force > 0.0 ? gripper.grip_force : kDefaultGripForce);
}

std::vector<evaluator::Contact> PadContacts(const std::vector<PatchHit>& hits,
                                            const PadContactParams& params, double load,
                                            int patch_id, const CornerParams& corners) {
  GRASP_ASSERT(!hits.empty() && load > 0.0);
  if (params.model == ContactModel::kCorners) {
    std::vector<PatchHit> touched;
    for (const PatchHit& h : hits) {
      if (h.gap <= corners.pad_tolerance) touched.push_back(h);
    }
    return PatchCorners(std::move(touched), corners.corner_tolerance, corners.max_corners);
  }
  const std::vector<PatchHit> reachable = Reachable(hits, params.material.thickness);
  evaluator::FoundationRequest request;
  request.stiffness = params.material.foundation();
  request.load = load;
  for (const PatchHit& h : reachable) {
    request.gap.push_back(h.gap);
    request.area.push_back(h.area);
  }
  return Elements(reachable, evaluator::SolveFoundation(request).force, patch_id);
}

JawContacts ComputeJawContacts(const std::array<std::vector<PatchHit>, 2>& hits,
                               const std::array<Eigen::Vector3d, 2>& e_O,
                               const PadContactParams& params, double load, double mu,
                               const CornerParams& corners) {
  JawContacts out;
  for (int pad = 0; pad < 2; ++pad) {
    out.contacts[pad] = PadContacts(hits[pad], params, load, pad, corners);
  }
  if (params.model == ContactModel::kCorners) return out;
  // the pressure centres, and their offset across the closing direction
  Eigen::Vector3d centre[2];
  for (int pad = 0; pad < 2; ++pad) {
    centre[pad].setZero();
    for (const evaluator::Contact& c : out.contacts[pad]) centre[pad] += c.share * c.p_OC;
  }
  const Eigen::Vector3d e = (e_O[0] - e_O[1]).normalized();
  const Eigen::Vector3d between = centre[1] - centre[0];
  const double along = std::abs(between.dot(e));
  const double across = (between - between.dot(e) * e).norm();
  if (across <= mu * along) return out;  // friction holds the squeeze's couple

  // the object turns on the compliant pads until the moments balance
  std::array<evaluator::JawPad, 2> pads;
  std::array<std::vector<PatchHit>, 2> reachable;
  for (int pad = 0; pad < 2; ++pad) {
    pads[pad].e_O = e_O[pad];
    reachable[pad] = Reachable(hits[pad], params.material.thickness);
    for (const PatchHit& h : reachable[pad]) {
      pads[pad].p_OC.push_back(h.contact.p_OC);
      pads[pad].n_C.push_back(h.contact.n_C);
      pads[pad].gap.push_back(h.gap);
      pads[pad].area.push_back(h.area);
    }
  }
  const evaluator::JawPress press = evaluator::PressJaw(pads, params.material.foundation(), load);
  if (press.balanced && press.tilt_angle <= params.max_tilt) {
    for (int pad = 0; pad < 2; ++pad) {
      out.contacts[pad] = Elements(reachable[pad], press.force[pad], pad);
    }
    return out;
  }
  // no balance within the bound: rejected, unless unbounded (the pressures as first pressed)
  out.held = std::isinf(params.max_tilt);
  return out;
}

}  // namespace grasp::planner
