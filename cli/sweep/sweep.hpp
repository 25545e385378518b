#pragma once
// Sweeps: many deterministic runs of one scenario with `param` values overridden exactly as
// `scn run --set name=value` does. This header holds the parts free of processes and MPI:
// the sweep definition (grids, lists, Monte Carlo draws, the sweep file), its expansion into
// cases, the stored definition (sweep.def.json) and the aggregate (sweep.csv, sweep.json).
//
// Values stay text: every case value is a `--set` value ("2 m/min", "812.5 t") that the
// language front end parses and dimension-checks; SI values come from the same front end
// through an Evaluate callback.
//
// Monte Carlo: for each distribution a std::mt19937_64 (its output sequence is fixed by the
// C++ standard) seeded with splitmix64(seed ^ fnv1a(param)); u = (x >> 11) · 2^-53 in [0, 1);
//   uniform(a, b):    x = a + (b − a) u                    mean (a+b)/2,  variance (b−a)²/12
//   normal(m, s):     x = m + s √(−2 ln(1−u₁)) cos(2π u₂)  (Box–Muller) mean m, variance s²
//   table(file):      value i with probability wᵢ / Σw     (a discrete distribution)
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace scn::sweep {

using Overrides = std::vector<std::pair<std::string, std::string>>;

/// Bad sweep input; the message says where (option or file:line), what was expected.
class SweepError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Evaluates overrides through the scenario's front end: fills `si` (parameter → SI value)
/// for every overridden parameter; returns "" or the diagnostics (param and dimension).
using Evaluate = std::function<std::string(const Overrides& overrides, std::map<std::string, double>& si)>;

/// One axis of a full-factorial (or paired) sweep: a parameter and its value texts.
struct Axis {
  std::string param;
  std::string origin;               // "--grid hoist_rate=1:4:4 m/min", "cases.sweep:3"
  std::vector<std::string> values;  // `--set` value texts
};

struct Distribution {
  enum class Kind { normal, uniform, table };
  Kind kind = Kind::normal;
  std::string param, origin;
  std::string a, b;                 // argument texts ("800 t", "20 t")
  std::vector<std::string> table_values;
  std::vector<double> table_weights;
};

struct Definition {
  std::vector<Axis> axes;           // grids and lists, in the order given
  std::vector<Distribution> mc;     // drawn together: one axis of `samples` cases
  std::size_t samples = 0;
  std::uint64_t seed = 1;
  bool paired = false;              // zip the axes instead of the full factorial
  Overrides fixed;                  // --set (and `set` lines): the same in every case
};

/// "hoist_rate=1:4:4 m/min" → 4 values from 1 to 4 m/min (count ≥ 1; 1 gives the first).
Axis parse_grid(const std::string& text, const std::string& origin);
/// "mass=700 t,800 t,900 t".
Axis parse_list(const std::string& text, const std::string& origin);
/// "mass=normal(800 t, 20 t)", "x=uniform(1 m, 2 m)", "hs=table(hs.csv)" (a relative table
/// path is taken from base_dir). Table file: lines `value, weight`; '#' starts a comment.
Distribution parse_mc(const std::string& text, const std::string& origin, const std::string& base_dir);
/// Adds a sweep file's lines to `def` (format: docs/sweep.md).
void read_sweep_file(const std::string& path, Definition& def);

/// The drawn values of one distribution: texts in the unit of its first argument and SI.
struct Draws {
  std::vector<std::string> texts;
  std::vector<double> si;
};
Draws draw(const Distribution& d, std::uint64_t seed, std::size_t n, const Evaluate& evaluate);

struct Case {
  std::string id;                   // "0001", …
  Overrides params;                 // the varied parameters, in axis order
  std::map<std::string, double> si; // their SI values
};

/// All cases of a definition (ids from 0001, width ≥ 4). Checks every distinct value once
/// through `evaluate` (dimension errors name the parameter and the expected dimension).
std::vector<Case> expand(const Definition& def, const Evaluate& evaluate);

/// Shortest text that reads back as the same double.
std::string number_text(double v);
/// FNV-1a 64 of a text, as 16 hex digits.
std::string hash_text(const std::string& text);

/// What a finished case left: its completion marker (case.json) and summary.json.
struct CaseRecord {
  std::string id;
  Overrides params;
  std::string status;               // ok, failed, error, crashed; "" when not complete
  int exit_status = -1;             // the run's exit code, or −signal
  std::string reason;               // why it failed
};

/// Writes `text` to `path` through a temporary file, fsync and rename.
void write_atomically(const std::string& path, const std::string& text);

/// Rebuilds sweep.csv and sweep.json in `dir` from the cases' folders; returns the summary
/// printed by the CLI (counts, worst case).
std::string write_aggregate(const std::string& dir, const std::vector<Case>& cases,
                            const std::vector<std::string>& param_names);

}  // namespace scn::sweep
