#include "apps/help_formatter.h"

#include <sstream>

namespace grasp::apps {
namespace {
constexpr std::size_t kColumn = 30;
}  // namespace

std::string WrapText(const std::string& text, std::size_t width) {
  std::string out;
  std::istringstream lines(text);
  std::string line;
  bool first_line = true;
  while (std::getline(lines, line)) {
    if (!first_line) out += '\n';
    first_line = false;
    // greedy fill of one paragraph
    std::istringstream words(line);
    std::string word;
    std::size_t used = 0;
    while (words >> word) {
      if (used > 0 && used + 1 + word.size() > width) {
        out += '\n';
        used = 0;
      } else if (used > 0) {
        out += ' ';
        ++used;
      }
      out += word;
      used += word.size();
    }
  }
  return out;
}

WrappingFormatter::WrappingFormatter() { column_width(kColumn); }

std::string WrappingFormatter::make_option_desc(const CLI::Option* option) const {
  return WrapText(CLI::Formatter::make_option_desc(option), kHelpWidth - kColumn);
}

std::string WrappingFormatter::make_subcommand(const CLI::App* sub) const {
  std::stringstream out;
  CLI::detail::format_help(out, sub->get_display_name(),
                           WrapText(sub->get_description(), kHelpWidth - kColumn), kColumn);
  return out.str();
}

std::string WrappingFormatter::make_description(const CLI::App* app) const {
  const std::string description = app->get_description();
  if (description.empty()) return "";
  return WrapText(description, kHelpWidth) + "\n";
}

std::string WrappingFormatter::make_footer(const CLI::App* app) const {
  const std::string footer = app->get_footer();
  if (footer.empty()) return "";
  return WrapText(footer, kHelpWidth) + "\n";
}

}  // namespace grasp::apps
