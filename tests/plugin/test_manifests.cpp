// The plug-ins' manifests keep every setting, target and observable of the language's built-in
// table, and lint validates a plug-in's kind exactly like a built-in one.
#include <gtest/gtest.h>

#include <scn/dsl/frontend.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/registry.hpp>

SCN_PLUGIN_DECLARE_STATIC(scn_actors);
SCN_PLUGIN_DECLARE_STATIC(scn_forces);

namespace scn::test {
namespace {

dsl::ManifestRegistry plugin_manifests() {
  plugin::Registry r;
  r.add_static("scn_actors", SCN_PLUGIN_STATIC_ENTRY(scn_actors));
  r.add_static("scn_forces", SCN_PLUGIN_STATIC_ENTRY(scn_forces));
  dsl::ManifestRegistry m;
  for (const auto& a : r.actors()) m.add_actor(*a.manifest);
  for (const auto& f : r.forces()) m.add_force(*f.manifest);
  return m;
}

void expect_superset(const std::string& kind, const std::vector<plugin::SettingSpec>& builtin,
                     const std::vector<plugin::SettingSpec>& mine) {
  for (const auto& b : builtin) {
    const plugin::SettingSpec* p = nullptr;
    for (const auto& s : mine)
      if (s.name == b.name) p = &s;
    ASSERT_NE(p, nullptr) << kind << "." << b.name;
    EXPECT_EQ(p->kind, b.kind) << kind << "." << b.name;
    EXPECT_EQ(p->dimension, b.dimension) << kind << "." << b.name;
    EXPECT_EQ(p->per_coordinate, b.per_coordinate) << kind << "." << b.name;
    EXPECT_EQ(p->required, b.required) << kind << "." << b.name;
    EXPECT_EQ(p->choices, b.choices) << kind << "." << b.name;
  }
}

TEST(PluginManifests, CoverTheBuiltinTable) {
  const dsl::ManifestRegistry builtin = dsl::builtin_manifests();
  const dsl::ManifestRegistry mine = plugin_manifests();
  EXPECT_EQ(mine.actor_names(), builtin.actor_names());
  EXPECT_EQ(mine.force_names(), builtin.force_names());
  for (const auto& n : builtin.actor_names()) {
    const auto* b = builtin.actor(n);
    const auto* p = mine.actor(n);
    ASSERT_NE(p, nullptr) << n;
    EXPECT_EQ(p->target, b->target) << n;
    EXPECT_EQ(p->driven_observable, b->driven_observable) << n;
    EXPECT_EQ(p->rate_setting, b->rate_setting) << n;
    expect_superset(n, b->settings, p->settings);
    for (const auto& o : b->observables) {
      bool found = false;
      for (const auto& q : p->observables) found = found || (q.name == o.name && q.dimension == o.dimension &&
                                                             q.per_coordinate == o.per_coordinate);
      EXPECT_TRUE(found) << n << " observable " << o.name;
    }
  }
  for (const auto& n : builtin.force_names()) {
    const auto* b = builtin.force(n);
    const auto* p = mine.force(n);
    ASSERT_NE(p, nullptr) << n;
    EXPECT_EQ(p->target, b->target) << n;
    expect_superset(n, b->settings, p->settings);
  }
}

constexpr const char* kModel = R"(
body Base { fixed = true  point top = [0, 0, 10] m }
body Arm { mass = 1 t  shape = box(10 m, 1 m, 1 m)  point tip = [10, 0, 0] m }
joint J1 { kind = revolute  parent = Base  child = Arm  axis = [0, 1, 0]  limits = [0 deg, 90 deg] }
init { J1.angle = 10 deg }
)";

std::vector<std::string> codes(const std::string& actions) {
  const dsl::ManifestRegistry m = plugin_manifests();
  dsl::LoadOptions o;
  o.manifests = &m;
  const auto r = dsl::load_text("t.scn", std::string(kModel) + actions + "stop when all done\n", o);
  std::vector<std::string> out;
  for (const auto& d : r.diagnostics.all()) out.push_back(d.code + ": " + d.message);
  return out;
}

TEST(PluginManifests, LintChecksPluginSettings) {
  // A setting only the plug-in declares is accepted...
  EXPECT_TRUE(codes("action A1 { start at 0 s  do joint J1 rate = 1 deg/s  target = 20 deg  bandwidth = 5 Hz"
                    "  until J1.angle reaches 20 deg }\n")
                  .empty());
  // ...an unknown one, a wrong dimension and a wrong target are reported.
  const auto unknown = codes("action A1 { start at 0 s  do joint J1 rat = 1 deg/s  until J1.angle reaches 20 deg }\n");
  ASSERT_FALSE(unknown.empty());
  EXPECT_NE(unknown[0].find("rat"), std::string::npos) << unknown[0];
  const auto dim = codes("action A1 { start at 0 s  do joint J1 rate = 1 deg/s  target = 2 kg"
                         "  until J1.angle reaches 20 deg }\n");
  ASSERT_FALSE(dim.empty());
  EXPECT_NE(dim[0].find("target"), std::string::npos) << dim[0];
  const auto target = codes("action A1 { start at 0 s  do wire J1 rate = 1 m/s  until J1.angle reaches 20 deg }\n");
  ASSERT_FALSE(target.empty());
}

}  // namespace
}  // namespace scn::test
