#pragma once
/// @file
/// The page `grasp gripper show --out FILE.html` writes: a gripper drawn at one configuration
/// in the views of the report's object pages (3-D with orbit, zoom and pan; front, side and top), in G.

#include <string>

#include "gripper/configuration.h"
#include "gripper/gripper.h"
#include "io/json.h"

namespace grasp::report {

using io::Json;

/// The page's data: the gripper's name, kind and `configuration` text (e.g. "open"), `notes`
/// (lines shown under the views, e.g. grasp gripper check's), its drawing at `configuration`
/// (gripper::GripperDrawer; meshes once, simplified to 3000 triangles, and parts [mesh,
/// contact, X_GP as 3 rows of 4]) and the drawing's centre and extent.
/// @throws std::invalid_argument as gripper::BuildGripperModel.
Json GripperPageData(const gripper::Gripper& gripper, const gripper::Configuration& configuration,
                     const std::string& configuration_text, const std::string& notes);

/// The self-contained page for GripperPageData's data (CSS, script and data inline).
std::string GripperPageHtml(const Json& data);

}  // namespace grasp::report
