// Force module `wind`: wind drag on one body.
//
//   U_rel = U_wind(c, t) − v_body(c)                 at the centre c of the projected area
//   F     = ½ ρ_air Cs A(U_rel) |U_rel| U_rel         (N, along the relative wind; no lift)
// applied at c, so it makes a moment about the centre of mass when c is not there. A is the
// area of the body's shape projected on the plane normal to U_rel (d the unit relative wind in
// body axes):
//   box (a, b, c)        A = |d_x| b c + |d_y| a c + |d_z| a b
//   cylinder (r, l) ∥ z  A = 2 r l √(1 − d_z²) + π r² |d_z|
//   sphere (r)           A = π r²
// The shape comes from the model; the settings `size` (a box of these full extents) or `area`
// (a fixed area, whatever the direction) replace it. c is the shape's centre (the body
// origin) or the `centre` setting (a point of the body). With a sea, only the part above the still-water level
// catches wind: A is scaled by the fraction of the shape's vertical extent above the level and
// c raised to the middle of that part (exact for an upright box or vertical cylinder, an
// approximation when the body heels).
//
// Wind: the scenario's `air` wind (environment) when it has one, else the module's own
// settings (speed, heading, profile, …), built into the same engine wind field. Air density
// from the environment.
#include <cmath>
#include <numbers>

#include <scn/env/wind.hpp>
#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "modules.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;

struct Windage {
  enum class Kind { box, cylinder, sphere, area } kind = Kind::area;
  mbd::Vec3 size = mbd::Vec3::Zero();  // box: extents; cylinder: (r, l); sphere: (r)
  double area = 0;                     // Kind::area
  double Cs = 1.0;
  mbd::Vec3 centre = mbd::Vec3::Zero();  // user frame
};

/// Projected area normal to the unit direction u (body axes) (m²).
double projected_area(const Windage& g, const mbd::Vec3& u) {
  switch (g.kind) {
    case Windage::Kind::box:
      return std::abs(u.x()) * g.size.y() * g.size.z() + std::abs(u.y()) * g.size.x() * g.size.z() +
             std::abs(u.z()) * g.size.x() * g.size.y();
    case Windage::Kind::cylinder: {
      const double r = g.size.x(), l = g.size.y();
      return 2.0 * r * l * std::sqrt(std::max(0.0, 1.0 - u.z() * u.z())) + std::numbers::pi * r * r * std::abs(u.z());
    }
    case Windage::Kind::sphere: return std::numbers::pi * g.size.x() * g.size.x();
    case Windage::Kind::area: break;
  }
  return g.area;
}

/// Half the vertical extent of the shape with rotation R (m).
double half_height(const Windage& g, const mbd::Mat3& R) {
  switch (g.kind) {
    case Windage::Kind::box:
      return 0.5 * (std::abs(R(2, 0)) * g.size.x() + std::abs(R(2, 1)) * g.size.y() + std::abs(R(2, 2)) * g.size.z());
    case Windage::Kind::cylinder: {
      const double c = std::abs(R(2, 2));
      return 0.5 * c * g.size.y() + g.size.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    case Windage::Kind::sphere: return g.size.x();
    case Windage::Kind::area: break;
  }
  return 0.0;
}

class Wind final : public mbd::ForceElement, public ObservableSource {
 public:
  Wind(std::string name, mbd::BodyRef b, std::shared_ptr<const WindField> field, const Windage& g, double rho,
       bool sea, double level)
      : ForceElement(std::move(name)), b_(b), field_(std::move(field)), g_(g), rho_(rho), sea_(sea), level_(level) {}

  std::optional<double> observable(std::string_view name) const override {
    if (name == "wind_force") return force_;
    if (name == "relative_speed") return speed_;
    if (name == "projected_area") return area_;
    return std::nullopt;
  }

 private:
  void do_apply(const mbd::World& w, double t, mbd::ForceAccumulator& acc) override {
    force_ = speed_ = area_ = 0.0;
    if (!field_) return;
    mbd::Vec3 c = w.point_position(b_, g_.centre);
    const mbd::Mat3 R = w.body_rotation(b_);
    double fraction = 1.0;
    if (sea_) {  // only the part above the still-water level
      const double h = half_height(g_, R);
      const double top = c.z() + h, bottom = std::max(c.z() - h, level_);
      if (top <= level_) return;
      if (h > 0.0) {
        fraction = std::min(1.0, (top - bottom) / (2.0 * h));
        c.z() = 0.5 * (top + bottom);
      }
    }
    const auto wv = field_->velocity({c.x(), c.y(), c.z()}, t);
    const mbd::Vec3 rel = mbd::Vec3(wv[0], wv[1], wv[2]) - w.point_velocity(b_, g_.centre);
    const double U = rel.norm();
    if (U <= 0.0) return;
    area_ = fraction * projected_area(g_, R.transpose() * (rel / U));
    const mbd::Vec3 F = 0.5 * rho_ * g_.Cs * area_ * U * rel;
    acc.add_force_at_world_point(b_, F, c);
    force_ = F.norm();
    speed_ = U;
  }

  mbd::BodyRef b_;
  std::shared_ptr<const WindField> field_;
  Windage g_;
  double rho_;
  bool sea_;
  double level_;
  double force_ = 0, speed_ = 0, area_ = 0;
};

class WindModule final : public ForceModuleKind {
 public:
  WindModule() {
    m_.name = "wind";
    m_.target = TargetKind::body;
    m_.description = "wind drag ½ ρ Cs A |U| U on a body's projected area, NPD/ISO 19901-1 profile and gust";
    m_.settings = {
        quantity("speed", d::velocity).min(0.0)
            .describe("U0, 1-hour mean at 10 m (only when the scenario's air block has no wind)"),
        quantity("heading", d::angle).default_value(0.0).describe("direction the wind blows towards, from +x to +y"),
        symbol("profile", {"npd", "power_law"}).describe("mean profile with height (default npd)"),
        quantity("exponent", d::none).default_value(0.11).min(0.0).max(0.99).describe("power-law α"),
        quantity("averaging_time", d::time).default_value(3600.0).min(1e-3).max(3600.0)
            .describe("averaging time of the steady wind (NPD gust reduction below 1 h)"),
        symbol("gust", {"none", "npd"}).describe("dynamic wind from the NPD (Frøya) spectrum (default none)"),
        quantity("seed", d::none).default_value(1.0).min(0.0).describe("seed of the gust's phases"),
        quantity("components", d::none).default_value(200.0).min(1.0).max(100000.0).describe("gust harmonics"),
        quantity("coefficient", d::none).min(0.0)
            .describe("shape coefficient Cs (default box 1.0, cylinder 0.5, sphere 0.4, area 1.0)"),
        vector3("size", d::length).describe("full extents of a box for the windage, replacing the model's shape"),
        quantity("area", d::length.pow(2)).min(0.0).describe("fixed windage area (m²), replacing the shape"),
        reference("centre").describe("centre of the windage, a point of the body Body.point (default the shape's centre)"),
    };
    m_.observables = {
        observable("wind_force", d::force, "magnitude of the wind force"),
        observable("relative_speed", d::velocity, "wind speed relative to the body at the centre of pressure"),
        observable("projected_area", d::length.pow(2), "area normal to the relative wind (above the water)"),
    };
  }
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World& w, const std::string& instance, const Target& t,
                                            const Settings& s, const Environment& env) const override {
    const std::string who = "wind '" + instance + "'";
    check_settings(who, m_.settings, s);
    const mbd::BodyRef b = require_body(t, who);

    Windage g;
    double cs_default = 1.0;
    const mbd::Shape& shape = w.model(b.multibody).shape(b.body);
    if (s.has("area")) {
      g.kind = Windage::Kind::area;
      g.area = s.number("area");
    } else if (s.has("size")) {
      g.kind = Windage::Kind::box;
      g.size = to_vec(s.get("size").vector);
    } else if (shape.kind != mbd::Shape::Kind::none && shape.size.x() > 0.0) {
      g.size = shape.size;
      g.centre = shape.centre;  // the body's shape, where it sits (`centre` below moves it)
      switch (shape.kind) {
        case mbd::Shape::Kind::box: g.kind = Windage::Kind::box; break;
        case mbd::Shape::Kind::cylinder: g.kind = Windage::Kind::cylinder; cs_default = 0.5; break;
        case mbd::Shape::Kind::sphere: g.kind = Windage::Kind::sphere; cs_default = 0.4; break;
        case mbd::Shape::Kind::none: break;
      }
    } else {
      throw SettingError(who + ": body '" + t.name +
                         "' has no shape size in the model; give 'size' = [a, b, c] m (a box) or 'area'");
    }
    if (s.has("size") && s.has("area")) throw SettingError(who + ": give 'size' or 'area', not both");
    g.Cs = s.has("coefficient") ? s.number("coefficient") : cs_default;
    if (s.has("centre")) {
      const PointRef& p = s.get("centre").point;
      if (p.body.multibody != b.multibody || p.body.body != b.body)
        throw SettingError(who + ": 'centre' must be a point of the target body '" + t.name + "'");
      g.centre = to_vec(p.position);
    }

    std::shared_ptr<const WindField> field = env.air.wind;
    const char* own[] = {"speed", "heading", "profile", "exponent", "averaging_time", "gust", "seed", "components"};
    if (field) {
      for (const char* k : own)
        if (s.has(k))
          throw SettingError(who + ": the scenario's air block already sets the wind; remove '" + k +
                             "' here (or the wind there)");
    } else {
      if (!s.has("speed")) throw SettingError(who + ": give the wind 'speed' (or a wind in the scenario's air block)");
      env::WindSpec spec;
      spec.speed = s.number("speed");
      spec.heading = number_or_default(m_.settings, s, "heading");
      spec.profile = s.has("profile") && s.get("profile").text == "power_law" ? env::WindSpec::Profile::power_law
                                                                               : env::WindSpec::Profile::npd;
      spec.exponent = number_or_default(m_.settings, s, "exponent");
      spec.averaging_time = number_or_default(m_.settings, s, "averaging_time");
      spec.gust = s.has("gust") && s.get("gust").text == "npd";
      spec.seed = static_cast<std::uint64_t>(number_or_default(m_.settings, s, "seed"));
      spec.components = static_cast<int>(number_or_default(m_.settings, s, "components"));
      try {
        field = env::make_wind_field(spec, env.sea.present ? env.sea.level : 0.0);
      } catch (const std::invalid_argument& e) {
        throw SettingError(who + ": " + e.what());
      }
    }
    return std::make_unique<Wind>(instance, b, std::move(field), g, env.air.density, env.sea.present,
                                  env.sea.level);
  }

 private:
  ForceModuleManifest m_;
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_wind_module() { return std::make_unique<WindModule>(); }

}  // namespace scn::plugins
