#pragma once
// Worlds, contexts and paths shared by the plug-in tests.
#include <dlfcn.h>

#include <filesystem>
#include <string>

#include <scn/mbd/forces.hpp>
#include <scn/plugin/api.hpp>

namespace scn::test {

namespace fs = std::filesystem;

inline fs::path plugin_dir() { return SCN_TEST_PLUGIN_DIR; }
inline fs::path broken(const std::string& name) {
  return fs::path(SCN_TEST_BROKEN_DIR) / name / ("libscn_test_" + name + SCN_TEST_SUFFIX);
}
inline fs::path shipped(const std::string& name) { return plugin_dir() / ("lib" + name + SCN_TEST_SUFFIX); }

/// Is the library mapped in this process? (RTLD_NOLOAD loads nothing.)
inline bool is_loaded(const fs::path& file) {
  void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (!h) return false;
  dlclose(h);
  return true;
}

/// The actor's view of a world at a given time; counts discontinuities.
class TestContext final : public plugin::ActorContext {
 public:
  explicit TestContext(mbd::World& w) : w_(w) {}
  mbd::World& world() override { return w_; }
  double time() const override { return t; }
  void discontinuity() override { ++discontinuities; }
  double t = 0.0;
  int discontinuities = 0;

 private:
  mbd::World& w_;
};

/// One body on a joint of the given type along/about `axis` from the world origin.
inline mbd::MultibodySpec one_body(const std::string& name, mbd::JointType type, const mbd::Vec3& axis, double mass,
                                   const mbd::Vec3& com = mbd::Vec3::Zero(), const mbd::Vec3& inertia = {1, 1, 1}) {
  mbd::MultibodySpec s;
  s.name = name;
  mbd::BodySpec b;
  b.name = "B";
  b.mass = mass;
  b.com = com;
  b.inertia = inertia.asDiagonal();
  s.bodies.push_back(b);
  mbd::JointSpec j;
  j.name = "J";
  j.type = type;
  j.parent = "world";
  j.child = "B";
  j.axis = axis;
  s.joints.push_back(j);
  return s;
}

}  // namespace scn::test
