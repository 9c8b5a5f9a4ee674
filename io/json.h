#pragma once
/// @file
/// The project's JSON: the document type, parsing with messages that name the field, and the
/// writer's layout.

#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace grasp::io {

/// JSON with keys kept in insertion order (the order the reference documents).
using Json = nlohmann::ordered_json;

/// Parses JSON text; `document` names it in messages ("contacts file 'x.json'").
/// @throws InputError "DOCUMENT: invalid JSON: ..." for bad syntax, and "DOCUMENT: FIELD is not
///         finite" for a number too large for a double (naming its field, e.g. grasps[1].name).
Json ParseJson(const std::string& text, const std::string& document);

/// Pretty JSON text: objects one key per line (indent 2), arrays of numbers, strings, booleans
/// and nulls on one line, other arrays one element per line. Ends with a newline.
std::string DumpJson(const Json& json);

/// A number, or null when it is not finite (JSON has no NaN or infinity).
Json Number(double value);

/// [x, y, z, ...], with null for non-finite coordinates.
Json Vector(const Eigen::Ref<const Eigen::VectorXd>& v);

/// A short description of a value for messages: its type, and the value when short
/// ("number 3", "string \"abc\"", "an array of 2", "an object", "null").
std::string Describe(const Json& value);

}  // namespace grasp::io
