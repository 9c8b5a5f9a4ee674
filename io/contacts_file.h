#pragma once
/// @file
/// The contacts file of `grasp eval`: one grasp (`{"contacts": [...]}`) or many
/// (`{"grasps": [{"name": ..., "contacts": [...]}, ...]}`).

#include <string>
#include <vector>

#include "evaluator/contact.h"

namespace grasp::io {

/// One grasp of a contacts file.
struct GraspInput {
  std::string name;                          ///< optional "name" of the grasp ("" when absent)
  std::vector<evaluator::Contact> contacts;  ///< in the mesh frame O, inward normals
};

/// A parsed contacts file.
struct ContactsFile {
  bool many = false;  ///< true for the "grasps" form
  std::vector<GraspInput> grasps;
};

/// Parses the text of a contacts file. Each contact is `{"position": [x, y, z], "normal":
/// [x, y, z]}` with finite numbers, optionally with `"tangent": [x, y, z]` (the first
/// friction-pyramid edge direction, evaluator::Contact::t_C); other keys are ignored. Zero
/// normals are left to evaluator::ValidateContacts.
/// @throws InputError naming `name` (the file), the field (e.g. grasps[1].contacts[0].normal[2])
///         and the value, for malformed JSON, a missing or mistyped key, a non-finite number
///         or an empty list.
ContactsFile ParseContacts(const std::string& text, const std::string& name);

/// Reads and parses a contacts file.
/// @throws InputError if the file is missing, a directory or unreadable, or as ParseContacts.
ContactsFile ReadContactsFile(const std::string& path);

}  // namespace grasp::io
