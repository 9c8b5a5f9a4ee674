#pragma once
/// @file
/// A CLI11 help formatter that wraps descriptions to the terminal-friendly 100 columns.

#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

namespace grasp::apps {

/// Wraps `text` at spaces so that no line is longer than `width` (longer words stay whole);
/// existing line breaks are kept.
std::string WrapText(const std::string& text, std::size_t width);

/// CLI11's default layout, with option descriptions, app descriptions and footers wrapped so
/// that help lines stay within `kHelpWidth` columns.
class WrappingFormatter : public CLI::Formatter {
 public:
  static constexpr std::size_t kHelpWidth = 100;
  WrappingFormatter();
  std::string make_option_desc(const CLI::Option* option) const override;
  std::string make_subcommand(const CLI::App* sub) const override;
  std::string make_description(const CLI::App* app) const override;
  std::string make_footer(const CLI::App* app) const override;
};

}  // namespace grasp::apps
