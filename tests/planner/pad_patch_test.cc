#include "planner/pad_patch.h"

#include <cmath>
#include <limits>
#include <map>

#include <catch2/catch.hpp>

#include "evaluator/evaluate.h"
#include "planner/antipodal_sampler.h"
#include "planner/plan.h"
#include "planner_fixtures.h"
#include "test_common.h"

namespace grasp::planner {
namespace {

using testing::MakePlannerModel;
using testing::PoseFrom;

constexpr double kTol = 1e-9;

/// The 40 x 60 x 100 mm box with its +x face leaning by `angle` about y (x grows with z).
geometry::TriangleMesh LeaningBox(double angle) {
  geometry::TriangleMesh mesh = testing::SmallBox();
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.vertices(v, 0) > 0.0) mesh.vertices(v, 0) += std::tan(angle) * mesh.vertices(v, 2);
  }
  return mesh;
}

/// A jaw closing along x on the box, approaching from +z, centred at the origin.
Eigen::Isometry3d ClosingAlongX() {
  return PoseFrom(Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
}

TEST_CASE("patch model: a pad on a flat face presses it uniformly, one patch per pad") {
  const auto model = MakePlannerModel(testing::SmallBox(), gripper::MakePandaHand());
  AntipodalParams params;
  REQUIRE(params.pad.model == ContactModel::kPatch);
  const PadClosing closing = ClosePads(*model, params, 0.3, ClosingAlongX());
  REQUIRE(closing.candidate);
  const GraspCandidate& c = *closing.candidate;
  const int n = params.pad_rays;
  REQUIRE(c.contacts.size() == static_cast<std::size_t>(2 * n * n));
  std::map<int, double> sums;
  // the trapezoid rule: interior points carry 4 times a corner's share, edge points twice
  const double interior = 1.0 / ((n - 1.0) * (n - 1.0));
  for (const evaluator::Contact& contact : c.contacts) {
    REQUIRE(contact.patch >= 0);
    REQUIRE(contact.patch <= 1);
    sums[contact.patch] += contact.share;
    CHECK(contact.share <= interior * (1.0 + 1e-9));
    CHECK(contact.share >= 0.25 * interior * (1.0 - 1e-9));
  }
  REQUIRE(sums.size() == 2);
  for (const auto& [id, sum] : sums) CHECK(sum == Approx(1.0).epsilon(1e-12));
  // the contacts evaluate, and the patch model's grasp is force closure
  evaluator::EvalRequest request;
  request.contacts = c.contacts;
  evaluator::EvalWorkspace workspace;
  const evaluator::EvalResult result = evaluator::Evaluate(model->object(), workspace, request);
  CHECK(result.status == evaluator::EvalStatus::kOk);
  CHECK(result.force_closure);
}

TEST_CASE("corners model: the pad's corners as point contacts, as before") {
  const auto model = MakePlannerModel(testing::SmallBox(), gripper::MakePandaHand());
  AntipodalParams params;
  params.pad.model = ContactModel::kCorners;
  params.max_pad_contacts = 4;
  const PadClosing closing = ClosePads(*model, params, 0.3, ClosingAlongX());
  REQUIRE(closing.candidate);
  REQUIRE(closing.candidate->contacts.size() == 8);
  for (const evaluator::Contact& contact : closing.candidate->contacts) {
    CHECK(contact.patch == -1);
  }
}

/// The pads' pressure centres' offset across the closing axis (x) and distance along it.
std::pair<double, double> CentreOffset(const GraspCandidate& c) {
  Eigen::Vector3d centre[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (const evaluator::Contact& contact : c.contacts) {
    REQUIRE(contact.patch >= 0);
    centre[contact.patch] += contact.share * contact.p_OC;
  }
  const Eigen::Vector3d between = centre[1] - centre[0];
  return {std::hypot(between.y(), between.z()), std::abs(between.x())};
}

TEST_CASE("patch model: a squeeze held neither by friction nor by the pads is rejected") {
  AntipodalParams params;
  params.pad.max_tilt = 2.0 * M_PI / 180.0;
  // the +x face leans by 10 degrees: its pad presses near one edge, off the other pad's centre
  const auto leaning = MakePlannerModel(LeaningBox(10.0 * M_PI / 180.0), gripper::MakePandaHand());
  const PadClosing held = ClosePads(*leaning, params, 1.0, ClosingAlongX());
  REQUIRE(held.candidate);
  const auto [across, along] = CentreOffset(*held.candidate);
  CHECK(across > 0.1 * leaning->gripper().gripper.jaw.pad_height);
  // friction above across / along holds the couple
  const double needed = across / along;
  CHECK(ClosePads(*leaning, params, 1.01 * needed, ClosingAlongX()).candidate);
  // below it the object would turn on the pads by about half the lean, beyond 2 degrees
  const PadClosing turned = ClosePads(*leaning, params, 0.99 * needed, ClosingAlongX());
  CHECK_FALSE(turned.candidate);
  CHECK(turned.reason == Rejection::kSqueezeNotHeld);
  // allowed to turn that far, the pads balance the squeeze
  params.pad.max_tilt = 0.2;
  const PadClosing balanced = ClosePads(*leaning, params, 0.99 * needed, ClosingAlongX());
  CHECK(balanced.candidate);
  // the corners model does not check the squeeze
  params.pad.max_tilt = 2.0 * M_PI / 180.0;
  params.pad.model = ContactModel::kCorners;
  CHECK(ClosePads(*leaning, params, 0.01, ClosingAlongX()).candidate);
  // a 1 degree lean turns the object by about half a degree: held by the pads at low friction
  params.pad.model = ContactModel::kPatch;
  const auto slight = MakePlannerModel(LeaningBox(M_PI / 180.0), gripper::MakePandaHand());
  CHECK(ClosePads(*slight, params, 0.01, ClosingAlongX()).candidate);
  // off by default
  params.pad.max_tilt = std::numeric_limits<double>::infinity();
  CHECK(ClosePads(*leaning, params, 0.01, ClosingAlongX()).candidate);
  // square faces: the centres face each other, held with any friction
  params.pad.max_tilt = 2.0 * M_PI / 180.0;
  const auto box = MakePlannerModel(testing::SmallBox(), gripper::MakePandaHand());
  const PadClosing square = ClosePads(*box, params, 1e-6, ClosingAlongX());
  REQUIRE(square.candidate);
  CHECK(CentreOffset(*square.candidate).first < 1e-9);
}

TEST_CASE("PadContacts: shares follow the foundation, and a stiffer pad concentrates them") {
  // three hits in a row, the middle one 20 um further away
  std::vector<PatchHit> hits(3);
  for (int i = 0; i < 3; ++i) {
    hits[i].contact.p_OC = Eigen::Vector3d(0.01 * (i - 1), 0.0, 0.0);
    hits[i].contact.n_C = Eigen::Vector3d::UnitZ();
    hits[i].area = 1e-4;
    hits[i].gap = i == 1 ? 2e-5 : 0.0;
  }
  PadContactParams params;  // k = 1e9 Pa/m
  // load 10 N: approach d solves 1e5 (2 d + (d - 2e-5)) = 10, d = 4e-5
  const std::vector<evaluator::Contact> soft = PadContacts(hits, params, 10.0, 3, CornerParams{});
  REQUIRE(soft.size() == 3);
  CHECK(soft[0].share == Approx(0.4).epsilon(kTol));
  CHECK(soft[1].share == Approx(0.2).epsilon(kTol));
  CHECK(soft[0].patch == 3);
  // 100 times stiffer: the middle element no longer touches
  params.material.modulus *= 100.0;
  const std::vector<evaluator::Contact> stiff = PadContacts(hits, params, 10.0, 3, CornerParams{});
  REQUIRE(stiff.size() == 2);
  CHECK(stiff[0].share == Approx(0.5).epsilon(kTol));
}

TEST_CASE("PadContacts: a Panda pad on a cylinder presses the closed-form strip, with half the "
          "grip force") {
  // Winkler strip: p(x) = k (delta - x^2 / 2R) over |x| <= b, so N = 2 w k b^3 / (3 R)
  const gripper::Gripper panda = gripper::MakePandaHand();
  const double squeeze = 35.0;  // N per pad: the Panda's 70 N continuous force over two fingers
  const double load = PadLoad(panda);
  CHECK(load == Approx(squeeze));
  const double R = 0.03, w = panda.jaw.pad_width, h = 5e-5;
  PadContactParams params;
  const double k = params.material.foundation();
  const double b = std::cbrt(3.0 * R * squeeze / (2.0 * w * k));
  std::vector<PatchHit> hits;
  for (double x = -0.008; x <= 0.008 + 1e-12; x += h) {
    PatchHit hit;
    hit.contact.p_OC = Eigen::Vector3d(x, 0.0, 0.0);
    hit.contact.n_C = Eigen::Vector3d::UnitZ();
    hit.gap = x * x / (2.0 * R);
    hit.area = h * w;
    hits.push_back(hit);
  }
  const std::vector<evaluator::Contact> pressed = PadContacts(hits, params, load, 0, CornerParams{});
  double half_width = 0.0, total = 0.0;
  for (const evaluator::Contact& c : pressed) {
    half_width = std::max(half_width, std::abs(c.p_OC.x()));
    total += c.share;
  }
  INFO("b " << b << " m, pressed to " << half_width << " m");
  CHECK(std::abs(half_width - b) <= h);
  CHECK(total == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("WeightOffset: the weight along -z of O in grip-force units") {
  gripper::Gripper panda = gripper::MakePandaHand();
  REQUIRE(panda.grip_force > 0.0);
  const Eigen::Vector3d w = WeightOffset(0.5, panda);
  CHECK(w.x() == 0.0);
  CHECK(w.y() == 0.0);
  CHECK(w.z() == Approx(-0.5 * 9.80665 / panda.grip_force).epsilon(1e-12));
  panda.grip_force = 0.0;
  CHECK(WeightOffset(0.5, panda).z() == Approx(-0.5 * 9.80665 / kDefaultGripForce).epsilon(1e-12));
}

}  // namespace
}  // namespace grasp::planner
