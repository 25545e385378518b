// Every observable a shipped force module declares (plugins/manifests, plugins/marine), read
// through its declaration by lint and run: for each module a small model at rest, a Watch
// action that ends when every one of the module's observables is within a tolerance of its
// hand-computed value (written in its declared unit, so lint checks the dimension), and the
// recorded column of each at that time. The table must have a row for every declaration.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scn_test/shipped.hpp"

using namespace scn;
using test::Shipped;
namespace fs = std::filesystem;

namespace {

constexpr double kG = 9.80665;

struct Row {
  std::string observable;  // as a script names it: Target.name or Instance.name
  double value;            // SI
  const char* unit;        // the SI unit of its declared dimension, as the language writes it
  double tolerance;        // absolute, SI
};

struct ModuleCase {
  std::string module;
  std::string model;  // the scenario without its actions
  std::vector<Row> rows;
};

/// The elastic catenary with a laid part and no seabed friction (the module's quasi-static
/// model): horizontal span X and fairlead height h above the seabed give H and V by Newton's
/// method on
///   X = L − V/w + (H/w) asinh(V/H) + H L/EA,   h = (H/w)(√(1 + (V/H)²) − 1) + V²/(2 EA w).
std::pair<double, double> catenary(double X, double h, double L, double w, double EA) {
  auto f = [&](double H, double V) {
    return std::pair{L - V / w + H / w * std::asinh(V / H) + H * L / EA - X,
                     H / w * (std::sqrt(1 + V * V / (H * H)) - 1) + V * V / (2 * EA * w) - h};
  };
  double H = 50 * w, V = w * std::sqrt(h * h + 2 * h * 50);
  for (int it = 0; it < 100; ++it) {
    const auto [f1, f2] = f(H, V);
    const double dH = 1e-6 * H, dV = 1e-6 * V;
    const auto [a1, a2] = f(H + dH, V);
    const auto [b1, b2] = f(H, V + dV);
    const double j11 = (a1 - f1) / dH, j21 = (a2 - f2) / dH, j12 = (b1 - f1) / dV, j22 = (b2 - f2) / dV;
    const double det = j11 * j22 - j12 * j21;
    H -= (f1 * j22 - f2 * j12) / det;
    V -= (j11 * f2 - j21 * f1) / det;
  }
  return {H, V};
}

std::vector<ModuleCase> cases() {
  std::vector<ModuleCase> out;
  const std::string head = "gravity = [0, 0, -9.80665] m/s^2\nintegrator rk4 { step = 0.5 ms }\nforce gravity G { }\n";
  const double W = 1000 * kG;
  // A 1 t box on its bottom corners (contact) and on a pressure grid over its bottom face
  // (support): each carries the weight.
  out.push_back({"contact", head + R"(
body Block { mass = 1000 kg  shape = box(2 m, 2 m, 1 m) }
force contact C { target = Block  with = ground  stiffness = 1e7 N/m  damping = 2e5 N.s/m }
init { Block.position = [0, 0, 0.5] m }
)",
                 {{"Block.contact_force", W, "N", 1.0}, {"C.contact_force", W, "N", 1.0}}});
  out.push_back({"support", head + R"(
body Block { mass = 1000 kg  shape = box(2 m, 2 m, 1 m) }
force support S { target = Block  with = ground  stiffness = 1e7 N/m^3  damping = 1e6 N.s/m^3 }
init { Block.position = [0, 0, 0.5] m }
)",
                 {{"S.load", W, "N", 1.0},
                  {"Block.load", W, "N", 1.0},
                  {"S.in_contact", 1.0, "", 1e-9},
                  {"Block.on_support", 1.0, "", 1e-9}}});
  // A 10 × 10 × 4 m box of ρ L B T = 205 t floats at a 2 m draft (statics), 200 m³ displaced.
  {
    const double rho = 1025, m = rho * 10 * 10 * 2;
    std::ostringstream s;
    s.precision(12);
    s << head << "sea { level = 0 m  depth = 50 m }\nbody Hull { mass = " << m
      << " kg  shape = box(10 m, 10 m, 4 m) }\n"
         "force hydrostatic H { target = Hull  hull = box  size = [10, 10, 4] m }\n"
         "init { Hull.position = [0, 0, 0.2] m }\n";
    out.push_back({"hydrostatic", s.str(),
                   {{"Hull.displaced_volume", 200.0, "m^3", 1e-4},
                    {"H.buoyancy", m * kG, "N", 1.0},
                    {"Hull.draft", 2.0, "m", 1e-6}}});
  }
  // One chain from a fixed fairlead 20 m above the seabed to an anchor 295 m away: the
  // elastic catenary above; the laid part leaves the anchor flat (no uplift, no vertical pull).
  {
    const double L = 300, w = 1000, EA = 500e6, h = 20, X = 295, MBL = 5e6;
    const auto [H, V] = catenary(X, h, L, w, EA);
    const double T = std::hypot(H, V);
    out.push_back({"mooring", head + R"(
body Quay { fixed = true  point fl = [0, 0, 20] m }
force mooring M { fairlead = Quay.fl  anchor = [295, 0, 0] m  length = 300 m  weight = 1 kN/m  EA = 500 MN  MBL = 5 MN }
)",
                   {{"M.fairlead_tension", T, "N", 1e-3 * T},
                    {"M.horizontal_tension", H, "N", 1e-3 * H},
                    {"M.vertical_tension", V, "N", 1e-3 * V},
                    {"M.laid_length", L - V / w, "m", 1e-3 * (L - V / w)},
                    {"M.anchor_vertical_force", 0.0, "N", 1e-6},
                    {"M.anchor_uplift_angle", 0.0, "rad", 1e-9},
                    {"M.utilisation", T / MBL, "", 1e-3 * T / MBL}}});
  }
  // 20 m/s (1-hour mean at 10 m) along +x on a 3 × 2 × 4 m box centred 10 m up: the 2 × 4 m
  // face, shape coefficient 1 (box), ½ ρ_air Cs A U² with the standard air density.
  {
    const double A = 2 * 4, U = 20, F = 0.5 * 1.225 * 1.0 * A * U * U;
    out.push_back({"wind", head + R"(
body Mast { fixed = true  shape = box(3 m, 2 m, 4 m) }
force wind Wd { target = Mast  speed = 20 m/s  heading = 0 deg }
init { Mast.position = [0, 0, 10] m }
)",
                   {{"Mast.wind_force", F, "N", 1e-6 * F},
                    {"Wd.relative_speed", U, "m/s", 1e-9},
                    {"Mast.projected_area", A, "m^2", 1e-9}}});
  }
  // The floating sphere of radius 5 m (BEMIO file) at rest in calm water after the statics:
  // no radiation, excitation or viscous force; the restoring force carries the weight.
  if (!std::string(SCN_SPHERE_H5).empty() && fs::exists(SCN_SPHERE_H5)) {
    const double m = 261724;
    out.push_back({"hydrodynamic",
                   "gravity = [0, 0, -9.80665] m/s^2\nintegrator rk4 { step = 10 ms }\nforce gravity G { }\n"
                   "sea { density = 1000 kg/m^3 }\n"
                   "body Sphere { mass = 261724 kg  com = [0, 0, -2] m  inertia = [2.617e6, 2.617e6, 2.617e6] kg.m^2 }\n"
                   "force hydrodynamic Hd { target = Sphere  file = \"" SCN_SPHERE_H5 "\"  memory = 10 s  restoring = on }\n"
                   "init { Sphere.position = [0, 0, 0.5] m }\n",
                   {{"Sphere.radiation_force", 0.0, "N", 1.0},
                    {"Sphere.excitation_force", 0.0, "N", 1e-9},
                    {"Hd.restoring_force", m * kG, "N", 1e-4 * m * kG},
                    {"Sphere.viscous_force", 0.0, "N", 1e-9}}});
  }
  return out;
}

/// The recorded row at time t of timeseries.csv, by column name.
std::map<std::string, double> row_at(const fs::path& csv, double t) {
  std::ifstream f(csv);
  std::string line, cell;
  std::getline(f, line);
  std::vector<std::string> names;
  std::stringstream h(line);
  while (std::getline(h, cell, ',')) names.push_back(cell);
  std::map<std::string, double> row;
  while (std::getline(f, line)) {
    std::stringstream r(line);
    std::vector<double> v;
    while (std::getline(r, cell, ',')) v.push_back(std::atof(cell.c_str()));
    if (!v.empty() && std::abs(v[0] - t) < 1e-9)
      for (std::size_t i = 0; i < names.size() && i < v.size(); ++i) row[names[i]] = v[i];
  }
  return row;
}

}  // namespace

TEST(RunSpec, EveryModuleObservableReadsThePhysicalValue) {
  Shipped shipped;
  const std::vector<ModuleCase> table = cases();
  // A row for every observable every shipped module declares (the hydrodynamic module's
  // only when its BEM file is at hand).
  for (const auto& f : shipped.registry.forces()) {
    const ModuleCase* c = nullptr;
    for (const ModuleCase& mc : table) c = mc.module == f.manifest->name ? &mc : c;
    if (f.manifest->observables.empty()) continue;
    if (c == nullptr) {
      if (f.manifest->name == "hydrodynamic") continue;  // sphere.h5 not found
      ADD_FAILURE() << "no case for the force module '" << f.manifest->name << "'";
      continue;
    }
    for (const auto& o : f.manifest->observables) {
      bool covered = false;
      for (const Row& r : c->rows) covered = covered || r.observable.substr(r.observable.find('.') + 1) == o.name;
      EXPECT_TRUE(covered) << "no row for " << f.manifest->name << "'s observable '" << o.name << "'";
    }
  }
  for (const ModuleCase& c : table) {
    SCOPED_TRACE(c.module);
    std::ostringstream until;
    until.precision(12);
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
      const Row& r = c.rows[k];
      until << (k ? " and " : "") << r.observable << " > " << r.value - r.tolerance << " " << r.unit << " and "
            << r.observable << " < " << r.value + r.tolerance << " " << r.unit;
    }
    // Settled after 1 s; Watch starts then and polls every 2 s: it ends at 3 s if every
    // observable reads its value. The run stops at 5 s at the latest.
    const std::string text = c.model +
                             "action Settle { start at 0 s  do normal  until elapsed 1 s }\n"
                             "action Watch { start after Settle  interval 2 s  do normal  until " +
                             until.str() + " }\nstop when all done\n";
    const fs::path src = test::scratch("modobs_src_" + c.module), out = test::scratch("modobs_" + c.module);
    const dsl::LoadResult doc = shipped.text(src, c.module, text);
    ASSERT_EQ(doc.diagnostics.error_count(), 0u) << test::diagnostics(doc);
    runtime::Simulation sim = shipped.simulation(doc);
    runtime::RunOptions o;
    o.record_interval = 0.5;
    o.until = 5.0;
    o.output_dir = out.string();
    const runtime::RunResult res = sim.run(o);
    ASSERT_TRUE(res.ok) << res.error;
    ASSERT_EQ(res.actions.size(), 2u);
    EXPECT_EQ(res.actions[1].outcome, scenario::ActionOutcome::kDone);
    EXPECT_NEAR(res.actions[1].end, 3.0, 1e-9) << "some observable was off its value at 3 s (below)";
    const std::map<std::string, double> row = row_at(out / "timeseries.csv", 3.0);
    for (const Row& r : c.rows) {
      // A body's module observables are recorded under the body (Block.contact_force), a
      // module without a target's under its instance (M.fairlead_tension).
      auto it = row.find(r.observable);
      const std::string name = r.observable.substr(r.observable.find('.'));
      for (auto k = row.begin(); it == row.end() && k != row.end(); ++k)
        if (k->first.size() > name.size() && k->first.compare(k->first.size() - name.size(), name.size(), name) == 0) it = k;
      ASSERT_NE(it, row.end()) << "no column of " << r.observable << " at 3 s";
      EXPECT_NEAR(it->second, r.value, r.tolerance) << it->first;
    }
  }
}
