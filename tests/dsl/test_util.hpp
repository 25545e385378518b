#pragma once
#include <cstdlib>
#include <string>

#include "scn/dsl/frontend.hpp"

namespace scn::dsl::test {

inline std::string source_dir() {
  const char* d = std::getenv("SCN_SOURCE_DIR");
  return d ? d : ".";
}

inline LoadOptions options() {
  LoadOptions o;
  o.stdlib_dir = source_dir() + "/stdlib";
  return o;
}

// Loads inline scenario text as if it were the file `name` in tests/dsl/lint/.
inline LoadResult load(const std::string& text, LoadOptions o = options()) {
  return load_text(source_dir() + "/tests/dsl/lint/inline.scn", text, o);
}

inline std::string all_text(const LoadResult& r) {
  std::string s;
  for (const auto& d : r.diagnostics.all()) s += format_text(r.sources, d);
  return s;
}

}  // namespace scn::dsl::test
