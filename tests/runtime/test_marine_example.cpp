// examples/moored_barge_wind.scn end to end with the shipped plug-ins: the recorded wind force
// against ½ ρ Cs A U² with the ISO 19901-1 (NPD) profile on the freeboard by hand, and the mean
// offset against that force over the mooring's horizontal stiffness (issue: within 2 %).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <map>
#include <vector>

#include "catenary.hpp"
#include "scn/dsl/frontend.hpp"
#include "scn/dsl/manifests.hpp"
#include "scn/plugin/export.hpp"
#include "scn/plugin/registry.hpp"
#include "scn/runtime/compile.hpp"
#include "scn/runtime/simulation.hpp"
#include "scn_test/results.hpp"
#include "scn_test/shipped.hpp"


using namespace scn;
namespace fs = std::filesystem;

namespace {


// The last row of timeseries.csv by column name.
std::map<std::string, double> last_row(const fs::path& file) {
  std::ifstream f(file);
  std::string header, line, last;
  std::getline(f, header);
  while (std::getline(f, line))
    if (!line.empty()) last = line;
  std::map<std::string, double> out;
  std::stringstream hs(header), ls(last);
  for (std::string h, v; std::getline(hs, h, ',') && std::getline(ls, v, ',');) out[h] = std::atof(v.c_str());
  return out;
}

// ISO 19901-1 mean wind at height z (m) for the 1-hour mean U0 at 10 m, averaged over t (s).
double npd_speed(double U0, double z, double t) {
  const double C = 5.73e-2 * std::sqrt(1.0 + 0.148 * U0);
  const double Iu = 0.06 * (1.0 + 0.043 * U0) * std::pow(z / 10.0, -0.22);
  return U0 * (1.0 + C * std::log(z / 10.0)) * (1.0 - 0.41 * Iu * std::log(t / 3600.0));
}

TEST(MooredBargeExample, OffsetIsWindForceOverMooringStiffness) {
  const test::Shipped shipped;
  const dsl::LoadResult loaded = shipped.example("moored_barge_wind.scn");
  ASSERT_EQ(loaded.diagnostics.error_count(), 0u) << test::diagnostics(loaded);
  runtime::Simulation sim = shipped.simulation(loaded);
  runtime::RunOptions o;
  o.record_interval = 10.0;
  const fs::path out = scn::test::scratch("example_moored_barge_wind");
  o.output_dir = out.string();
  sim.run(o);
  auto row = last_row(out / "timeseries.csv");
  for (const char* c : {"Barge.x", "Barge.y", "Barge.z", "Barge.wind_force", "M1.fairlead_tension", "M1.laid_length"})
    ASSERT_TRUE(row.count(c)) << "no column " << c;

  // Wind by hand: the freeboard box above the waterline, 30° off the bow, at rest.
  const double heading = 30.0 * std::numbers::pi / 180.0;
  const double freeboard = 4.0 + row["Barge.z"];  // box 8 m high about the body origin
  const double area = (std::cos(heading) * 30.0 + std::sin(heading) * 100.0) * freeboard;
  const double U = npd_speed(20.0, freeboard / 2.0, 60.0);
  const double F = 0.5 * 1.225 * 1.0 * area * U * U;
  EXPECT_NEAR(row["Barge.wind_force"] / F, 1.0, 0.01) << "recorded " << row["Barge.wind_force"] << " N, hand " << F;

  // The mooring's horizontal stiffness at the initial position: per line
  // K = ∂H/∂X n nᵀ + (H/X)(I − n nᵀ), n the horizontal direction from fairlead to anchor.
  const marine::CatenaryLine chain{600.0, 1000.0, 5e8, true, 0.0};
  const double fl[4][2] = {{50, 15}, {-50, 15}, {-50, -15}, {50, -15}};
  const double an[4][2] = {{445.98, 410.98}, {-445.98, 410.98}, {-445.98, -410.98}, {445.98, -410.98}};
  Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
  const double Z = 100.0 + row["Barge.z"] + 1.0;  // fairleads 1 m above the body origin
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector2d r(an[i][0] - fl[i][0], an[i][1] - fl[i][1]);
    const double X = r.norm();
    const Eigen::Vector2d n = r / X;
    const marine::CatenarySolution s = marine::solve_catenary(chain, X, Z);
    const double kHX = marine::catenary_stiffness(chain, s)[0];
    K += kHX * n * n.transpose() + (s.H / X) * (Eigen::Matrix2d::Identity() - n * n.transpose());
  }
  const Eigen::Vector2d offset_ref = K.inverse() * (F * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  const Eigen::Vector2d offset(row["Barge.x"], row["Barge.y"]);
  EXPECT_LT((offset - offset_ref).norm() / offset_ref.norm(), 0.02)
      << "offset (" << offset.x() << ", " << offset.y() << ") m, F/K (" << offset_ref.x() << ", " << offset_ref.y() << ") m";
  RecordProperty("offset_over_reference", std::to_string(offset.norm() / offset_ref.norm()));
  // the line anchored upwind (M3, at −x −y) is pulled tighter than the one downwind (M1)
  EXPECT_GT(row["M3.fairlead_tension"], row["M1.fairlead_tension"]);
  EXPECT_LT(row["M3.laid_length"], row["M1.laid_length"]);
}

// Every row of timeseries.csv by column name.
std::map<std::string, std::vector<double>> columns(const fs::path& file) {
  std::ifstream f(file);
  std::string header, line;
  std::getline(f, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string h; std::getline(hs, h, ',');) names.push_back(h);
  std::map<std::string, std::vector<double>> out;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string v; std::getline(ls, v, ',') && k < names.size(); ++k) out[names[k]].push_back(std::atof(v.c_str()));
  }
  return out;
}

// examples/moored_barge_waves.scn (the moored barge in wind and a JONSWAP sea), shortened to
// 3 minutes: the waves move the barge, which heaves about its calm draft (mean heave −1 m, the
// body origin 1 m below the level: ρ L B T = m) and stays on lines that carry tension below
// their breaking load.
TEST(MooredBargeExample, RidesTheWavesOnItsLines) {
  SCN_TEST_FULL_RUN();
  const test::Shipped shipped;
  dsl::LoadOptions lo = shipped.options();
  lo.overrides = {{"duration", "3 min"}};
  const dsl::LoadResult loaded = dsl::load_file(test::source_dir() + "/examples/moored_barge_waves.scn", lo);
  ASSERT_EQ(loaded.diagnostics.error_count(), 0u) << test::diagnostics(loaded);
  runtime::Simulation sim = shipped.simulation(loaded);
  runtime::RunOptions o;
  o.record_interval = 0.5;
  const fs::path out = scn::test::scratch("example_moored_barge_waves");
  o.output_dir = out.string();
  const runtime::RunResult r = sim.run(o);
  ASSERT_TRUE(r.ok) << r.error;
  auto c = columns(out / "timeseries.csv");
  for (const char* k : {"Barge.x", "Barge.z", "M1.fairlead_tension", "M3.fairlead_tension"})
    ASSERT_FALSE(c[k].empty()) << "no column " << k;
  const auto& z = c["Barge.z"];
  ASSERT_GT(z.size(), 300u);
  double mean = 0, var = 0;
  for (double v : z) mean += v;
  mean /= static_cast<double>(z.size());
  for (double v : z) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / static_cast<double>(z.size()));
  EXPECT_NEAR(mean, -1.0, 0.05);
  EXPECT_GT(sd, 0.02);  // the waves (Hs 2 m) heave the barge
  for (const char* k : {"M1.fairlead_tension", "M2.fairlead_tension", "M3.fairlead_tension", "M4.fairlead_tension"})
    for (double T : c[k]) {
      ASSERT_GT(T, 0.0) << k;
      ASSERT_LT(T, 5.5e6) << k;
    }
}

}  // namespace
