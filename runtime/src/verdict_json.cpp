// The verdict as summary.json carries it (docs/report.md).
#include <cmath>
#include <nlohmann/json.hpp>

#include "scn/runtime/verdict.hpp"

namespace scn::runtime {

std::string verdict_json(const Verdict& v) {
  using J = nlohmann::ordered_json;
  J j;
  j["status"] = v.status;
  j["checks"] = J::array();
  auto num = [](double x) { return std::isfinite(x) ? J(x) : J(nullptr); };
  for (const VerdictCheck& c : v.checks) {
    J x = {{"name", c.name},
           {"subject", c.subject},
           {"value", num(c.value)},
           {"limit", num(c.limit)},
           {"unit", c.unit},
           {"margin", num(c.margin)},
           {"time_of_worst", c.time_of_worst},
           {"status", c.status}};
    if (!c.window.empty()) x["window"] = c.window;
    j["checks"].push_back(std::move(x));
  }
  j["warnings"] = J::array();
  for (const VerdictWarning& w : v.warnings)
    j["warnings"].push_back({{"kind", w.kind}, {"subject", w.subject}, {"time", w.time}, {"message", w.message}});
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace scn::runtime
