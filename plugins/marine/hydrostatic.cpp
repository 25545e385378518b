// Force module `hydrostatic`: buoyancy of a body's hull.
//   mode = exact   the pressure ρ g (η − z) integrated over the instantaneous wetted hull
//                  (hull.hpp), η the still-water level (surface = calm) or the incident wave
//                  elevation at each hull vertex (surface = incident);
//   mode = linear  the restoring matrix about a reference draft (hydrostatic.hpp), from the
//                  hull or given (c33, c44, c55).
// Hulls: box or cylinder (size, centre in the body's user frame), a closed STL/OBJ mesh, or
// the body's shape (box, cylinder, sphere; the default without `size`).
// Speed: calm, CalmHull (hull.hpp) adds closed-form node integrals and clips only the
// triangles the waterline cuts; in waves the elevation is evaluated in one batch per
// evaluation, only at the vertices that can be wet.
#include "hydrostatic.hpp"

#include <algorithm>
#include <cmath>

#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "modules.hpp"

namespace scn::plugins {
namespace marine {

Restoring restoring(const Hull& hull, double draft, double rho, double g) {
  Restoring r;
  r.o_height = hull.keel() + draft;
  // Upright, the body origin o_height below the level z = 0.
  std::vector<Vec3> world;
  place(hull, Mat3::Identity(), Vec3(0, 0, -r.o_height), world);
  const std::vector<double> eta(world.size(), 0.0);
  const Wetted w = integrate(hull, world, eta, 1.0, Vec3::Zero());
  const double rg = rho * g;
  r.volume = w.volume;
  r.centre = w.centre;
  r.waterplane_area = w.area;
  r.c33 = rg * w.area;
  r.c34 = rg * w.sy;
  r.c35 = -rg * w.sx;
  r.c44 = rg * (w.syy + w.volume * w.centre.z());
  r.c55 = rg * (w.sxx + w.volume * w.centre.z());
  r.c45 = -rg * w.sxy;
  return r;
}

}  // namespace marine

namespace {

using namespace plugin;
namespace d = plugin::dim;
using marine::Hull;
using marine::Restoring;

class Hydrostatic final : public mbd::ForceElement, public ObservableSource {
 public:
  Hydrostatic(std::string name, mbd::BodyRef b, Hull hull, const Sea& sea, double g, bool incident, bool linear,
              Restoring lin)
      : ForceElement(std::move(name)), b_(b), hull_(std::move(hull)), level_(sea.level), rho_g_(sea.density * g),
        waves_(incident ? sea.waves : nullptr), linear_(linear), lin_(lin), calm_(hull_) {
    const std::size_t n = hull_.vertices.size();
    world_.reserve(n);
    eta_.assign(n, level_);
    xs_.resize(n), ys_.resize(n), es_.resize(n), index_.resize(n);
    if (waves_) {
      for (const auto& c : waves_->components()) crest_ += std::abs(c.amplitude);
      if (waves_->components().empty()) crest_ = std::numeric_limits<double>::infinity();
    }
    for (const auto& t : hull_.triangles)
      for (int k = 0; k < 3; ++k) edge_ = std::max(edge_, (hull_.vertices[t[k]] - hull_.vertices[t[(k + 1) % 3]]).norm());
  }
  std::optional<double> observable(std::string_view name) const override {
    if (name == "displaced_volume") return volume_;
    if (name == "buoyancy") return buoyancy_;
    if (name == "draft") {
      // Calm: from the lowest vertex at the last evaluation's pose, found when asked.
      if (calm_pose_) return std::max(0.0, level_ - calm_.lowest(R_, p_));
      return draft_;
    }
    return std::nullopt;
  }

 private:
  void do_apply(const mbd::World& w, double t, mbd::ForceAccumulator& acc) override {
    const mbd::Mat3 R = w.body_rotation(b_);
    const mbd::Vec3 p = w.body_position(b_);
    if (linear_) return apply_linear(R, p, acc);
    if (!waves_) {  // calm: the hierarchy's closed forms, only the waterline's triangles clipped
      const marine::CalmHull::Result r = calm_.integrate(R, p, level_, rho_g_);
      R_ = R;
      p_ = p;
      calm_pose_ = true;
      return apply(r.volume, r.force, r.moment, p, acc);
    }
    marine::place(hull_, R, p, world_);
    // The surface at the vertices that can be wet: η ≤ Σ|a_i| (crest_), so a vertex more than
    // crest_ + the longest edge above the level belongs to dry triangles only.
    const double dry = level_ + crest_ + edge_;
    double zmin = std::numeric_limits<double>::infinity();
    std::size_t m = 0;
    for (std::size_t i = 0; i < world_.size(); ++i) {
      const mbd::Vec3& v = world_[i];
      zmin = std::min(zmin, v.z());
      eta_[i] = level_ + crest_;
      if (v.z() > dry) continue;
      xs_[m] = v.x(), ys_[m] = v.y(), index_[m] = i;
      ++m;
    }
    waves_->elevations(xs_.data(), ys_.data(), m, t, es_.data());
    for (std::size_t j = 0; j < m; ++j) eta_[index_[j]] = level_ + es_[j];
    draft_ = std::max(0.0, level_ - zmin);
    const marine::Wetted wet = marine::integrate(hull_, world_, eta_, rho_g_, p);
    apply(wet.volume, wet.force, wet.moment, p, acc);
  }

  void apply(double volume, const mbd::Vec3& force, const mbd::Vec3& moment, const mbd::Vec3& p,
             mbd::ForceAccumulator& acc) {
    volume_ = volume;
    buoyancy_ = force.z();
    if (volume == 0.0 && force.isZero()) return;
    acc.add_force_at_world_point(b_, force, p);
    acc.add_world_torque(b_, moment);
  }

  void apply_linear(const mbd::Mat3& R, const mbd::Vec3& p, mbd::ForceAccumulator& acc) {
    const mbd::Vec3 O = R * mbd::Vec3(0, 0, lin_.o_height) + p;
    const mbd::Vec3 e = mbd::euler_zyx(R);  // roll, pitch, yaw
    const double zeta = O.z() - level_, phi = e.x(), theta = e.y(), psi = e.z();
    const double V = lin_.volume;
    const double Fz = rho_g_ * V - lin_.c33 * zeta - lin_.c34 * phi - lin_.c35 * theta;
    const double Mx = rho_g_ * V * lin_.centre.y() - lin_.c34 * zeta - lin_.c44 * phi - lin_.c45 * theta;
    const double My = -rho_g_ * V * lin_.centre.x() - lin_.c35 * zeta - lin_.c45 * phi - lin_.c55 * theta;
    const double c = std::cos(psi), s = std::sin(psi);  // heading axes → world
    acc.add_force_at_world_point(b_, mbd::Vec3(0, 0, Fz), O);
    acc.add_world_torque(b_, mbd::Vec3(c * Mx - s * My, s * Mx + c * My, 0.0));
    volume_ = std::max(0.0, Fz / rho_g_);
    buoyancy_ = Fz;
    draft_ = level_ - O.z() + (lin_.o_height - hull_.keel());
  }

  mbd::BodyRef b_;
  Hull hull_;
  double level_, rho_g_;
  std::shared_ptr<const WaveField> waves_;
  bool linear_;
  Restoring lin_;
  marine::CalmHull calm_;
  double crest_ = 0, edge_ = 0;  // Σ|a_i| of the waves; the hull's longest edge (m)
  std::vector<mbd::Vec3> world_;
  std::vector<double> eta_, xs_, ys_, es_;  // per vertex; gathered (x, y, η) of the vertices that can be wet
  std::vector<std::size_t> index_;
  double volume_ = 0, buoyancy_ = 0, draft_ = 0;
  bool calm_pose_ = false;  // the last evaluation was calm: the draft comes from R_, p_
  mbd::Mat3 R_ = mbd::Mat3::Identity();
  mbd::Vec3 p_ = mbd::Vec3::Zero();
};

class HydrostaticModule final : public ForceModuleKind {
 public:
  HydrostaticModule() {
    m_.name = "hydrostatic";
    m_.target = TargetKind::body;
    m_.description = "buoyancy of a hull: exact wetted volume under the calm or incident surface, or linear restoring";
    m_.settings = {
        symbol("mode", {"exact", "linear"}).describe("exact: clipped hull; linear: restoring matrix about `draft`"),
        symbol("surface", {"calm", "incident"}).describe("clip by the still-water level or the incident waves"),
        symbol("hull", {"box", "cylinder", "mesh", "shape"})
            .describe("hull shape; mesh reads `file`; shape: the body's box, cylinder or sphere (default without size)"),
        vector3("size", d::length).describe("box: (L, B, D); cylinder: (diameter, diameter, height), vertical axis"),
        vector3("centre", d::length).describe("centre of the box or cylinder in the body's user frame"),
        symbol("file", {}).describe("closed STL or OBJ hull in the body's user frame (hull = mesh)"),
        quantity("scale", d::none).default_value(1.0).min(0.0).describe("mesh coordinates times scale = metres"),
        quantity("panel", d::length).default_value(0.0).min(0.0)
            .describe("longest panel edge of box/cylinder faces (0: 2 m for surface = incident, else whole faces)"),
        quantity("segments", d::none).default_value(96).min(3).max(4096)
            .describe("sides of the cylinder's polygon; meridians of a sphere shape (default 48, half as many parallels)"),
        quantity("draft", d::length).min(0.0).describe("linear: reference draft above the keel (required)"),
        quantity("c33", d::stiffness).min(0.0).describe("linear: heave stiffness, instead of the hull's ρ g A_wp"),
        quantity("c44", d::torque / d::angle).describe("linear: roll stiffness, instead of the hull's"),
        quantity("c55", d::torque / d::angle).describe("linear: pitch stiffness, instead of the hull's"),
    };
    m_.observables = {
        observable("displaced_volume", d::length.pow(3), "wetted volume of the hull (m³)"),
        observable("buoyancy", d::force, "vertical hydrostatic force (N)"),
        observable("draft", d::length, "depth of the hull's lowest point below the still-water level (m)"),
    };
  }
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World& w, const std::string& instance, const Target& t,
                                            const Settings& s, const Environment& env) const override {
    const std::string who = "hydrostatic '" + instance + "'";
    check_settings(who, m_.settings, s);
    const mbd::BodyRef b = require_body(t, who);
    if (!env.sea.present)
      throw SettingError(who + " needs a sea: declare 'sea { density = 1025 kg/m^3 ... }' in the scenario");
    auto text = [&](const char* k, const char* def) { return s.has(k) ? s.get(k).text : std::string(def); };
    auto n = [&](const char* k) { return number_or_default(m_.settings, s, k); };
    const bool linear = text("mode", "exact") == "linear";
    const bool incident = text("surface", "calm") == "incident";
    if (incident && linear) throw SettingError(who + ": surface = incident needs mode = exact");
    const mbd::Shape& shape = w.model(b.multibody).shape(b.body);
    const bool has_shape = shape.kind != mbd::Shape::Kind::none && shape.size.x() > 0.0;
    // Without `hull`: a box of `size` when given (as before), else the body's shape.
    const std::string kind = text("hull", s.has("size") || !has_shape ? "box" : "shape");
    // A given box or cylinder is centred on the body origin plus `centre`; the body's own shape
    // on its shape_centre plus `centre`.
    const mbd::Vec3 offset = s.has("centre") ? to_vec(s.get("centre").vector) : mbd::Vec3::Zero();
    const mbd::Vec3 centre = kind == "shape" ? mbd::Vec3(shape.centre + offset) : offset;
    const double panel = n("panel") > 0 ? n("panel") : (incident ? 2.0 : 0.0);
    const int segments = static_cast<int>(n("segments"));
    Hull hull;
    if (kind == "shape") {
      if (!has_shape)
        throw SettingError(who + ": hull = shape but body '" + t.name +
                           "' has no shape; give it one (shape = box(L, B, D) | cylinder(r, l) | sphere(r)) or set "
                           "hull = box | cylinder | mesh with size or file");
      if (s.has("size") || s.has("file"))
        throw SettingError(who + ": hull = shape takes the body's shape; remove size/file, or set hull = box | "
                           "cylinder | mesh");
      switch (shape.kind) {
        case mbd::Shape::Kind::box: hull = marine::box_hull(shape.size, centre, panel); break;
        case mbd::Shape::Kind::cylinder:
          hull = marine::cylinder_hull(shape.size.x(), shape.size.y(), centre, segments, panel);
          break;
        case mbd::Shape::Kind::sphere:
          hull = marine::sphere_hull(shape.size.x(), centre, s.has("segments") ? segments : 48);
          break;
        case mbd::Shape::Kind::none: break;
      }
    } else if (kind == "mesh") {
      if (!s.has("file")) throw SettingError(who + ": hull = mesh needs file = \"hull.stl\" (STL or OBJ)");
      try {
        hull = marine::read_hull(s.get("file").text, n("scale"));
      } catch (const std::exception& e) {
        throw SettingError(who + ": " + e.what());
      }
    } else {
      if (!s.has("size")) throw SettingError(who + ": hull = " + kind + " needs size = [L, B, D] m");
      const mbd::Vec3 size = to_vec(s.get("size").vector);
      if (!(size.minCoeff() > 0)) throw SettingError(who + ": every size must be > 0");
      if (kind == "box") {
        hull = marine::box_hull(size, centre, panel);
      } else {
        if (std::abs(size.x() - size.y()) > 1e-9 * size.x())
          throw SettingError(who + ": a cylinder's size is (diameter, diameter, height); got two different diameters");
        hull = marine::cylinder_hull(size.x() / 2, size.z(), centre, segments, panel);
      }
    }
    Restoring lin;
    if (linear) {
      if (!s.has("draft")) throw SettingError(who + ": mode = linear needs draft = <reference draft above the keel>");
      lin = marine::restoring(hull, n("draft"), env.sea.density, env.gravity);
      if (s.has("c33")) lin.c33 = n("c33");
      if (s.has("c44")) lin.c44 = n("c44");
      if (s.has("c55")) lin.c55 = n("c55");
    }
    return std::make_unique<Hydrostatic>(instance, b, std::move(hull), env.sea, env.gravity, incident, linear, lin);
  }

 private:
  ForceModuleManifest m_;
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_hydrostatic_module() { return std::make_unique<HydrostaticModule>(); }

}  // namespace scn::plugins
