// A force module `abort_at` that ends its process with SIGABRT once the time reaches its
// setting `time`: the sweep's test of a case that crashes.
#include <cstdlib>

#include <scn/plugin/check.hpp>
#include <scn/plugin/export.hpp>
#include <scn/plugin/spec.hpp>

namespace {

using namespace scn;
using namespace scn::plugin;

class AbortAt final : public mbd::ForceElement {
 public:
  AbortAt(std::string name, double at) : ForceElement(std::move(name)), at_(at) {}

 private:
  void do_apply(const mbd::World&, double t, mbd::ForceAccumulator&) override {
    if (t >= at_) std::abort();
  }
  double at_;
};

class AbortAtModule final : public ForceModuleKind {
 public:
  AbortAtModule() {
    m_.name = "abort_at";
    m_.target = TargetKind::none;
    m_.description = "ends the process with SIGABRT at a given time (a test of crashed cases)";
    m_.settings = {quantity("time", dim::time).required().describe("when to abort (s)")};
  }
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World&, const std::string& instance, const Target&,
                                            const Settings& s, const Environment&) const override {
    check_settings("abort_at '" + instance + "'", m_.settings, s);
    return std::make_unique<AbortAt>(instance, number_or_default(m_.settings, s, "time"));
  }

 private:
  ForceModuleManifest m_;
};

}  // namespace

SCN_PLUGIN_REGISTER(registrar) { registrar.add_force(std::make_unique<AbortAtModule>()); }
