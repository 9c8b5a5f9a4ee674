#pragma once
/// @file
/// What the fuzzers feed bytes to: each function reads `data` the way a command reads a file of
/// that kind. Bad input must end in the project's one-line errors (io::InputError,
/// geometry::MeshError, std::invalid_argument); anything else aborts, so that libFuzzer reports
/// it. The libFuzzer entry points (tests/fuzz/*_fuzzer.cc) and the regression test of the
/// fixtures in tests/fuzz/regressions/ call these.

#include <cstddef>
#include <cstdint>
#include <string>

namespace grasp::fuzz {

/// A mesh file with `extension` ("obj", "stl", "ply", "off"), loaded into an object model.
void FuzzMesh(const std::uint8_t* data, std::size_t size, const std::string& extension);

/// A contacts file of `grasp eval`.
void FuzzContacts(const std::uint8_t* data, std::size_t size);

/// A gripper YAML file (mesh paths it names are resolved against an empty directory).
void FuzzGripperYaml(const std::uint8_t* data, std::size_t size);

/// A URDF file (mesh paths it names are resolved beside it, in an empty directory).
void FuzzUrdf(const std::uint8_t* data, std::size_t size);

/// A planning config (YAML).
void FuzzPlanConfig(const std::uint8_t* data, std::size_t size);

/// A plan document (JSON) as `grasp validate` reads it: its params, its gripper YAML, every
/// grasp read against that gripper and checked.
void FuzzPlanDocument(const std::uint8_t* data, std::size_t size);

/// A masses file (CSV), read and looked up.
void FuzzMasses(const std::uint8_t* data, std::size_t size);

/// Runs the target named `target` ("mesh_obj", "contacts", "gripper_yaml", "urdf",
/// "plan_config", "plan_document": a plan as `grasp validate` reads it, "masses": a masses CSV)
/// on `data`.
/// @returns false for an unknown target name.
bool RunTarget(const std::string& target, const std::uint8_t* data, std::size_t size);

}  // namespace grasp::fuzz
