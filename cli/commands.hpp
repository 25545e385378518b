#pragma once
// Subcommands of `scn`, free of any command-line library: main.cpp parses the options.
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace scn::cli {

using Overrides = std::vector<std::pair<std::string, std::string>>;

struct LintOptions {
  std::vector<std::string> files;
  bool json = false;
  bool werror = false;
  Overrides overrides;
};
// Exit code: 0 clean (warnings allowed), 1 errors (or warnings with werror), 2 unreadable file.
int lint(const LintOptions& options, std::ostream& out, std::ostream& err);

struct PlanOptions {
  std::string file;
  bool json = false;
  std::string dot_file;
  Overrides overrides;
};
// Exit code as for lint; the plan is printed only when the file has no errors.
int plan(const PlanOptions& options, std::ostream& out, std::ostream& err);

// Splits "name=value"; false when there is no '='.
bool split_override(const std::string& text, std::pair<std::string, std::string>& out);

}  // namespace scn::cli
