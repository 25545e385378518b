// build_environment: checks the sea and air specs and builds the fields force modules read.
#include <cmath>
#include <numbers>
#include <memory>
#include <stdexcept>
#include <string>

#include "scn/env/spec.hpp"
#include "scn/env/wind.hpp"
#include "scn/env/waves.hpp"

namespace scn::env {
namespace {

std::string num(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

void check_waves(const WaveSpec& w, const SeaSpec& sea, double g) {
  using K = WaveSpec::Kind;
  if (w.kind == K::calm) return;
  const bool regular = w.kind == K::regular;
  const std::string name = regular ? "regular" : w.kind == K::jonswap ? "jonswap" : "pierson_moskowitz";
  const std::string h = regular ? "height" : "hs";
  const std::string T = regular ? "period" : "tp";
  require(std::isfinite(w.height) && w.height > 0,
          "sea: waves = " + name + "(...): '" + h + "' must be > 0 m, got " + num(w.height) + " m");
  require(std::isfinite(w.period) && w.period > 0,
          "sea: waves = " + name + "(...): '" + T + "' must be > 0 s, got " + num(w.period) + " s");
  require(std::isfinite(w.heading), "sea: waves = " + name + "(...): 'heading' is not a finite angle");
  if (regular) {
    require(std::isfinite(w.phase), "sea: waves = regular(...): 'phase' is not a finite angle");
    // Linear theory holds for steepness H/L well below the breaking limit 1/7.
    const double k = wavenumber(2.0 * std::numbers::pi / w.period, sea.depth, g);
    require(w.height * k / (2.0 * std::numbers::pi) < 1.0 / 7.0,
            "sea: waves = regular(height = " + num(w.height) + " m, period = " + num(w.period) +
                " s) is steeper than the breaking limit H/L = 1/7 (wave length " + num(2.0 * std::numbers::pi / k) +
                " m): lower the height or lengthen the period");
  } else {
    if (w.kind == K::jonswap)
      require(std::isfinite(w.gamma) && w.gamma >= 1.0 && w.gamma <= 7.0,
              "sea: waves = jonswap(...): 'gamma' must lie in [1, 7], got " + num(w.gamma));
    require(w.components >= 1 && w.components <= 100000,
            "sea: waves = " + name + "(...): 'components' must lie in [1, 100000], got " +
                std::to_string(w.components));
  }
}

}  // namespace

plugin::Environment build_environment(const SeaSpec& sea, const AirSpec& air, double gravity) {
  require(std::isfinite(gravity) && gravity >= 0, "gravity must be a finite value >= 0, got " + num(gravity));
  plugin::Environment env;
  env.gravity = gravity;
  env.sea.present = sea.present;
  env.sea.level = sea.level;
  env.sea.density = sea.density;
  env.sea.depth = sea.depth;
  if (sea.present) {
    require(std::isfinite(sea.level), "sea: 'level' must be a finite height, got " + num(sea.level));
    require(std::isfinite(sea.density) && sea.density > 0,
            "sea: 'density' must be > 0 kg/m^3, got " + num(sea.density) + " kg/m^3");
    require(sea.depth > 0, "sea: 'depth' must be > 0 m (or left out for deep water), got " + num(sea.depth) + " m");
    require(gravity > 0 || sea.waves.kind == WaveSpec::Kind::calm, "sea: waves need gravity > 0");
    check_waves(sea.waves, sea, gravity);
    if (sea.waves.kind != WaveSpec::Kind::calm) {
      const WaveSpec& w = sea.waves;
      std::vector<plugin::WaveField::Component> c;
      if (w.kind == WaveSpec::Kind::regular) {
        c = regular_components(w.height, w.period, w.heading, w.phase, sea.depth, gravity);
      } else {
        const double gamma = w.kind == WaveSpec::Kind::jonswap ? w.gamma : 1.0;
        c = jonswap_components(w.height, w.period, gamma, w.heading, w.seed, w.components, sea.depth, gravity);
      }
      env.sea.waves = std::make_shared<AiryWaveField>(std::move(c), sea.level, sea.depth, sea.density, gravity);
    }
  } else {
    require(sea.waves.kind == WaveSpec::Kind::calm, "waves need a sea: declare them inside 'sea { ... }'");
  }
  require(std::isfinite(air.density) && air.density >= 0,
          "air: 'density' must be >= 0 kg/m^3, got " + num(air.density) + " kg/m^3");
  env.air.density = air.density;
  // The wind field: heights measured from the still-water level (the ground without a sea).
  if (air.wind.profile != WindSpec::Profile::none) env.air.wind = make_wind_field(air.wind, sea.present ? sea.level : 0.0);
  return env;
}

}  // namespace scn::env
