// Force module `contact`: penalty contact of body points against a plane — the ground
// (z = height, normal +z) or the top of a support body (its user z axis; the top face of its
// box shape, plus height) — with regularised Coulomb friction.
//
// For each contact point p with depth δ = (o − p)·n > 0 and relative velocity v_rel:
//   F_n = max(0, k·δ − c·(v_rel·n))                       (N, along n)
//   F_t = −μ·F_n·v_t / max(|v_t|, v_slip)                 (v_t tangential part of v_rel)
// applied at p on the body, and the opposite on the support body.
// Points: the setting `contact_point` (one Body.point), else the 8 corners of the body's box shape.
// At rest a single point sinks m·g/k.
#include <vector>

#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "modules.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
namespace d = plugin::dim;

class Contact final : public mbd::ForceElement, public ObservableSource {
 public:
  struct Params {
    double k = 0, c = 0, mu = 0, v_slip = 0.01, height = 0;
  };
  Contact(std::string name, mbd::BodyRef body, std::vector<mbd::Vec3> points, mbd::BodyRef support, double top,
          const Params& p)
      : ForceElement(std::move(name)), body_(body), points_(std::move(points)), support_(support), top_(top), p_(p) {}
  /// Σ F_n of the last evaluation (N).
  double normal_force() const { return fn_total_; }
  std::optional<double> observable(std::string_view name) const override {
    if (name == "contact_force") return fn_total_;
    return std::nullopt;
  }

 private:
  void do_apply(const mbd::World& w, double, mbd::ForceAccumulator& acc) override {
    fn_total_ = 0.0;
    const mbd::Mat3 R = w.body_rotation(support_);
    const mbd::Vec3 n = support_.is_ground() ? mbd::Vec3::UnitZ() : mbd::Vec3(R.col(2));
    // A point of the plane: the support's top face (the ground's z = height).
    const mbd::Vec3 origin = w.point_position(support_, mbd::Vec3(0.0, 0.0, top_ + p_.height));
    for (const mbd::Vec3& pu : points_) {
      const mbd::Vec3 p = w.point_position(body_, pu);
      const double depth = (origin - p).dot(n);
      if (depth <= 0.0) continue;
      mbd::Vec3 v_rel = w.point_velocity(body_, pu);
      if (!support_.is_ground()) {
        const mbd::Vec3 ps = R.transpose() * (p - w.body_position(support_));  // in the support's user frame
        v_rel -= w.point_velocity(support_, ps);
      }
      const double vn = v_rel.dot(n);
      const double fn = std::max(0.0, p_.k * depth - p_.c * vn);
      if (fn == 0.0) continue;
      const mbd::Vec3 vt = v_rel - vn * n;
      const mbd::Vec3 ft = -p_.mu * fn * vt / std::max(vt.norm(), p_.v_slip);
      const mbd::Vec3 F = fn * n + ft;
      acc.add_force_at_body_point(body_, F, pu);
      if (!support_.is_ground()) acc.add_force_at_world_point(support_, -F, p);
      fn_total_ += fn;
    }
  }
  double do_potential_energy(const mbd::World&, double) const override { return 0.0; }
  mbd::BodyRef body_;
  std::vector<mbd::Vec3> points_;
  mbd::BodyRef support_;
  double top_;
  Params p_;
  double fn_total_ = 0.0;
};

class ContactModule final : public ForceModuleKind {
 public:
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World& w, const std::string& instance, const Target& t,
                                            const Settings& s,
                                            const Environment&) const override {
    const std::string who = "contact '" + instance + "'";
    check_settings(who, m_.settings, s);
    const mbd::BodyRef b = require_body(t, who);
    std::vector<mbd::Vec3> points;
    if (s.has("contact_point")) {
      points.push_back(to_vec(s.get("contact_point").point.position));
    } else {
      const mbd::Shape& shape = w.model(b.multibody).shape(b.body);
      if (shape.kind != mbd::Shape::Kind::box)
        throw SettingError(who + ": body '" + t.name + "' has no box shape; give 'contact_point = Body.point'");
      const mbd::Vec3 h = 0.5 * shape.size;
      for (int i = 0; i < 8; ++i)
        points.emplace_back(shape.centre + mbd::Vec3((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z()));
    }
    const Settings::Value& with = s.get("with");
    mbd::BodyRef support = with.body;
    double top = 0.0;
    if (!support.is_ground()) {
      const mbd::Shape& shape = w.model(support.multibody).shape(support.body);
      if (shape.kind == mbd::Shape::Kind::box) top = shape.centre.z() + 0.5 * shape.size.z();
    }
    Contact::Params p;
    p.k = s.number("stiffness");
    p.c = number_or_default(m_.settings, s, "damping");
    p.mu = number_or_default(m_.settings, s, "friction");
    p.v_slip = number_or_default(m_.settings, s, "slip_velocity");
    p.height = number_or_default(m_.settings, s, "height");
    return std::make_unique<Contact>(instance, b, std::move(points), support, top, p);
  }

 private:
  ForceModuleManifest m_ = contact_module_manifest();
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_contact_module() { return std::make_unique<ContactModule>(); }

}  // namespace scn::plugins
