// Force module `mooring`: one quasi-static elastic catenary line (catenary.hpp) from a fairlead
// point on a body to an anchor on the seabed (a world point) or to a point of another body.
//
// At every evaluation, with p_f the fairlead and p_a the anchor (world):
//   X = |(p_f − p_a)_xy|, Z = (p_f − p_a)_z, e_h = −(p_f − p_a)_xy / X
//   (H, V) = solve_catenary(line, X, Z)   warm-started from the previous evaluation
//   force on the fairlead body   F_f = H e_h − V e_z
//   force on an anchor body      F_a = −H_A e_h + V_A e_z      (nothing for a world anchor)
// The line lies in the vertical plane through anchor and fairlead. Seabed contact (the
// laid part carries no vertical load) applies when the anchor is a world point on the seabed:
// the sea's seabed (level − depth) when the scenario has a sea of finite depth, else the
// `seabed_z` setting, else the anchor's own height. Submerged weight per metre: `weight`, or
// w = (μ − ρ π d²/4) g from `mass_per_length` μ and the volume-equivalent `diameter` d, with
// the sea's density ρ and the environment's g.
#include <cmath>
#include <numbers>

#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "catenary.hpp"
#include "modules.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;

class Mooring final : public mbd::ForceElement, public ObservableSource {
 public:
  Mooring(std::string name, const PointRef& fairlead, bool anchor_on_body, const PointRef& anchor,
          const marine::CatenaryLine& line, double mbl)
      : ForceElement(std::move(name)), fb_(fairlead.body), fp_(to_vec(fairlead.position)),
        anchor_on_body_(anchor_on_body), ab_(anchor.body), ap_(to_vec(anchor.position)), line_(line), mbl_(mbl) {}

  std::optional<double> observable(std::string_view name) const override {
    if (name == "fairlead_tension") return s_.tension();
    if (name == "horizontal_tension") return s_.H;
    if (name == "vertical_tension") return s_.V;
    if (name == "anchor_uplift_angle") return std::max(s_.anchor_angle(), 0.0);
    if (name == "anchor_vertical_force") return s_.anchor_V;
    if (name == "laid_length") return s_.laid_length;
    if (name == "utilisation") return mbl_ > 0.0 ? s_.tension() / mbl_ : 0.0;
    return std::nullopt;
  }
  const marine::CatenarySolution& solution() const { return s_; }
  /// Evaluations whose solve missed the tolerance (numerical trouble, reported not thrown).
  long failures() const { return failures_; }

 private:
  void do_apply(const mbd::World& w, double, mbd::ForceAccumulator& acc) override {
    const mbd::Vec3 pf = w.point_position(fb_, fp_);
    const mbd::Vec3 pa = anchor_on_body_ ? w.point_position(ab_, ap_) : ap_;
    const mbd::Vec3 r = pf - pa;
    const double X = std::sqrt(r.x() * r.x() + r.y() * r.y());
    s_ = marine::solve_catenary(line_, X, r.z(), have_ ? &s_ : nullptr);
    have_ = true;
    if (!s_.converged) ++failures_;
    const mbd::Vec3 eh = X > 0.0 ? mbd::Vec3(-r.x() / X, -r.y() / X, 0.0) : mbd::Vec3::Zero();
    acc.add_force_at_body_point(fb_, s_.H * eh - s_.V * mbd::Vec3::UnitZ(), fp_);
    if (anchor_on_body_) acc.add_force_at_world_point(ab_, -s_.anchor_H * eh + s_.anchor_V * mbd::Vec3::UnitZ(), pa);
  }

  mbd::BodyRef fb_;
  mbd::Vec3 fp_;
  bool anchor_on_body_;
  mbd::BodyRef ab_;
  mbd::Vec3 ap_;  // user frame of the anchor body, or world
  marine::CatenaryLine line_;
  double mbl_;
  marine::CatenarySolution s_;
  bool have_ = false;
  long failures_ = 0;
};

class MooringModule final : public ForceModuleKind {
 public:
  MooringModule() {
    m_.name = "mooring";
    m_.target = TargetKind::none;
    m_.description = "quasi-static elastic catenary mooring line with seabed contact, fairlead on a body";
    m_.settings = {
        reference("fairlead").required().describe("fairlead point Body.point (the line pulls it)"),
        vector3("anchor", d::length).describe("anchor position, world (give this or anchor_point)"),
        reference("anchor_point").describe("anchor on a body point Body.point, no seabed contact (instead of anchor)"),
        quantity("length", d::length).required().min(1e-6).describe("unstretched length L (m)"),
        quantity("weight", d::force / d::length).min(0.0)
            .describe("submerged weight per metre w (N/m); or mass_per_length and diameter"),
        quantity("mass_per_length", d::mass / d::length).min(0.0).describe("mass per metre μ (kg/m)"),
        quantity("diameter", d::length).min(0.0)
            .describe("volume-equivalent diameter d for the buoyancy ρ π d²/4 g per metre (m)"),
        quantity("EA", d::force).required().min(1e-6).describe("axial stiffness EA (N)"),
        quantity("MBL", d::force).min(0.0).describe("minimum breaking load (N), for utilisation = T/MBL"),
        quantity("seabed_z", d::length).describe("seabed height when the scenario has no sea (default: the anchor's z)"),
        quantity("seabed_friction", d::none).default_value(0.0).min(0.0)
            .describe("friction coefficient μ of the laid part (0: off)"),
    };
    m_.observables = {
        observable("fairlead_tension", d::force, "√(H² + V²) at the fairlead"),
        observable("horizontal_tension", d::force, "H"),
        observable("vertical_tension", d::force, "V at the fairlead"),
        observable("anchor_uplift_angle", d::angle, "angle of the line above the seabed at the anchor"),
        observable("anchor_vertical_force", d::force, "vertical pull on the anchor (negative: line below it)"),
        observable("laid_length", d::length, "unstretched length resting on the seabed"),
        observable("utilisation", d::none, "fairlead tension / MBL (0 without MBL)"),
    };
  }
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World&, const std::string& instance, const Target&,
                                            const Settings& s, const Environment& env) const override {
    const std::string who = "mooring '" + instance + "'";
    check_settings(who, m_.settings, s);
    const PointRef fairlead = s.get("fairlead").point;
    if (fairlead.body.is_ground())
      throw SettingError(who + ": the fairlead '" + s.get("fairlead").text + "' is on a fixed body; give a point of a moving body");
    if (s.has("anchor") == s.has("anchor_point"))
      throw SettingError(who + ": give exactly one of 'anchor' (world position) and 'anchor_point' (Body.point)");

    marine::CatenaryLine line;
    line.length = s.number("length");
    line.EA = s.number("EA");
    line.friction = number_or_default(m_.settings, s, "seabed_friction");
    if (s.has("weight") == s.has("mass_per_length"))
      throw SettingError(who + ": give exactly one of 'weight' (submerged, N/m) and 'mass_per_length' (with 'diameter')");
    if (s.has("weight")) {
      if (s.has("diameter")) throw SettingError(who + ": 'diameter' goes with 'mass_per_length', not with 'weight'");
      line.weight = s.number("weight");
    } else {
      if (!s.has("diameter"))
        throw SettingError(who + ": 'mass_per_length' needs the volume-equivalent 'diameter' for the buoyancy (0 m for none)");
      if (!(env.gravity > 0.0))
        throw SettingError(who + ": 'mass_per_length' needs gravity for the line's weight (the scenario's gravity is 0); "
                                 "give the submerged 'weight' per metre instead");
      const double dia = s.number("diameter");
      line.weight = (s.number("mass_per_length") - env.sea.density * std::numbers::pi * dia * dia / 4.0) * env.gravity;
      if (line.weight < 0.0)
        throw SettingError(who + ": the line floats (buoyancy ρ π d²/4 exceeds its mass per metre); check 'diameter'");
    }

    PointRef anchor;
    const bool on_body = s.has("anchor_point");
    if (on_body) {
      anchor = s.get("anchor_point").point;
      line.seabed = false;
      if (s.has("seabed_z"))
        throw SettingError(who + ": 'seabed_z' applies to a world 'anchor'; a line to 'anchor_point' has no seabed contact");
    } else {
      const auto& a = s.get("anchor").vector;
      anchor.position = a;
      double seabed = a[2];
      const bool sea_bed = env.sea.present && std::isfinite(env.sea.depth);
      if (sea_bed && s.has("seabed_z"))
        throw SettingError(who + ": the sea's depth gives the seabed (z = " + std::to_string(env.sea.seabed()) +
                           " m); remove 'seabed_z'");
      if (sea_bed) seabed = env.sea.seabed();
      if (s.has("seabed_z")) seabed = s.number("seabed_z");
      if (a[2] < seabed - 1e-3)
        throw SettingError(who + ": the anchor (z = " + std::to_string(a[2]) + " m) is below the seabed (z = " +
                           std::to_string(seabed) + " m)");
      line.seabed = a[2] <= seabed + 1e-3;
    }
    const double mbl = s.has("MBL") ? s.number("MBL") : 0.0;
    return std::make_unique<Mooring>(instance, fairlead, on_body, anchor, line, mbl);
  }

 private:
  ForceModuleManifest m_;
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_mooring_module() { return std::make_unique<MooringModule>(); }

}  // namespace scn::plugins
