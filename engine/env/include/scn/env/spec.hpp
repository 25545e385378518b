#pragma once
// Plain-data description of the environment a scenario declares (`sea { … }`, `air { … }`),
// SI throughout, and the builder that turns it into the plugin::Environment every force
// module reads. The language fills these structs; a scenario built in C++ fills them too.
//
// Conventions: world axes, z up; headings are angles in the horizontal plane measured from
// +x towards +y, giving the direction a wave travels / the wind blows towards.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "scn/plugin/environment.hpp"
#include "scn/plugin/manifest.hpp"

namespace scn::env {

struct WaveSpec {
  enum class Kind { calm, regular, jonswap, pierson_moskowitz };
  Kind kind = Kind::calm;
  double height = 0;       ///< regular: wave height H = 2a (m); spectra: significant height Hs (m)
  double period = 0;       ///< regular: period T (s); spectra: peak period Tp (s)
  double gamma = 3.3;      ///< JONSWAP peak enhancement (1 gives Pierson–Moskowitz)
  double heading = 0;      ///< direction of travel (rad)
  double phase = 0;        ///< regular: phase φ (rad)
  std::uint64_t seed = 1;  ///< spectra: random phases (deterministic per seed)
  int components = 200;    ///< spectra: number of frequency components
};

/// A named horizontal point where the run observes the incident waves (`probe P1 at (x, y)`).
struct WaveProbe {
  std::string name;
  double x = 0, y = 0;  ///< world (m)
};

/// What a probe reports: the one declaration the language and the runtime read.
///   elevation  η(x, y, t), the incident free surface above the still-water level (m)
inline const std::vector<plugin::ObservableSpec>& probe_observables() {
  static const std::vector<plugin::ObservableSpec> list = {
      {"elevation", plugin::dim::length, false, "incident wave elevation above the still-water level"}};
  return list;
}

struct SeaSpec {
  bool present = false;
  double level = 0.0;       ///< still-water level z (m)
  double density = 1025.0;  ///< kg/m³
  double depth = std::numeric_limits<double>::infinity();  ///< m
  WaveSpec waves;
  std::vector<WaveProbe> probes;
};

struct WindSpec {
  enum class Profile { none, npd, power_law };
  Profile profile = Profile::none;
  double speed = 0;             ///< U0: 1-hour mean speed at 10 m above the still-water level (m/s)
  double heading = 0;           ///< direction the wind blows towards (rad)
  double exponent = 0.11;       ///< power law U(z) = U0 (z/10)^exponent
  double averaging_time = 3600; ///< s; NPD/ISO 19901-1 gust reduction below one hour
  bool gust = false;            ///< dynamic wind from the NPD (Frøya) spectrum
  std::uint64_t seed = 1;
  int components = 200;
};

struct AirSpec {
  double density = 1.225;  ///< kg/m³
  WindSpec wind;
};

/// The environment for one run: validates the specs (throws std::invalid_argument naming
/// the value and what is allowed) and builds the wave and wind fields.
plugin::Environment build_environment(const SeaSpec& sea, const AirSpec& air, double gravity = 9.80665);

}  // namespace scn::env
