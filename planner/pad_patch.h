#pragma once
/// @file
/// A pad's contacts from its ray grid (docs/contact-model.md): the compliant patch model (the
/// default: every touched grid point an element of one soft contact, pressed as an elastic
/// foundation) or the corners model (the corners of the touched region, point contacts).

#include <array>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "evaluator/contact.h"
#include "evaluator/pad_material.h"
#include "gripper/gripper.h"
#include "planner/contact_patch.h"

namespace grasp::planner {

/// How a pad's touched region becomes evaluator contacts.
enum class ContactModel {
  kPatch,    ///< one compliant patch per pad (evaluator/pad_contact.h)
  kCorners,  ///< point contacts at the corners of the touched region (rigid-pad limit)
};
/// "patch", "corners".
const char* ToString(ContactModel model);
/// Every model, in the order names are listed in messages.
constexpr std::array<ContactModel, 2> AllValues(ContactModel) {
  return {ContactModel::kPatch, ContactModel::kCorners};
}

/// Total grip force assumed (N) when the gripper has none configured.
constexpr double kDefaultGripForce = 20.0;

/// N, the normal force each pad or face of `gripper` presses with: half its grip force
/// (kDefaultGripForce when it has none).
double PadLoad(const gripper::Gripper& gripper);

/// How pads press the object.
struct PadContactParams {
  ContactModel model = ContactModel::kPatch;
  evaluator::PadMaterial material;
  /// rad: a jaw whose squeeze friction cannot hold may still be held by the pads' compliance,
  /// the object turning on them until the pressure moments balance (evaluator::PressJaw);
  /// turns beyond this, or squeezes no turn balances, are rejected. Infinity (the default)
  /// rejects none: unbalanced pads keep the pressures of the first press
  /// (docs/contact-model.md says why).
  double max_tilt = std::numeric_limits<double>::infinity();
};

/// Where a pad's hits are cut for the corners model.
struct CornerParams {
  double pad_tolerance = 0.001;    ///< m, hits with gaps up to this are the touched region
  double corner_tolerance = 1e-9;  ///< m, PatchCorners' coincidence tolerance
  int max_corners = 3;             ///< PatchCorners' limit
};

/// The contacts of one pad or face from its hits (every hit of its ray grid): with the patch
/// model, each hit within the layer's thickness of the first touch (the layer compresses no
/// further) that the foundation presses an element of patch `patch_id`, its share the
/// foundation's force on it (gaps `PatchHit::gap`, areas `PatchHit::area`, pressed with `load`
/// N); with the corners model PatchCorners of the hits within corners.pad_tolerance.
/// @pre hits non-empty, load > 0.
std::vector<evaluator::Contact> PadContacts(const std::vector<PatchHit>& hits,
                                            const PadContactParams& params, double load,
                                            int patch_id, const CornerParams& corners);

/// Both pads of a jaw.
struct JawContacts {
  std::array<std::vector<evaluator::Contact>, 2> contacts;  ///< per pad
  /// Patch model: the squeeze holds the object in place: friction can hold its couple, or the
  /// pads' compliance balances it within max_tilt (always true for the corners model).
  bool held = true;
};

/// The contacts of a jaw's two pads pushing along `e_O[pad]` (unit, in O): each pad as
/// PadContacts (patches 0 and 1) with `load` N. With the patch model, the squeeze is checked:
/// two pads pressing with N at centres c0 and c1 make a couple N d (d the centres' offset
/// across the closing axis). Friction holds it when d <= mu w (w their distance along the
/// axis); otherwise the object turns on the compliant pads until their pressure moments
/// balance (evaluator::PressJaw, whose pressures then make the patches), and a turn beyond
/// max_tilt, or none that balances, means the squeeze itself moves the object.
JawContacts ComputeJawContacts(const std::array<std::vector<PatchHit>, 2>& hits,
                               const std::array<Eigen::Vector3d, 2>& e_O,
                               const PadContactParams& params, double load, double mu,
                               const CornerParams& corners);

}  // namespace grasp::planner
