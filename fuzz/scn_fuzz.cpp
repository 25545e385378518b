// libFuzzer entry: one input is the text of a .scn file. Every stage a user's file goes
// through without running it must return (diagnostics, never a crash, hang or sanitizer
// report): parse, resolve, lint checks, plan, and the text/JSON/DOT outputs.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scn/dsl/frontend.hpp"
#include "scn/dsl/plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace scn::dsl;
  static const ManifestRegistry manifests = builtin_manifests();
  LoadOptions options;
  options.stdlib_dir = SCN_STDLIB_DIR;
  options.manifests = &manifests;
  // A folder that does not exist: relative imports fail instead of reading the disk.
  const LoadResult r = load_text("/nonexistent/fuzz.scn",
                                 std::string(reinterpret_cast<const char*>(data), size), options);
  std::size_t bytes = 0;
  for (const auto& d : r.diagnostics.all()) bytes += format_text(r.sources, d).size();
  bytes += format_json(r.sources, r.diagnostics.all()).size();
  if (r.diagnostics.error_count() == 0) {
    const Plan plan = make_plan(r.doc, manifests);
    bytes += plan_text(plan).size() + plan_json(plan).size() + plan_dot(r.doc, plan).size();
  }
  return bytes == 0 ? 0 : 0;
}
