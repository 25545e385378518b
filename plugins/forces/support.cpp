// Force module `support`: a body's box (or the end discs of its cylinder) resting on a plane
// — the ground (z = 0, normal +z), or the top face of a support body's box (its user z axis),
// fixed or moving — with the contact pressure and Coulomb friction integrated over a grid.
//
// Plane: origin O = pad_centre + (0, 0, top + height) in the support's frame, axes e1, e2
// (its x, y) and normal n (its z). The body's contacting face is the one whose outward
// normal points most against n. Each grid point i carries the area A_i of its cell; with the
// face point p_i at depth δ_i = (O − p_i)·n > 0 and the relative velocity v_i of p_i against
// the support (v_n = v_i·n, v_t = v_i − v_n n):
//   F_n,i = A_i·max(0, k″·δ_i − c″·v_n)                       (N, along n)
//   F_t,i = −μ·F_n,i·v_t / max(|v_t|, v_s)                   (N, regularised Coulomb)
// F_n,i n + F_t,i acts on the body at p_i, the opposite on a support body. k″ (N/m³) and
// c″ (N·s/m³) are per unit area, so the load of a uniformly pressed face does not depend on
// the grid. The grid lies over the pad (pad_length × pad_width about pad_centre, plane axes)
// when one is given — then p_i is where the plane's normal through the grid point meets the
// face, and points outside the face carry nothing — else over the whole face (body axes).
// The midpoint rule on the grid gives the exact resultant and moment of a linear pressure.
// Regularisation: a tangential load F_t < μ·F_n creeps at v_s·F_t/(μ·F_n) instead of sticking.
// A point deeper than the body's thickness across the face is not in contact (the body lies
// wholly beyond the plane there). Observables: `load` = Σ F_n,i (N), `in_contact` and
// `on_support` = 1 while load > 0.
// V = Σ ½·A_i·k″·δ_i² (J).
// Cost: a body wholly beyond the plane's reach (its deepest point, from its box or cylinder
// about its origin, not below the plane) costs O(1); in contact, the point velocities come
// from the body's motion (v_i = v_o + ω × (p_i − o)) and the point forces are summed into one
// wrench per body, so a point costs a few vector operations.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <scn/plugin/check.hpp>
#include <scn/plugin/spec.hpp>

#include "../common/body_util.hpp"
#include "modules.hpp"
#include "scn/plugins/shipped_manifests.hpp"

namespace scn::plugins {
namespace {

using namespace plugin;
using mbd::Vec3;

struct GridPoint {
  Vec3 p;       // face mode: on the face, body user frame; pad mode: (x, y, 0) in plane axes
  double area;  // m²
};

// One face of the contacting shape: outward normal axis ±e_axis at |coordinate| = half.
struct Face {
  int axis = 2;
  double sign = -1;
  double half = 0;
  int u1 = 0, u2 = 1;  // the face's in-plane axes
  std::vector<GridPoint> grid;  // face mode only
};

struct Shape {
  bool disc = false;   // cylinder: faces ±z are discs of `radius`
  Vec3 centre = Vec3::Zero();  // in the body's frame (its shape_centre); faces and grids are about it
  Vec3 half = Vec3::Zero();
  double radius = 0;
  std::vector<Face> faces;
  [[nodiscard]] bool inside(const Face& f, const Vec3& pb) const {
    if (disc) return pb[f.u1] * pb[f.u1] + pb[f.u2] * pb[f.u2] <= radius * radius * (1 + 1e-12);
    return std::abs(pb[f.u1]) <= half[f.u1] * (1 + 1e-12) && std::abs(pb[f.u2]) <= half[f.u2] * (1 + 1e-12);
  }
};

class Support final : public mbd::ForceElement, public ObservableSource {
 public:
  struct Params {
    double k = 0, c = 0, mu = 0, v_slip = 0.02;
    Vec3 origin = Vec3::Zero();  // plane origin in the support's frame (world for the ground)
    bool pad = false;
    std::vector<GridPoint> pad_grid;
  };
  Support(std::string name, mbd::BodyRef body, Shape shape, mbd::BodyRef support, Params p)
      : ForceElement(std::move(name)), body_(body), shape_(std::move(shape)), support_(support), p_(std::move(p)) {}

  std::optional<double> observable(std::string_view name) const override {
    if (name == "load") return load_;
    if (name == "in_contact" || name == "on_support") return load_ > 0.0 ? 1.0 : 0.0;
    return std::nullopt;
  }

 private:
  struct Frame {
    Vec3 O, e1, e2, n;
  };
  Frame plane(const mbd::World& w) const {
    Frame f;
    if (support_.is_ground()) {
      f.O = p_.origin;
      f.e1 = Vec3::UnitX();
      f.e2 = Vec3::UnitY();
      f.n = Vec3::UnitZ();
    } else {
      const mbd::Mat3 R = w.body_rotation(support_);
      f.O = w.point_position(support_, p_.origin);
      f.e1 = R.col(0);
      f.e2 = R.col(1);
      f.n = R.col(2);
    }
    return f;
  }
  // The face whose outward normal points most against n (n_b: n in body axes).
  const Face& face(const Vec3& n_b) const {
    const Face* best = &shape_.faces.front();
    double worst = 2.0;
    for (const Face& f : shape_.faces) {
      const double d = f.sign * n_b[f.axis];
      if (d < worst) worst = d, best = &f;
    }
    return *best;
  }

  // A rigid body's motion: the velocity of its user-frame origin o and its angular velocity,
  // from the velocities of o and of the tips of its axes, ω = ½ Σ_k a_k × (v(o + a_k) − v(o)).
  struct Motion {
    Vec3 o = Vec3::Zero(), v = Vec3::Zero(), omega = Vec3::Zero();
    [[nodiscard]] Vec3 at(const Vec3& p) const { return v + omega.cross(p - o); }
  };
  static Motion motion(const mbd::World& w, mbd::BodyRef b, const mbd::Mat3& R) {
    Motion m;
    m.o = w.body_position(b);
    m.v = w.point_velocity(b, Vec3::Zero());
    for (int k = 0; k < 3; ++k) m.omega += R.col(k).cross(w.point_velocity(b, Vec3::Unit(k)) - m.v);
    m.omega *= 0.5;
    return m;
  }

  // The wrench of the point forces summed so far, about each body's origin (world axes).
  struct Wrench {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  };

  // Adds the force of one face point (world position p) at depth δ, area A.
  void contact(const Frame& f, const Vec3& p, double depth, double area, const Motion& body, const Motion* support,
               Wrench& on_body, Wrench& on_support) {
    Vec3 v = body.at(p);
    if (support != nullptr) v -= support->at(p);
    const double vn = v.dot(f.n);
    const double fn = area * std::max(0.0, p_.k * depth - p_.c * vn);
    if (fn == 0.0) return;
    const Vec3 vt = v - vn * f.n;
    const Vec3 F = fn * f.n - p_.mu * fn * vt / std::max(vt.norm(), p_.v_slip);
    on_body.force += F;
    on_body.torque += (p - body.o).cross(F);
    if (support != nullptr) {
      on_support.force -= F;
      on_support.torque -= (p - support->o).cross(F);
    }
    load_ += fn;
    energy_ += 0.5 * area * p_.k * depth * depth;
  }

  // The largest depth any point of the body's shape can have below the plane.
  [[nodiscard]] double deepest(const Frame& f, const mbd::Mat3& Rb, const Vec3& oc) const {
    const Vec3 n_b = Rb.transpose() * f.n;
    double reach = 0.0;
    if (shape_.disc) {
      reach = shape_.radius * std::hypot(n_b.x(), n_b.y()) + shape_.half.z() * std::abs(n_b.z());
    } else {
      for (int k = 0; k < 3; ++k) reach += shape_.half[k] * std::abs(n_b[k]);
    }
    return (f.O - oc).dot(f.n) + reach;
  }

  void do_apply(const mbd::World& w, double, mbd::ForceAccumulator& acc) override {
    load_ = 0.0;
    energy_ = 0.0;
    const Frame f = plane(w);
    const mbd::Mat3 Rb = w.body_rotation(body_);
    const Vec3 ob = w.body_position(body_);
    const Vec3 oc = ob + Rb * shape_.centre;  // the shape's centre
    if (deepest(f, Rb, oc) <= 0.0) return;  // no point of the body reaches the plane
    const Vec3 n_b = Rb.transpose() * f.n;
    const Face& fc = face(n_b);
    const Motion body = motion(w, body_, Rb);
    Motion support_motion;
    const Motion* support = nullptr;
    if (!support_.is_ground()) {
      support_motion = motion(w, support_, w.body_rotation(support_));
      support = &support_motion;
    }
    Wrench on_body, on_support;
    if (!p_.pad) {
      for (const GridPoint& g : fc.grid) {
        const Vec3 p = oc + Rb * g.p;
        const double depth = (f.O - p).dot(f.n);
        if (depth > 0.0 && depth < 2 * fc.half) contact(f, p, depth, g.area, body, support, on_body, on_support);
      }
    } else {
      apply_pad(f, Rb, oc, n_b, fc, body, support, on_body, on_support);
    }
    if (load_ == 0.0) return;
    acc.add_force_at_world_point(body_, on_body.force, ob);
    acc.add_world_torque(body_, on_body.torque);
    if (support != nullptr) {
      acc.add_force_at_world_point(support_, on_support.force, support->o);
      acc.add_world_torque(support_, on_support.torque);
    }
  }

  void apply_pad(const Frame& f, const mbd::Mat3& Rb, const Vec3& oc, const Vec3& n_b, const Face& fc, const Motion& body,
                 const Motion* support, Wrench& on_body, Wrench& on_support) {
    // Pad mode: the plane's normal through each pad point meets the face plane x·e = ±half.
    const double nd = fc.sign * n_b[fc.axis];  // < 0 for a face turned towards the plane
    if (nd > -1e-6) return;
    for (const GridPoint& g : p_.pad_grid) {
      const Vec3 s = f.O + g.p.x() * f.e1 + g.p.y() * f.e2;
      const Vec3 sb = Rb.transpose() * (s - oc);
      const double t = (fc.half - fc.sign * sb[fc.axis]) / nd;  // p = s + t·n
      if (t >= 0.0 || -t >= 2 * fc.half) continue;  // the face above the pad, or the whole body below it
      const Vec3 pb = sb + t * n_b;
      if (!shape_.inside(fc, pb)) continue;
      contact(f, s + t * f.n, -t, g.area, body, support, on_body, on_support);
    }
  }
  double do_potential_energy(const mbd::World&, double) const override { return energy_; }

  mbd::BodyRef body_;
  Shape shape_;
  mbd::BodyRef support_;
  Params p_;
  double load_ = 0.0, energy_ = 0.0;
};

// n cells over [−a, a]: the cell centres.
std::vector<double> centres(int n, double a) {
  std::vector<double> c;
  for (int i = 0; i < n; ++i) c.push_back(-a + (2 * i + 1) * a / n);
  return c;
}

int default_count(double size) { return std::clamp(static_cast<int>(std::ceil(size / 1.0 - 1e-9)), 3, 20); }

int count(const Settings& s, const char* name, double size, const std::string& who) {
  if (!s.has(name)) return default_count(size);
  const double v = s.number(name);
  if (v != std::floor(v)) throw SettingError(who + ": setting '" + name + "' must be a whole number of points");
  return static_cast<int>(v);
}

class SupportModule final : public ForceModuleKind {
 public:
  const ForceModuleManifest& manifest() const override { return m_; }
  std::unique_ptr<mbd::ForceElement> create(const mbd::World& w, const std::string& instance, const Target& t,
                                            const Settings& s, const Environment&) const override {
    const std::string who = "support '" + instance + "'";
    check_settings(who, m_.settings, s);
    const mbd::BodyRef b = require_body(t, who);
    const mbd::Shape& body_shape = w.model(b.multibody).shape(b.body);
    Shape shape;
    shape.centre = body_shape.centre;
    if (body_shape.kind == mbd::Shape::Kind::box) {
      shape.half = 0.5 * body_shape.size;
      for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
          Face f;
          f.axis = axis;
          f.sign = sign;
          f.half = shape.half[axis];
          f.u1 = axis == 0 ? 1 : 0;
          f.u2 = axis == 2 ? 1 : 2;
          shape.faces.push_back(f);
        }
    } else if (body_shape.kind == mbd::Shape::Kind::cylinder) {
      shape.disc = true;
      shape.radius = body_shape.size.x();
      shape.half = Vec3(shape.radius, shape.radius, 0.5 * body_shape.size.y());
      for (double sign : {-1.0, 1.0}) {
        Face f;
        f.sign = sign;
        f.half = shape.half.z();
        shape.faces.push_back(f);
      }
    } else {
      throw SettingError(who + ": body '" + t.name +
                         "' needs a box or cylinder shape (give it 'shape = box(…)'), or use the contact module");
    }
    if (shape.half.minCoeff() <= 0.0) throw SettingError(who + ": body '" + t.name + "' has a shape of zero size");

    Support::Params p;
    p.k = s.number("stiffness");
    p.c = number_or_default(m_.settings, s, "damping");
    p.mu = number_or_default(m_.settings, s, "friction");
    p.v_slip = number_or_default(m_.settings, s, "slip_velocity");
    const Vec3 pc = s.has("pad_centre") ? to_vec(s.get("pad_centre").vector) : Vec3::Zero();
    double top = 0.0;
    const mbd::BodyRef support = s.get("with").body;
    if (support.multibody == b.multibody && support.body == b.body) throw SettingError(who + ": 'with' names the supported body itself");
    if (!support.is_ground()) {
      const mbd::Shape& ss = w.model(support.multibody).shape(support.body);
      if (ss.kind == mbd::Shape::Kind::box) top = ss.centre.z() + 0.5 * ss.size.z();
      else if (ss.kind == mbd::Shape::Kind::cylinder) top = ss.centre.z() + 0.5 * ss.size.y();
    }
    p.origin = Vec3(pc.x(), pc.y(), pc.z() + top + number_or_default(m_.settings, s, "height"));

    const bool has_l = s.has("pad_length"), has_w = s.has("pad_width");
    if (has_l != has_w) throw SettingError(who + ": give both 'pad_length' and 'pad_width', or neither (the whole face)");
    if (has_l) {
      const double L = s.number("pad_length"), W = s.number("pad_width");
      if (L <= 0.0 || W <= 0.0) throw SettingError(who + ": the pad needs a positive 'pad_length' and 'pad_width'");
      p.pad = true;
      const int nx = count(s, "points_x", L, who), ny = count(s, "points_y", W, who);
      const double A = L * W / (nx * ny);
      for (double x : centres(nx, 0.5 * L))
        for (double y : centres(ny, 0.5 * W)) p.pad_grid.push_back({Vec3(x, y, 0.0), A});
    } else {
      for (Face& f : shape.faces) {
        const double a1 = shape.half[f.u1], a2 = shape.half[f.u2];
        const int n1 = count(s, "points_x", 2 * a1, who), n2 = count(s, "points_y", 2 * a2, who);
        const double A = 4 * a1 * a2 / (n1 * n2);
        for (double x : centres(n1, a1))
          for (double y : centres(n2, a2)) {
            Vec3 q = Vec3::Zero();
            q[f.axis] = f.sign * f.half;
            q[f.u1] = x;
            q[f.u2] = y;
            if (shape.disc && x * x + y * y > shape.radius * shape.radius) continue;
            f.grid.push_back({q, A});
          }
        if (f.grid.empty()) throw SettingError(who + ": the grid has no point on the disc; give more points");
        if (shape.disc) {  // the cells inside the disc carry its area π r² exactly
          const double scale = M_PI * shape.radius * shape.radius / (A * static_cast<double>(f.grid.size()));
          for (GridPoint& g : f.grid) g.area *= scale;
        }
      }
    }
    return std::make_unique<Support>(instance, b, std::move(shape), support, std::move(p));
  }

 private:
  ForceModuleManifest m_ = support_module_manifest();
};

}  // namespace

std::unique_ptr<plugin::ForceModuleKind> make_support_module() { return std::make_unique<SupportModule>(); }

}  // namespace scn::plugins
