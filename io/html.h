#pragma once
/// @file
/// Small helpers for the HTML pages of `grasp report` and `grasp bench`.

#include <string>

namespace grasp::io {

/// Text safe in HTML content and attribute values: &, <, >, " and ' escaped.
std::string HtmlEscape(const std::string& text);

}  // namespace grasp::io
