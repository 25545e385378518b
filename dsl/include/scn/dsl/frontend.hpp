#pragma once
// Front end: text -> AST -> resolved IR -> checks. One call loads the root file(s), their
// imports (relative to the importing file, `std.x` from the stdlib folder), applies
// `--set` overrides and runs every lint check.
#include <string>
#include <utility>
#include <vector>

#include "scn/dsl/diagnostics.hpp"
#include "scn/dsl/ir.hpp"
#include "scn/dsl/manifests.hpp"

namespace scn::dsl {

struct LoadOptions {
  std::vector<std::pair<std::string, std::string>> overrides;  // --set name=value
  std::string stdlib_dir;       // empty: default_stdlib_dir()
  const ManifestRegistry* manifests = nullptr;  // null: built-in table
  bool run_checks = true;
};

struct LoadResult {
  Document doc;
  SourceSet sources;
  Diagnostics diagnostics;
  bool unreadable = false;      // a root file could not be read
  bool sources_complete = true; // false when an import was missing (later checks skipped)
};

// Parses and resolves one root file.
LoadResult load_file(const std::string& path, const LoadOptions& options = {});
// Same with the text given (path used in messages and for relative imports).
LoadResult load_text(const std::string& path, std::string text, const LoadOptions& options = {});

// Runs the lint checks on a resolved document (load_* calls it when run_checks is set).
void run_checks(const Document& doc, const ManifestRegistry& manifests, Diagnostics& out);

// A duration from the command line (`--until`, `--record`), read by the language's own number
// and unit grammar: "600 s", "10 min", "2 h", "1.5 h + 10 min"; a bare number is seconds.
// False, with the reason, for anything else (`0x10`, another dimension), <= 0, or not finite.
bool parse_duration(const std::string& text, double& seconds, std::string& error);

// The stdlib folder: $SCN_STDLIB; else <prefix>/share/scn/stdlib for <prefix>/bin/scn; the
// source tree's stdlib/ only for a program inside the build tree it was built in.
std::string default_stdlib_dir();

}  // namespace scn::dsl
