#pragma once
/// @file
/// A scene plan's surroundings in the MJCF (internal to validate/): its obstacles as static
/// convex meshes and its support as a plane, all in the world (= O), colliding with the object
/// and the hand but not with each other.

#include <sstream>

#include "validate/mjcf_scene.h"

namespace grasp::validate {

/// The obstacles' and the support's default class, and their geoms' names: "obstacle" + k for
/// obstacle k, "support" for the support.
inline constexpr const char* kObstacleClass = "obstacle";
inline constexpr const char* kObstaclePrefix = "obstacle";
inline constexpr const char* kSupportGeom = "support";

/// The obstacles' meshes (into <asset>).
void SurroundingsAssets(std::ostringstream& out, const SceneInput& in);

/// The obstacles' and the support's geoms (into <worldbody>).
void SurroundingsGeoms(std::ostringstream& out, const SceneInput& in);

}  // namespace grasp::validate
