// dsl::Document → RunSpec. Every use of a `dsl::` type in the runtime is in this file.
#include "scn/runtime/compile.hpp"

#include <algorithm>
#include <functional>
#include <map>

namespace scn::runtime {

namespace {

using dsl::Expr;

mbd::Vec3 vec(const dsl::Vec3& v) { return {v[0], v[1], v[2]}; }
mbd::Mat3 rotation(const dsl::Vec3& rpy) { return mbd::rotation_from_euler_zyx(vec(rpy)); }

/// The multibody model's shape layout: box full extents; cylinder (radius, length); sphere (radius).
mbd::Shape shape_of(const dsl::Body& b) {
  const dsl::Shape& s = b.shape.kind != dsl::ShapeKind::none ? b.shape : b.display;
  mbd::Shape out;
  out.centre = vec(b.shape_centre);
  switch (s.kind) {
    case dsl::ShapeKind::none: break;
    case dsl::ShapeKind::box: out.kind = mbd::Shape::Kind::box; out.size = vec(s.size); break;
    case dsl::ShapeKind::cylinder:  // the language writes (radius, radius, length along z)
      out.kind = mbd::Shape::Kind::cylinder;
      out.size = mbd::Vec3(s.size[0], s.size[2], 0.0);
      break;
    case dsl::ShapeKind::sphere: out.kind = mbd::Shape::Kind::sphere; out.size = mbd::Vec3(s.size[0], 0.0, 0.0); break;
  }
  return out;
}

class Compiler {
 public:
  Compiler(const dsl::Document& doc, const dsl::SourceSet* sources, const dsl::ManifestRegistry& manifests)
      : doc_(doc), sources_(sources), manifests_(manifests) {}

  RunSpec run() {
    bodies_and_joints();
    wires();
    modules();
    integrator();
    initial_state();
    scenario();
    lift_plan();
    spec_.gravity = vec(doc_.model.gravity);
    spec_.sea = doc_.sea;
    spec_.air = doc_.air;
    spec_.environment_origin = where(doc_.sea_loc.valid() ? doc_.sea_loc : doc_.air_loc);
    return std::move(spec_);
  }

 private:
  Origin where(const dsl::SourceLoc& loc) const {
    if (sources_ == nullptr || !loc.valid()) return "";
    const auto [line, col] = sources_->line_col(loc);
    return sources_->file(loc.file).path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  }

  void bodies_and_joints();
  void wires();
  SettingsSpec settings(const std::vector<dsl::Setting>& list) const;
  void modules();
  void integrator();
  void initial_state();
  void scenario();
  void lift_plan();
  scenario::TriggerExpr trigger(const dsl::Trigger& t) const;
  scenario::Condition condition(const Expr& e);
  std::int32_t observable(const Expr& e);

  const dsl::Document& doc_;
  const dsl::SourceSet* sources_;
  const dsl::ManifestRegistry& manifests_;
  RunSpec spec_;
  std::map<std::string, std::int32_t> action_index_, guard_index_, observable_index_;
};

void Compiler::bodies_and_joints() {
  const dsl::Model& m = doc_.model;
  for (const dsl::Body& b : m.bodies)
    for (const dsl::Point& p : b.points) spec_.points[b.name].emplace_back(p.name, vec(p.position));
  std::map<std::string, mbd::Placement> fixed;
  for (const dsl::Body& b : m.bodies) {
    if (!b.fixed) continue;
    FixedBodySpec f;
    f.name = b.name;
    for (const dsl::BodyPose& bp : m.init.bodies) {
      if (bp.body == b.name) {
        f.placement.position = vec(bp.pose.position);
        f.placement.rotation = rotation(bp.pose.rpy);
      }
    }
    f.shape = shape_of(b);
    f.origin = where(b.loc);
    fixed[b.name] = f.placement;
    spec_.fixed_bodies.push_back(std::move(f));
  }
  // Trees: each declared multibody, then every movable body outside one as its own.
  std::vector<std::pair<const dsl::Multibody*, std::vector<std::string>>> groups;
  std::map<std::string, bool> grouped;
  for (const dsl::Multibody& mb : m.multibodies) {
    groups.emplace_back(&mb, mb.bodies);
    for (const auto& b : mb.bodies) grouped[b] = true;
  }
  for (const dsl::Body& b : m.bodies)
    if (!grouped[b.name] && !b.fixed) groups.emplace_back(nullptr, std::vector<std::string>{b.name});
  for (const auto& [src, names] : groups) {
    mbd::MultibodySpec spec;
    spec.name = src != nullptr ? src->name : names.front();
    for (const std::string& bn : names) {
      const dsl::Body* b = m.body(bn);
      if (b == nullptr || b->fixed) continue;
      mbd::BodySpec bs;
      bs.name = b->name;
      bs.mass = b->mass;
      bs.com = vec(b->com);
      const dsl::Inertia& I = b->inertia;
      bs.inertia << I.ixx, I.ixy, I.ixz, I.ixy, I.iyy, I.iyz, I.ixz, I.iyz, I.izz;
      bs.shape = shape_of(*b);
      spec.bodies.push_back(bs);
      const dsl::Joint* inboard = nullptr;
      for (const dsl::Joint& j : m.joints)
        if (j.child == b->name) inboard = &j;
      mbd::JointSpec js;
      js.child = b->name;
      if (inboard == nullptr) {  // a floating body
        js.name = b->name + "_free";
        js.type = mbd::JointType::free;
      } else {
        js.name = inboard->name;
        switch (inboard->kind) {
          case dsl::JointKind::revolute: js.type = mbd::JointType::revolute; break;
          case dsl::JointKind::prismatic: js.type = mbd::JointType::prismatic; break;
          case dsl::JointKind::fixed: js.type = mbd::JointType::fixed; break;
          case dsl::JointKind::spherical: js.type = mbd::JointType::spherical; break;
          case dsl::JointKind::free: js.type = mbd::JointType::free; break;
        }
        js.parent_frame.position = vec(inboard->parent_frame.position);
        js.parent_frame.rotation = rotation(inboard->parent_frame.rpy);
        const auto fp = fixed.find(inboard->parent);
        if (fp != fixed.end()) {  // a fixed parent is part of the ground: the frame in world axes
          js.parent_frame.position = fp->second.position + fp->second.rotation * js.parent_frame.position;
          js.parent_frame.rotation = fp->second.rotation * js.parent_frame.rotation;
        }
        js.parent = (fp != fixed.end() || inboard->parent == "world") ? "" : inboard->parent;
        js.child_frame.position = vec(inboard->child_frame.position);
        js.child_frame.rotation = rotation(inboard->child_frame.rpy);
        js.axis = vec(inboard->axis);
        if (inboard->lower) js.lower = *inboard->lower;
        if (inboard->upper) js.upper = *inboard->upper;
        js.damping = inboard->damping;
        if (inboard->max_effort) js.max_effort = *inboard->max_effort;
        if (inboard->max_rate) js.max_rate = *inboard->max_rate;
      }
      spec.joints.push_back(js);
    }
    if (spec.bodies.empty()) continue;
    spec_.multibodies.push_back(std::move(spec));
    spec_.multibody_origins.push_back(src != nullptr ? where(src->loc) : where(m.body(names.front())->loc));
  }
}

void Compiler::wires() {
  for (const dsl::Wire& w : doc_.model.wires) {
    WireSpec s;
    s.name = w.name;
    auto point = [&](const std::string& body, const std::string& name) {
      PointSpec p{body, mbd::Vec3::Zero()};
      if (const dsl::Body* b = doc_.model.body(body)) {
        for (const dsl::Point& pt : b->points)
          if (pt.name == name) p.position = vec(pt.position);
      }
      return p;
    };
    s.a = point(w.from_body, w.from_point);
    s.b = point(w.to_body, w.to_point);
    s.params.type = w.type == dsl::WireType::spring ? mbd::Wire::Type::spring : mbd::Wire::Type::wire;
    s.params.EA = w.ea;
    s.params.parts = w.parts;
    s.params.L0 = w.length0;
    s.params.sheave_efficiency = w.sheave_efficiency;
    if (w.max_line_pull) s.params.max_line_pull = *w.max_line_pull;
    if (w.max_rate) s.params.max_rate = *w.max_rate;
    // The language gives axial damping as a force per speed (N·s/m) of one part; the wire
    // model takes it as a time constant c with t_damp = c·EA·ε̇ = c·EA·l̇/L0.
    s.params.damping = w.ea > 0 ? w.damping * w.length0 / w.ea : 0.0;
    s.origin = where(w.loc);
    spec_.wires.push_back(std::move(s));
  }
}

SettingsSpec Compiler::settings(const std::vector<dsl::Setting>& list) const {
  SettingsSpec out;
  for (const dsl::Setting& x : list) {
    plugin::Settings::Value v;
    v.kind = x.kind;
    v.number = x.value;
    v.vector = x.vector;
    v.text = x.symbol;
    if (x.kind == plugin::ValueKind::reference) out.references.push_back(x.name);
    out.values.set(x.name, v);
  }
  return out;
}

void Compiler::lift_plan() {
  for (const dsl::Capacities& c : doc_.model.capacities)
    spec_.capacities.push_back({c.entity, c.kind, settings(c.settings), where(c.loc)});
  const dsl::Lift& l = doc_.model.lift;
  spec_.lift.present = l.present;
  spec_.lift.settings = settings(l.settings);
  spec_.lift.origin = where(l.loc);
  for (const dsl::Clearance& c : l.clearances) spec_.lift.clearances.push_back({c.a, c.b, settings(c.settings), where(c.loc)});
  for (const dsl::CheckWindow& w : l.windows) spec_.lift.windows.push_back({w.checks, w.during, w.actions, where(w.loc)});
}

void Compiler::modules() {
  auto kind_of = [&](const std::string& name) {
    if (doc_.model.joint(name) != nullptr) return plugin::TargetKind::joint;
    if (doc_.model.wire(name) != nullptr) return plugin::TargetKind::wire;
    return plugin::TargetKind::body;
  };
  for (const dsl::ForceModule& fm : doc_.model.forces) {
    ModuleSpec s;
    s.name = fm.name;
    s.kind = fm.kind;
    s.target = fm.target;
    s.target_kind = fm.target.empty() ? plugin::TargetKind::none : kind_of(fm.target);
    s.settings = settings(fm.settings);
    s.origin = where(fm.loc);
    if (const plugin::ForceModuleManifest* m = manifests_.force(fm.kind)) s.observables = m->observables;
    spec_.modules.push_back(std::move(s));
  }
}

void Compiler::integrator() {
  const dsl::Integrator& in = doc_.model.integrator;
  // The language's method names and the integrators they stand for.
  static const std::map<std::string, std::string> engine_name = {
      {"adams_bashforth", "ab4"}, {"hht_alpha", "hht"}, {"cvode", "cvode_bdf"}, {"arkode", "arkode_erk"}};
  const auto it = engine_name.find(in.method);
  spec_.integrator.method = it != engine_name.end() ? it->second : in.method;
  spec_.integrator.options.step = in.step;
  if (in.rtol) spec_.integrator.options.rtol = *in.rtol;
  if (in.atol) spec_.integrator.options.atol = *in.atol;
  spec_.integrator.origin = where(in.loc);
}

void Compiler::initial_state() {
  const dsl::InitialState& init = doc_.model.init;
  spec_.statics = init.statics;
  for (const dsl::JointState& js : init.joints) spec_.joint_init.push_back({js.joint, js.position, js.velocity, where(js.loc)});
  for (const dsl::BodyPose& bp : init.bodies) {
    const dsl::Body* b = doc_.model.body(bp.body);
    if (b != nullptr && b->fixed) continue;  // placed with the fixed bodies
    spec_.body_init.push_back({bp.body, vec(bp.pose.position), vec(bp.pose.rpy), vec(bp.velocity), where(bp.loc)});
  }
  for (const dsl::WireState& ws : init.wires) spec_.wire_init.push_back({ws.wire, ws.length, where(ws.loc)});
}

scenario::TriggerExpr Compiler::trigger(const dsl::Trigger& t) const {
  scenario::TriggerExpr e;
  switch (t.kind) {
    case dsl::Trigger::Kind::time: e.kind = scenario::TriggerExpr::Kind::kTime; e.time = t.time; break;
    case dsl::Trigger::Kind::action: e.kind = scenario::TriggerExpr::Kind::kAction; e.ref = action_index_.at(t.ref); break;
    case dsl::Trigger::Kind::guard: e.kind = scenario::TriggerExpr::Kind::kGuard; e.ref = guard_index_.at(t.ref); break;
    case dsl::Trigger::Kind::all:
    case dsl::Trigger::Kind::any:
      e.kind = t.kind == dsl::Trigger::Kind::all ? scenario::TriggerExpr::Kind::kAll : scenario::TriggerExpr::Kind::kAny;
      for (const auto& a : t.args) e.args.push_back(trigger(a));
      break;
  }
  return e;
}

std::int32_t Compiler::observable(const Expr& e) {
  const std::string key = e.target + "." + e.observable;
  if (const auto it = observable_index_.find(key); it != observable_index_.end()) return it->second;
  ObservableSpec o;
  o.target = e.target;
  o.name = e.observable;
  o.origin = where(e.loc);
  o.unit = e.dim.str();
  for (const env::WaveProbe& p : doc_.sea.probes) {
    if (p.name != e.target) continue;  // a wave probe of the sea block: its elevation
    o.provider = ObservableSpec::Provider::probe;
    o.probe_x = p.x;
    o.probe_y = p.y;
    const auto id = static_cast<std::int32_t>(spec_.observables.size());
    spec_.observables.push_back(std::move(o));
    observable_index_[key] = id;
    return id;
  }
  for (const dsl::ForceModule& fm : doc_.model.forces) {
    const plugin::ForceModuleManifest* m = fm.name == e.target ? manifests_.force(fm.kind) : nullptr;
    if (m == nullptr) continue;  // else a module instance's own value: S1.load
    for (const plugin::ObservableSpec& s : m->observables)
      if (s.name == o.name) o.any = s.any;
    o.provider = ObservableSpec::Provider::module;
    o.modules.push_back(fm.name);
    const auto id = static_cast<std::int32_t>(spec_.observables.size());
    spec_.observables.push_back(std::move(o));
    observable_index_[key] = id;
    return id;
  }
  if (doc_.model.joint(e.target) != nullptr) o.target_kind = plugin::TargetKind::joint;
  else if (doc_.model.wire(e.target) != nullptr) o.target_kind = plugin::TargetKind::wire;
  else o.target_kind = plugin::TargetKind::body;
  auto declares = [&](const std::vector<plugin::ObservableSpec>& list) {
    return std::any_of(list.begin(), list.end(), [&](const plugin::ObservableSpec& s) { return s.name == o.name; });
  };
  if (const plugin::IntrinsicObservable* in = plugin::find_intrinsic(o.target_kind, o.name)) {
    o.provider = ObservableSpec::Provider::intrinsic;
    o.quantity = in->quantity;
  } else {
    for (const dsl::ForceModule& fm : doc_.model.forces) {
      const plugin::ForceModuleManifest* m = manifests_.force(fm.kind);
      if (m == nullptr || fm.target != o.target || !declares(m->observables)) continue;
      o.modules.push_back(fm.name);
      for (const plugin::ObservableSpec& s : m->observables)
        if (s.name == o.name) o.any = o.any || s.any;
    }
    if (!o.modules.empty()) {
      o.provider = ObservableSpec::Provider::module;
    } else {
      for (const std::string& k : manifests_.actor_names()) {
        const plugin::ActorManifest* m = manifests_.actor(k);
        if (m->target == o.target_kind && declares(m->observables)) o.actor_kind = k;
      }
      if (o.actor_kind.empty())
        throw CompileError(o.origin + "'" + key + "': nothing in the model provides this observable");
      o.provider = ObservableSpec::Provider::actor;
    }
  }
  const auto id = static_cast<std::int32_t>(spec_.observables.size());
  spec_.observables.push_back(std::move(o));
  observable_index_[key] = id;
  return id;
}

scenario::Condition Compiler::condition(const Expr& e) {
  using Op = scenario::Condition::Op;
  static const std::map<Expr::Op, Op> ops = {
      {Expr::Op::constant, Op::constant}, {Expr::Op::observable, Op::observable}, {Expr::Op::time, Op::time},
      {Expr::Op::elapsed, Op::elapsed},   {Expr::Op::all_done, Op::all_done},     {Expr::Op::neg, Op::neg},
      {Expr::Op::add, Op::add},           {Expr::Op::sub, Op::sub},               {Expr::Op::mul, Op::mul},
      {Expr::Op::div, Op::div},           {Expr::Op::lt, Op::lt},                 {Expr::Op::le, Op::le},
      {Expr::Op::gt, Op::gt},             {Expr::Op::ge, Op::ge},                 {Expr::Op::eq, Op::eq},
      {Expr::Op::ne, Op::ne},             {Expr::Op::reaches, Op::reaches},       {Expr::Op::and_, Op::and_},
      {Expr::Op::or_, Op::or_},           {Expr::Op::not_, Op::not_}};
  scenario::Condition c;
  c.op = ops.at(e.op);
  c.value = e.value;
  c.origin = where(e.loc);
  if (e.op == Expr::Op::observable) c.observable = observable(e);
  for (const Expr& a : e.args) c.args.push_back(condition(a));
  return c;
}

void Compiler::scenario() {
  const dsl::Scenario& sc = doc_.scenario;
  for (std::size_t i = 0; i < sc.actions.size(); ++i) action_index_[sc.actions[i].id] = static_cast<std::int32_t>(i);
  for (std::size_t i = 0; i < sc.guards.size(); ++i) guard_index_[sc.guards[i].id] = static_cast<std::int32_t>(i);
  for (const dsl::Action& a : sc.actions) {
    ActionSpec s;
    s.id = a.id;
    s.title = a.title;
    s.kind = a.actor_kind;
    s.target = a.target;
    s.target_kind = a.target_kind;
    s.settings = settings(a.settings);
    s.trigger = trigger(a.trigger);
    s.interval = a.interval;
    s.poll = doc_.model.integrator.poll;
    if (a.until) s.until = condition(*a.until);
    s.origin = where(a.loc);
    spec_.actions.push_back(std::move(s));
  }
  for (const dsl::Guard& g : sc.guards) {
    GuardSpec s;
    s.id = g.id;
    s.condition = condition(g.condition);
    s.hold = g.hold;
    for (const auto& id : g.interrupts) s.interrupts.push_back(action_index_.at(id));
    s.origin = where(g.loc);
    spec_.guards.push_back(std::move(s));
  }
  if (sc.stop) spec_.stop = condition(*sc.stop);
}

}  // namespace

RunSpec compile(const dsl::Document& doc, const dsl::SourceSet* sources, const dsl::ManifestRegistry& manifests) {
  return Compiler(doc, sources, manifests).run();
}

}  // namespace scn::runtime
