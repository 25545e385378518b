#include "scn/runtime/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scn/env/spec.hpp"
#include "scn/mbd/forces.hpp"
#include "scn/solve/integrator.hpp"
#include "scn/solve/system.hpp"
#include "hdf5_writer.hpp"

namespace scn::runtime {

namespace fs = std::filesystem;
using scenario::ActionIndex;
using scenario::ActionOutcome;
using scenario::EventHit;
using Expr = dsl::Expr;

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw RunError("cannot write '" + tmp + "': check that the output folder is writable");
    f << text;
    if (!f.flush()) throw RunError("writing '" + tmp + "' failed (disk full?)");
  }
  fs::rename(tmp, path);
}

namespace {

mbd::Mat3 rotation(const dsl::Vec3& rpy) { return mbd::rotation_from_euler_zyx(mbd::Vec3(rpy[0], rpy[1], rpy[2])); }
mbd::Vec3 vec(const dsl::Vec3& v) { return {v[0], v[1], v[2]}; }

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

// ============================================================== WorldHost

// Adds the wall time of its scope to a counter (the run's profile in timing.json).
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), t0_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point t0_;
};

class WorldHost final : public scenario::ScenarioHost, public plugin::ActorContext {
 public:
  WorldHost(const dsl::Document& doc, const dsl::SourceSet* sources, const Factories& factories);

  // ---- plugin::ActorContext
  mbd::World& world() override { return world_; }
  double time() const override { return t_; }
  void discontinuity() override { pending_discontinuity_ = true; }

  // ---- scenario::ScenarioHost
  void actor_begin(ActionIndex a, scenario::Time t) override;
  void actor_act(ActionIndex a, scenario::Time t, scenario::Time dt) override;
  bool actor_check(ActionIndex a, scenario::Time t) override;
  void actor_end(ActionIndex a, scenario::Time t, ActionOutcome o) override;
  bool guard_holds(std::int32_t g, scenario::Time t) override;
  void guard_fired(std::int32_t, scenario::Time) override {}
  bool stop_holds(scenario::Time t) override;
  scenario::AdvanceOutcome advance(scenario::Time t_end) override;
  void record(scenario::Time t) override;

  RunResult run(const RunOptions& o);
  const scenario::ScenarioPlan& plan() const { return plan_; }

 private:
  // An observable or a sub-expression, compiled.
  struct Entity {
    plugin::TargetKind kind = plugin::TargetKind::none;
    int mb = -1, joint = -1;
    mbd::BodyRef body;
    mbd::Wire* wire = nullptr;
  };
  struct Armed {  // one state event: a relation of some condition
    EventHit::Owner owner;
    std::int32_t index;
    const Expr* relation;
    solve::Direction direction;
    bool becomes_true;  // the crossing makes the relation true
  };
  struct ActionState {
    const dsl::Action* ir = nullptr;
    std::unique_ptr<plugin::ActorBehaviour> behaviour;
    plugin::Target target;
    double start_time = 0;
    bool armed = false;
    std::vector<const Expr*> relations;  // of `until`, each armed as a state event
    std::vector<std::pair<const Expr*, int>> reach_dirs;  // `reaches` directions at arming
    ActionResult result;
  };

  /// "file:line:col: " of a source position (empty when there is none).
  std::string where(const dsl::SourceLoc& loc) const {
    if (sources_ == nullptr || !loc.valid()) return "";
    const auto [line, col] = sources_->line_col(loc);
    return sources_->file(loc.file).path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  }
  void build_world();
  void build_forces(const Factories& f);
  void build_initial_state();
  void build_plan(const Factories& f);
  plugin::Target resolve_target(const std::string& name, plugin::TargetKind kind, const dsl::SourceLoc& loc) const;
  plugin::Settings settings_of(const std::vector<dsl::Setting>& s) const;
  plugin::PointRef point_ref(const std::string& dotted, const dsl::SourceLoc& loc) const;
  std::pair<mbd::BodyRef, mbd::Vec3> body_point(const std::string& body, const std::string& point,
                                                const dsl::SourceLoc& loc) const;

  std::function<double()> observable(const std::string& target, const std::string& name, const dsl::SourceLoc& loc);
  double value(const Expr& e, const ActionState* ctx) const;
  bool truth(const Expr& e, const ActionState* ctx, const Expr* fired) const;
  bool can_start(std::size_t i, std::vector<char>& visiting) const;
  void collect_relations(const Expr& e, std::vector<const Expr*>& out) const;
  void rearm();
  void sync_world(double t);
  void check_finite(double t);
  std::string actor_error(ActionIndex a, const char* what, const std::exception& e) const;

  const dsl::Document& doc_;
  const dsl::SourceSet* sources_;
  plugin::Environment environment_;  // declared first: outlives the force elements made with it
  mbd::World world_;
  std::unique_ptr<solve::WorldSystem> system_;
  std::unique_ptr<solve::Integrator> integrator_;
  std::map<std::string, mbd::BodyRef> bodies_;      // movable bodies
  std::map<std::string, mbd::Placement> fixed_;     // fixed bodies (part of the ground)
  std::map<std::string, Entity> entities_;
  std::map<std::string, mbd::Wire*> wires_;
  std::vector<std::pair<std::string, mbd::Wire*>> wire_list_;
  std::map<const Expr*, std::function<double()>> observables_;
  std::vector<ActionState> actions_;
  std::vector<Armed> armed_;
  std::vector<bool> guard_armed_;
  std::vector<std::vector<const Expr*>> guard_relations_;  // of each guard's condition
  std::vector<const Expr*> stop_relations_;                // of the stop condition
  scenario::ScenarioPlan plan_;
  mbd::VecX x0_;
  double t_ = 0.0;
  bool pending_discontinuity_ = false;
  // The event that stopped the last advance (kept by value: rearm() rebuilds armed_).
  std::optional<Armed> last_hit_;
  double last_hit_time_ = -1;

  // results
  std::ostringstream csv_, events_;
  std::vector<scenario::ActorPhase> phases_;
  std::uint64_t samples_ = 0;
  double last_sample_ = -1.0;
  double dynamics_seconds_ = 0, recording_seconds_ = 0;  // the run's profile
  std::vector<std::string> columns_;  // of the time series
  std::vector<double> values_;        // row-major, for HDF5
  const scenario::Runner* runner_ = nullptr;
  std::function<void(double)> track_;  // wire maxima, after every advance
};

WorldHost::WorldHost(const dsl::Document& doc, const dsl::SourceSet* sources, const Factories& factories)
    : doc_(doc), sources_(sources) {
  build_world();
  build_forces(factories);
  system_ = std::make_unique<solve::WorldSystem>(world_);
  const dsl::Integrator& in = doc_.model.integrator;
  solve::IntegratorOptions opt;
  opt.step = in.step;
  opt.rtol = in.rtol;
  opt.atol = in.atol;
  try {
    integrator_ = solve::make_integrator(in.method, *system_, opt);
  } catch (const std::exception& e) {
    throw CompileError(where(in.loc) + "integrator: " + e.what());
  }
  build_initial_state();
  build_plan(factories);
}

void WorldHost::build_world() {
  const dsl::Model& m = doc_.model;
  for (const dsl::Body& b : m.bodies) {
    if (b.fixed) {
      mbd::Placement p;
      for (const dsl::BodyPose& bp : m.init.bodies) {
        if (bp.body == b.name) {
          p.position = vec(bp.pose.position);
          p.rotation = rotation(bp.pose.rpy);
        }
      }
      fixed_[b.name] = p;
    }
  }
  std::vector<std::vector<std::string>> groups;
  std::vector<std::string> names;
  std::map<std::string, bool> grouped;
  for (const dsl::Multibody& mb : m.multibodies) {
    groups.push_back(mb.bodies);
    names.push_back(mb.name);
    for (const auto& b : mb.bodies) grouped[b] = true;
  }
  for (const dsl::Body& b : m.bodies) {
    if (!grouped[b.name] && !b.fixed) {
      groups.push_back({b.name});
      names.push_back(b.name);
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    mbd::MultibodySpec spec;
    spec.name = names[g];
    for (const std::string& bn : groups[g]) {
      const dsl::Body* b = m.body(bn);
      if (b == nullptr || b->fixed) continue;
      mbd::BodySpec bs;
      bs.name = b->name;
      bs.mass = b->mass;
      bs.com = vec(b->com);
      const dsl::Inertia& I = b->inertia;
      bs.inertia << I.ixx, I.ixy, I.ixz, I.ixy, I.iyy, I.iyz, I.ixz, I.iyz, I.izz;
      bs.shape.kind = static_cast<mbd::Shape::Kind>(static_cast<int>(b->display.kind == dsl::ShapeKind::none ? b->shape.kind : b->display.kind));
      spec.bodies.push_back(bs);
      const dsl::Joint* inboard = nullptr;
      for (const dsl::Joint& j : m.joints) {
        if (j.child == b->name) inboard = &j;
      }
      mbd::JointSpec js;
      js.child = b->name;
      if (inboard == nullptr) {  // a floating body
        js.name = b->name + "_free";
        js.type = mbd::JointType::free;
        js.parent = "";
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
        auto fixed_parent = fixed_.find(inboard->parent);
        if (fixed_parent != fixed_.end() || inboard->parent.empty() || inboard->parent == "world") {
          if (fixed_parent != fixed_.end()) {  // the joint frame in world coordinates
            const mbd::Placement& P = fixed_parent->second;
            js.parent_frame.position = P.position + P.rotation * js.parent_frame.position;
            js.parent_frame.rotation = P.rotation * js.parent_frame.rotation;
          }
          js.parent = "";
        } else {
          js.parent = inboard->parent;
        }
        js.child_frame.position = vec(inboard->child_frame.position);
        js.child_frame.rotation = rotation(inboard->child_frame.rpy);
        js.axis = vec(inboard->axis);
        if (inboard->lower) js.lower = *inboard->lower;
        if (inboard->upper) js.upper = *inboard->upper;
        js.damping = inboard->damping;
      }
      spec.joints.push_back(js);
    }
    if (spec.bodies.empty()) continue;
    try {
      const int mb = world_.add_multibody(mbd::Model(spec));
      const mbd::Model& model = world_.model(mb);
      for (int i = 0; i < model.num_bodies(); ++i) {
        bodies_[model.body_name(i)] = mbd::BodyRef{mb, i};
        Entity body;
        body.kind = plugin::TargetKind::body;
        body.mb = mb;
        body.body = mbd::BodyRef{mb, i};
        entities_[model.body_name(i)] = body;
        Entity joint;
        joint.kind = plugin::TargetKind::joint;
        joint.mb = mb;
        joint.joint = i;
        entities_[model.joint_name(i)] = joint;
      }
    } catch (const std::exception& e) {
      const dsl::Multibody* src = nullptr;
      for (const auto& x : m.multibodies) {
        if (x.name == spec.name) src = &x;
      }
      throw CompileError((src ? where(src->loc) : std::string()) + "multibody '" + spec.name + "': " + e.what());
    }
  }
  for (const dsl::Body& b : m.bodies) {
    if (b.fixed) entities_[b.name] = Entity{plugin::TargetKind::body, -1, -1, mbd::BodyRef::ground(), nullptr};
  }
  for (const dsl::Wire& w : m.wires) {
    auto [ba, pa] = body_point(w.from_body, w.from_point, w.loc);
    auto [bb, pb] = body_point(w.to_body, w.to_point, w.loc);
    mbd::Wire::Params p;
    p.type = w.type == dsl::WireType::spring ? mbd::Wire::Type::spring : mbd::Wire::Type::wire;
    p.EA = w.ea;
    p.parts = w.parts;
    p.L0 = w.length0;
    // The language gives axial damping as a force per speed (N·s/m) of one part; the wire
    // model takes it as a time constant c with t_damp = c·EA·ε̇ = c·EA·l̇/L0.
    p.damping = w.ea > 0 ? w.damping * w.length0 / w.ea : 0.0;
    try {
      auto& wire = world_.add_force(std::make_unique<mbd::Wire>(w.name, world_, ba, pa, bb, pb, p));
      wires_[w.name] = &wire;
      wire_list_.emplace_back(w.name, &wire);
      Entity e;
      e.kind = plugin::TargetKind::wire;
      e.wire = &wire;
      entities_[w.name] = e;
    } catch (const std::exception& e) {
      throw CompileError(where(w.loc) + "wire '" + w.name + "': " + e.what());
    }
  }
}

std::pair<mbd::BodyRef, mbd::Vec3> WorldHost::body_point(const std::string& body, const std::string& point,
                                                         const dsl::SourceLoc& loc) const {
  const dsl::Body* b = doc_.model.body(body);
  if (b == nullptr) throw CompileError(where(loc) + "unknown body '" + body + "'");
  mbd::Vec3 p = mbd::Vec3::Zero();
  if (!point.empty()) {
    bool found = false;
    for (const dsl::Point& pt : b->points) {
      if (pt.name == point) {
        p = vec(pt.position);
        found = true;
      }
    }
    if (!found) throw CompileError(where(loc) + "body '" + body + "' has no point '" + point + "'");
  }
  auto f = fixed_.find(body);
  if (f != fixed_.end()) return {mbd::BodyRef::ground(), f->second.position + f->second.rotation * p};
  return {bodies_.at(body), p};
}

plugin::PointRef WorldHost::point_ref(const std::string& dotted, const dsl::SourceLoc& loc) const {
  const auto dot = dotted.find('.');
  auto [b, p] = body_point(dotted.substr(0, dot), dot == std::string::npos ? "" : dotted.substr(dot + 1), loc);
  return plugin::PointRef{b, {p.x(), p.y(), p.z()}};
}

plugin::Settings WorldHost::settings_of(const std::vector<dsl::Setting>& list) const {
  plugin::Settings s;
  for (const dsl::Setting& x : list) {
    plugin::Settings::Value v;
    v.kind = x.kind;
    v.number = x.value;
    v.vector = x.vector;
    v.text = x.symbol;
    if (x.kind == plugin::ValueKind::reference && !x.symbol.empty()) {
      const auto dot = x.symbol.find('.');
      const std::string body = x.symbol.substr(0, dot);
      if (doc_.model.body(body) != nullptr) {
        v.point = point_ref(x.symbol, x.loc);
        v.body = v.point.body;
      }
    }
    s.set(x.name, v);
  }
  return s;
}

plugin::Target WorldHost::resolve_target(const std::string& name, plugin::TargetKind kind,
                                         const dsl::SourceLoc& loc) const {
  plugin::Target t;
  t.kind = kind;
  t.name = name;
  if (kind == plugin::TargetKind::none || name.empty()) return t;
  auto it = entities_.find(name);
  if (it == entities_.end() || it->second.kind != kind) {
    throw CompileError(where(loc) + "'" + name + "' is not a " + plugin::to_string(kind) + " of the model");
  }
  t.multibody = it->second.mb;
  t.joint = it->second.joint;
  t.body = it->second.body;
  t.wire = it->second.wire;
  return t;
}

void WorldHost::build_forces(const Factories& f) {
  // The sea and air of the scenario (wave and wind fields), with the model's gravity.
  try {
    environment_ = env::build_environment(doc_.sea, doc_.air,
                                          std::hypot(doc_.model.gravity[0], doc_.model.gravity[1], doc_.model.gravity[2]));
  } catch (const std::invalid_argument& e) {
    throw CompileError(where(doc_.sea_loc.valid() ? doc_.sea_loc : doc_.air_loc) + e.what());
  }
  bool has_gravity = false;
  for (const dsl::ForceModule& fm : doc_.model.forces) {
    // A module acts on the named entity (resolve_target reports an unknown name), or globally.
    plugin::TargetKind kind = plugin::TargetKind::none;
    if (!fm.target.empty()) {
      auto it = entities_.find(fm.target);
      kind = it != entities_.end() ? it->second.kind : plugin::TargetKind::body;
    }
    plugin::Target target = resolve_target(fm.target, kind, fm.loc);
    plugin::Settings s = settings_of(fm.settings);
    if (fm.kind == "gravity") {
      has_gravity = true;
      if (!s.has("g")) {  // the model's gravity is the module's default
        plugin::Settings::Value g;
        g.kind = plugin::ValueKind::vector3;
        g.vector = doc_.model.gravity;
        s.set("g", g);
      }
    }
    std::unique_ptr<mbd::ForceElement> element;
    try {
      if (!f.force) throw std::runtime_error("no force-module factory (plug-ins not loaded)");
      element = f.force(fm.kind, world_, fm.name, target, s, environment_);
    } catch (const std::exception& e) {
      throw CompileError(where(fm.loc) + "force module '" + fm.name + "' of kind '" + fm.kind + "': " + e.what());
    }
    if (!element) throw CompileError(where(fm.loc) + "unknown force module kind '" + fm.kind + "'");
    world_.add_force(std::move(element));
  }
  const auto& g = doc_.model.gravity;
  if (!has_gravity && (g[0] != 0 || g[1] != 0 || g[2] != 0)) {
    world_.add_force(std::make_unique<mbd::Gravity>(mbd::Vec3(g[0], g[1], g[2])));
  }
}

void WorldHost::build_initial_state() {
  x0_ = world_.initial_state();
  const dsl::InitialState& init = doc_.model.init;
  for (const dsl::JointState& js : init.joints) {
    auto it = entities_.find(js.joint);
    if (it == entities_.end() || it->second.kind != plugin::TargetKind::joint) {
      throw CompileError(where(js.loc) + "init: '" + js.joint + "' is not a joint");
    }
    const mbd::Model& model = world_.model(it->second.mb);
    if (model.joint_nq(it->second.joint) != 1) {
      throw CompileError(where(js.loc) + "init: joint '" + js.joint + "' has more than one coordinate");
    }
    if (js.position) world_.set_joint_position(x0_, it->second.mb, it->second.joint, mbd::VecX::Constant(1, *js.position));
    if (js.velocity) world_.set_joint_velocity(x0_, it->second.mb, it->second.joint, mbd::VecX::Constant(1, *js.velocity));
  }
  for (const dsl::BodyPose& bp : init.bodies) {
    if (fixed_.count(bp.body)) continue;
    auto b = bodies_.find(bp.body);
    if (b == bodies_.end()) throw CompileError(where(bp.loc) + "init: unknown body '" + bp.body + "'");
    const mbd::Model& model = world_.model(b->second.multibody);
    const int j = b->second.body;
    if (model.joint_type(j) != mbd::JointType::free) {
      throw CompileError(where(bp.loc) + "init: body '" + bp.body +
                         "' is not floating (its pose follows from its joints; set the joint positions instead)");
    }
    const Eigen::Quaterniond q(rotation(bp.pose.rpy));
    mbd::VecX pose(7);
    pose << bp.pose.position[0], bp.pose.position[1], bp.pose.position[2], q.w(), q.x(), q.y(), q.z();
    world_.set_joint_position(x0_, b->second.multibody, j, pose);
    mbd::VecX vel = mbd::VecX::Zero(6);
    // v = (ω, v_o) in the child frame: the linear velocity rotated into the body axes.
    const mbd::Vec3 v_body = rotation(bp.pose.rpy).transpose() * vec(bp.velocity);
    vel.tail<3>() = v_body;
    world_.set_joint_velocity(x0_, b->second.multibody, j, vel);
  }
  for (const dsl::WireState& ws : init.wires) {
    auto w = wires_.find(ws.wire);
    if (w == wires_.end()) throw CompileError(where(ws.loc) + "init: unknown wire '" + ws.wire + "'");
    w->second->set_unstretched_length(ws.length, 0.0);
  }
  integrator_->reset(0.0, x0_);
  world_.update(0.0, x0_);
}

void WorldHost::build_plan(const Factories& f) {
  const dsl::Scenario& sc = doc_.scenario;
  std::map<std::string, int> action_index, guard_index;
  for (std::size_t i = 0; i < sc.actions.size(); ++i) action_index[sc.actions[i].id] = static_cast<int>(i);
  for (std::size_t i = 0; i < sc.guards.size(); ++i) guard_index[sc.guards[i].id] = static_cast<int>(i);
  std::function<scenario::TriggerExpr(const dsl::Trigger&)> trig = [&](const dsl::Trigger& t) {
    scenario::TriggerExpr e;
    switch (t.kind) {
      case dsl::Trigger::Kind::time: e.kind = scenario::TriggerExpr::Kind::kTime; e.time = t.time; break;
      case dsl::Trigger::Kind::action:
        e.kind = scenario::TriggerExpr::Kind::kAction;
        e.ref = action_index.at(t.ref);
        break;
      case dsl::Trigger::Kind::guard:
        e.kind = scenario::TriggerExpr::Kind::kGuard;
        e.ref = guard_index.at(t.ref);
        break;
      case dsl::Trigger::Kind::all:
      case dsl::Trigger::Kind::any:
        e.kind = t.kind == dsl::Trigger::Kind::all ? scenario::TriggerExpr::Kind::kAll : scenario::TriggerExpr::Kind::kAny;
        for (const auto& a : t.args) e.args.push_back(trig(a));
        break;
    }
    return e;
  };
  const bool fixed_step = integrator_->name().rfind("cvode", 0) != 0 && integrator_->name().rfind("arkode", 0) != 0;
  plan_.max_macro_step = fixed_step ? doc_.model.integrator.step : 0.01;
  actions_.resize(sc.actions.size());
  for (std::size_t i = 0; i < sc.actions.size(); ++i) {
    const dsl::Action& a = sc.actions[i];
    ActionState& st = actions_[i];
    st.ir = &a;
    st.result.id = a.id;
    st.result.title = a.title;
    st.target = resolve_target(a.target, a.target_kind, a.target_loc);
    try {
      if (!f.actor) throw std::runtime_error("no actor factory (plug-ins not loaded)");
      st.behaviour = f.actor(a.actor_kind, world_, st.target, settings_of(a.settings));
    } catch (const std::exception& e) {
      throw CompileError(where(a.loc) + "action " + a.id + ": actor kind '" + a.actor_kind + "' failed to create its actor: " + e.what());
    }
    if (!st.behaviour) throw CompileError(where(a.loc) + "action " + a.id + ": unknown actor kind '" + a.actor_kind + "'");
    plan_.actions.push_back(scenario::ActionPlan{a.id, trig(a.trigger), a.interval, 0.1});
    if (a.until) collect_relations(*a.until, st.relations);
  }
  for (const dsl::Guard& g : sc.guards) {
    scenario::GuardPlan gp{g.id, g.hold, {}};
    for (const auto& id : g.interrupts) gp.interrupts.push_back(action_index.at(id));
    plan_.guards.push_back(gp);
  }
  guard_armed_.assign(sc.guards.size(), false);
  guard_relations_.resize(sc.guards.size());
  for (std::size_t g = 0; g < sc.guards.size(); ++g) collect_relations(sc.guards[g].condition, guard_relations_[g]);
  if (sc.stop) collect_relations(*sc.stop, stop_relations_);
  plan_.has_stop = sc.stop.has_value();
  phases_.assign(sc.actions.size(), scenario::ActorPhase::kReady);
  // Compile every observable once (errors name the position).
  std::function<void(const Expr&)> visit = [&](const Expr& e) {
    if (e.op == Expr::Op::observable) observables_[&e] = observable(e.target, e.observable, e.loc);
    for (const Expr& x : e.args) visit(x);
  };
  for (const dsl::Action& a : sc.actions) {
    if (a.until) visit(*a.until);
  }
  for (const dsl::Guard& g : sc.guards) visit(g.condition);
  if (sc.stop) visit(*sc.stop);
}

std::function<double()> WorldHost::observable(const std::string& target, const std::string& name,
                                              const dsl::SourceLoc& loc) {
  for (const env::WaveProbe& p : doc_.sea.probes)
    if (p.name == target && name == "elevation") {
      const plugin::Sea& sea = environment_.sea;
      return [&sea, p, this] { return sea.waves ? sea.waves->elevation(p.x, p.y, t_) : 0.0; };
    }
  auto it = entities_.find(target);
  if (it == entities_.end()) throw CompileError(where(loc) + "unknown target '" + target + "'");
  const Entity e = it->second;
  mbd::World& w = world_;
  switch (e.kind) {
    case plugin::TargetKind::joint:
      if (name == "angle" || name == "position") return [&w, e] { return w.joint_position(e.mb, e.joint); };
      if (name == "rate" || name == "velocity") return [&w, e] { return w.joint_velocity(e.mb, e.joint); };
      if (name == "torque" || name == "force") return [&w, e] { return w.joint_input(e.mb, e.joint, 0); };
      break;
    case plugin::TargetKind::wire: {
      mbd::Wire* wire = e.wire;
      if (name == "length") return [this, wire] { return wire->unstretched_length(t_); };
      if (name == "span" || name == "stretched_length") return [wire] { return wire->length(); };
      if (name == "tension") return [wire] { return wire->total_tension(); };
      if (name == "tension_per_part") return [wire] { return wire->tension_per_part(); };
      if (name == "rate") return [wire] { return wire->pay_rate(); };
      if (name == "elongation") return [wire] { return wire->elongation(); };
      break;
    }
    case plugin::TargetKind::body: {
      const mbd::BodyRef b = e.body;
      if (b.is_ground()) return [] { return 0.0; };
      auto com = [&w, b] { return w.body_position(b); };
      if (name == "x") return [com] { return com().x(); };
      if (name == "y") return [com] { return com().y(); };
      if (name == "z") return [com] { return com().z(); };
      if (name == "roll") return [&w, b] { return w.body_euler_angles(b).x(); };
      if (name == "pitch") return [&w, b] { return w.body_euler_angles(b).y(); };
      if (name == "yaw") return [&w, b] { return w.body_euler_angles(b).z(); };
      if (name == "speed") return [&w, b] { return w.point_velocity(b, mbd::Vec3::Zero()).norm(); };
      break;
    }
    case plugin::TargetKind::none: break;
  }
  throw CompileError(where(loc) + "'" + target + "' has no observable '" + name + "'");
}

void WorldHost::collect_relations(const Expr& e, std::vector<const Expr*>& out) const {
  switch (e.op) {
    case Expr::Op::lt: case Expr::Op::le: case Expr::Op::gt: case Expr::Op::ge:
    case Expr::Op::eq: case Expr::Op::ne: case Expr::Op::reaches: case Expr::Op::elapsed:
      out.push_back(&e);
      return;
    default:
      for (const Expr& a : e.args) collect_relations(a, out);
  }
}

double WorldHost::value(const Expr& e, const ActionState* ctx) const {
  switch (e.op) {
    case Expr::Op::constant: return e.value;
    case Expr::Op::observable: return observables_.at(&e)();
    case Expr::Op::time: return t_;
    case Expr::Op::neg: return -value(e.args[0], ctx);
    case Expr::Op::add: return value(e.args[0], ctx) + value(e.args[1], ctx);
    case Expr::Op::sub: return value(e.args[0], ctx) - value(e.args[1], ctx);
    case Expr::Op::mul: return value(e.args[0], ctx) * value(e.args[1], ctx);
    case Expr::Op::div: return value(e.args[0], ctx) / value(e.args[1], ctx);
    default: return truth(e, ctx, nullptr) ? 1.0 : 0.0;
  }
}

// The relation `fired` was just crossed into truth (a located event): it holds, whatever
// rounding says at the crossing itself.
// Can action i still start? Its trigger with: time and guard atoms possible, an action atom
// possible when that action is done, running, or can itself still start.
bool WorldHost::can_start(std::size_t i, std::vector<char>& visiting) const {
  if (visiting[i]) return false;  // a cycle of waits: none of them can start
  visiting[i] = 1;
  std::function<bool(const dsl::Trigger&)> possible = [&](const dsl::Trigger& t) -> bool {
    switch (t.kind) {
      case dsl::Trigger::Kind::time:
      case dsl::Trigger::Kind::guard: return true;
      case dsl::Trigger::Kind::action: {
        std::size_t j = 0;
        while (j < actions_.size() && actions_[j].ir->id != t.ref) ++j;
        if (j == actions_.size()) return false;
        const ActionOutcome o = actions_[j].result.outcome;
        if (o == ActionOutcome::kDone || o == ActionOutcome::kRunning) return true;
        if (o == ActionOutcome::kInterrupted) return false;
        return can_start(j, visiting);
      }
      case dsl::Trigger::Kind::all:
        return std::all_of(t.args.begin(), t.args.end(), [&](const dsl::Trigger& a) { return possible(a); });
      case dsl::Trigger::Kind::any:
        return std::any_of(t.args.begin(), t.args.end(), [&](const dsl::Trigger& a) { return possible(a); });
    }
    return false;
  };
  const bool r = possible(actions_[i].ir->trigger);
  visiting[i] = 0;
  return r;
}

bool WorldHost::truth(const Expr& e, const ActionState* ctx, const Expr* fired) const {
  if (&e == fired) return true;
  auto lhs = [&] { return value(e.args[0], ctx); };
  auto rhs = [&] { return value(e.args[1], ctx); };
  switch (e.op) {
    case Expr::Op::lt: return lhs() < rhs();
    case Expr::Op::le: return lhs() <= rhs();
    case Expr::Op::gt: return lhs() > rhs();
    case Expr::Op::ge: return lhs() >= rhs();
    case Expr::Op::eq: return lhs() == rhs();
    case Expr::Op::ne: return lhs() != rhs();
    case Expr::Op::reaches: {
      int dir = 1;
      if (ctx) {
        for (const auto& [r, d] : ctx->reach_dirs) {
          if (r == &e) dir = d;
        }
      }
      return (lhs() - rhs()) * dir >= 0.0;
    }
    case Expr::Op::elapsed: return ctx && t_ - ctx->start_time >= e.value;
    case Expr::Op::all_done: {
      // Every action that can still start has ended (normally or interrupted).
      for (std::size_t i = 0; i < actions_.size(); ++i) {
        const ActionOutcome o = actions_[i].result.outcome;
        if (o == ActionOutcome::kDone || o == ActionOutcome::kInterrupted) continue;
        if (o == ActionOutcome::kRunning) return false;
        std::vector<char> visiting(actions_.size(), 0);
        if (can_start(i, visiting)) return false;
      }
      return true;
    }
    case Expr::Op::and_: return truth(e.args[0], ctx, fired) && truth(e.args[1], ctx, fired);
    case Expr::Op::or_: return truth(e.args[0], ctx, fired) || truth(e.args[1], ctx, fired);
    case Expr::Op::not_: return !truth(e.args[0], ctx, fired);
    default: return value(e, ctx) != 0.0;
  }
}

void WorldHost::sync_world(double t) {
  t_ = t;
  world_.update(t, integrator_->state());
}

// Rebuilds the integrator's event set from the armed conditions.
void WorldHost::rearm() {
  armed_.clear();
  std::vector<solve::StateEvent> events;
  auto add = [&](EventHit::Owner owner, std::int32_t index, const Expr* rel, const ActionState* ctx, bool both) {
    const bool elapsed = rel->op == Expr::Op::elapsed;  // duration in rel->value, no args
    const Expr* lhs = elapsed ? nullptr : &rel->args[0];
    const Expr* rhs = elapsed ? nullptr : &rel->args[1];
    const double start = ctx ? ctx->start_time : 0.0;
    const double duration = rel->value;
    auto g = [this, lhs, rhs, ctx, start, duration](double t, solve::ConstVecRef x) {
      if (lhs == nullptr) return t - start - duration;  // elapsed
      t_ = t;
      world_.update(t, x);
      return value(*lhs, ctx) - value(*rhs, ctx);
    };
    auto push = [&](solve::Direction d, bool becomes_true) {
      armed_.push_back(Armed{owner, index, rel, d, becomes_true});
      events.push_back(solve::StateEvent{where(rel->loc), g, d});
    };
    // Which crossing makes the relation true: g = lhs − rhs rising for >, ≥, reaches-up and
    // elapsed; falling for <, ≤, reaches-down.
    solve::Direction up = solve::Direction::rising;
    switch (rel->op) {
      case Expr::Op::lt: case Expr::Op::le: up = solve::Direction::falling; break;
      case Expr::Op::reaches:
        if (ctx) {
          for (const auto& [r, d] : ctx->reach_dirs) {
            if (r == rel && d < 0) up = solve::Direction::falling;
          }
        }
        break;
      case Expr::Op::eq: case Expr::Op::ne: up = solve::Direction::either; break;
      default: break;
    }
    push(up, true);
    if (both && up != solve::Direction::either) {
      push(up == solve::Direction::rising ? solve::Direction::falling : solve::Direction::rising, false);
    }
  };
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    const ActionState& a = actions_[i];
    if (!a.armed) continue;
    for (const Expr* r : a.relations) add(EventHit::Owner::kActor, static_cast<std::int32_t>(i), r, &a, false);
  }
  for (std::size_t g = 0; g < guard_armed_.size(); ++g) {
    if (!guard_armed_[g]) continue;
    for (const Expr* r : guard_relations_[g]) add(EventHit::Owner::kGuard, static_cast<std::int32_t>(g), r, nullptr, true);
  }
  for (const Expr* r : stop_relations_) add(EventHit::Owner::kStop, 0, r, nullptr, false);
  integrator_->set_events(std::move(events));
}

std::string WorldHost::actor_error(ActionIndex a, const char* what, const std::exception& e) const {
  const ActionState& s = actions_[static_cast<std::size_t>(a)];
  std::ostringstream os;
  os << "t = " << fmt(t_) << " s: action " << s.ir->id << " (actor kind '" << s.ir->actor_kind << "') failed in "
     << what << ": " << e.what();
  return os.str();
}

void WorldHost::actor_begin(ActionIndex a, scenario::Time t) {
  sync_world(t);
  ActionState& s = actions_[static_cast<std::size_t>(a)];
  s.start_time = t;
  s.result.start = t;
  s.result.outcome = ActionOutcome::kRunning;
  s.reach_dirs.clear();
  for (const Expr* r : s.relations) {
    if (r->op != Expr::Op::reaches) continue;
    // The direction of motion: from where the observable is now towards the target.
    const double gap = value(r->args[1], &s) - value(r->args[0], &s);
    s.reach_dirs.emplace_back(r, gap >= 0 ? 1 : -1);
  }
  try {
    s.behaviour->begin(*this);
  } catch (const std::exception& e) {
    throw RunError(actor_error(a, "begin()", e));
  }
  s.armed = true;
  rearm();
  integrator_->notify_discontinuity();
  pending_discontinuity_ = false;
}

void WorldHost::actor_act(ActionIndex a, scenario::Time t, scenario::Time dt) {
  sync_world(t);
  try {
    actions_[static_cast<std::size_t>(a)].behaviour->act(*this, dt);
  } catch (const std::exception& e) {
    throw RunError(actor_error(a, "act()", e));
  }
  if (pending_discontinuity_) {
    integrator_->notify_discontinuity();
    pending_discontinuity_ = false;
  }
}

bool WorldHost::actor_check(ActionIndex a, scenario::Time t) {
  sync_world(t);
  ActionState& s = actions_[static_cast<std::size_t>(a)];
  const Expr* fired = nullptr;
  if (last_hit_ && last_hit_time_ == t && last_hit_->owner == EventHit::Owner::kActor && last_hit_->index == a) {
    fired = last_hit_->relation;
  }
  bool done = false;
  try {
    done = s.behaviour->check(*this);
  } catch (const std::exception& e) {
    throw RunError(actor_error(a, "check()", e));
  }
  return done || (s.ir->until && truth(*s.ir->until, &s, fired));
}

void WorldHost::actor_end(ActionIndex a, scenario::Time t, ActionOutcome o) {
  sync_world(t);
  ActionState& s = actions_[static_cast<std::size_t>(a)];
  try {
    s.behaviour->end(*this, o == ActionOutcome::kInterrupted);
  } catch (const std::exception& e) {
    throw RunError(actor_error(a, "end()", e));
  }
  s.result.end = t;
  s.result.outcome = o;
  s.armed = false;
  rearm();
  integrator_->notify_discontinuity();
  pending_discontinuity_ = false;
}

bool WorldHost::guard_holds(std::int32_t g, scenario::Time t) {
  sync_world(t);
  if (!guard_armed_[static_cast<std::size_t>(g)]) {
    guard_armed_[static_cast<std::size_t>(g)] = true;
    rearm();
  }
  const Expr* fired = nullptr;
  if (last_hit_ && last_hit_time_ == t && last_hit_->owner == EventHit::Owner::kGuard && last_hit_->index == g &&
      last_hit_->becomes_true) {
    fired = last_hit_->relation;
  }
  return truth(doc_.scenario.guards[static_cast<std::size_t>(g)].condition, nullptr, fired);
}

bool WorldHost::stop_holds(scenario::Time t) {
  if (!doc_.scenario.stop) return false;
  sync_world(t);
  const Expr* fired = nullptr;
  if (last_hit_ && last_hit_time_ == t && last_hit_->owner == EventHit::Owner::kStop) fired = last_hit_->relation;
  return truth(*doc_.scenario.stop, nullptr, fired);
}

void WorldHost::check_finite(double t) {
  const mbd::VecX& x = integrator_->state();
  if (x.allFinite()) return;
  int bad = 0;
  while (bad < x.size() && std::isfinite(x[bad])) ++bad;
  std::string culprit = "coordinate " + std::to_string(bad);
  const int nq = world_.nq();
  for (int mb = 0; mb < world_.num_multibodies(); ++mb) {
    const mbd::Model& m = world_.model(mb);
    for (int j = 0; j < m.num_bodies(); ++j) {
      const int q0 = world_.q_offset(mb) + m.idx_q(j);
      const int v0 = nq + world_.v_offset(mb) + m.idx_v(j);
      if ((bad >= q0 && bad < q0 + m.joint_nq(j)) || (bad >= v0 && bad < v0 + m.joint_nv(j))) {
        culprit = "joint '" + m.joint_name(j) + "' of multibody '" + m.name() + "' (body '" + m.body_name(j) + "')";
      }
    }
  }
  // The stiffest wire against the step: a period under ~10 steps is the usual cause.
  std::string cause = "the step may be too large for the model's stiffest element";
  double worst = 1e300;
  for (const auto& [name, w] : wire_list_) {
    const double k = w->params().parts * w->params().EA / std::max(1e-9, w->unstretched_length(t));
    double m_min = 1e300;
    for (int mb = 0; mb < world_.num_multibodies(); ++mb) {
      for (int i = 0; i < world_.model(mb).num_bodies(); ++i) m_min = std::min(m_min, world_.model(mb).mass(i));
    }
    const double period = 2 * M_PI * std::sqrt(m_min / k);
    if (period < worst) {
      worst = period;
      std::ostringstream os;
      os << "wire '" << name << "' (hook stiffness " << fmt(k) << " N/m) has a natural period of about "
         << fmt(period) << " s against a step of " << fmt(doc_.model.integrator.step)
         << " s: reduce the step or use an implicit integrator (hht, cvode_bdf)";
      cause = os.str();
    }
  }
  throw RunError("t = " + fmt(t) + " s: the state became NaN or infinite at " + culprit + "; likely cause: " + cause);
}

scenario::AdvanceOutcome WorldHost::advance(scenario::Time t_end) {
  if (t_end <= integrator_->time()) return {integrator_->time(), {}};
  const Stopwatch watch(dynamics_seconds_);
  solve::AdvanceResult r;
  try {
    r = integrator_->advance(t_end);
  } catch (const std::exception& e) {
    throw RunError("t = " + fmt(integrator_->time()) + " s: the integrator '" + integrator_->name() +
                   "' failed: " + e.what());
  }
  check_finite(r.t);
  sync_world(r.t);
  if (track_) track_(r.t);
  scenario::AdvanceOutcome out{r.t, {}};
  last_hit_.reset();
  if (r.event_fired()) {
    const Armed& a = armed_[static_cast<std::size_t>(r.event)];
    out.hits.push_back(EventHit{a.owner, a.index, a.becomes_true});
    last_hit_ = a;
    last_hit_time_ = r.t;
  }
  return out;
}

void WorldHost::record(scenario::Time t) {
  const Stopwatch watch(recording_seconds_);
  sync_world(t);
  ++samples_;
  last_sample_ = t;
  const bool header = columns_.empty();
  auto col = [&](const std::string& name) {
    if (header) columns_.push_back(name);
  };
  std::vector<double>& v = values_;
  const std::size_t row_start = v.size();
  col("time");
  v.push_back(t);
  for (int mb = 0; mb < world_.num_multibodies(); ++mb) {
    const mbd::Model& m = world_.model(mb);
    for (int j = 0; j < m.num_bodies(); ++j) {
      if (m.joint_nq(j) != 1) continue;
      col(m.joint_name(j) + ".q");
      col(m.joint_name(j) + ".v");
      v.push_back(world_.joint_position(mb, j));
      v.push_back(world_.joint_velocity(mb, j));
    }
    for (int j = 0; j < m.num_bodies(); ++j) {
      const mbd::BodyRef b{mb, j};
      const mbd::Vec3 p = world_.body_position(b);
      const mbd::Vec3 e = world_.body_euler_angles(b);
      for (const char* c : {".x", ".y", ".z", ".roll", ".pitch", ".yaw"}) col(m.body_name(j) + c);
      v.insert(v.end(), {p.x(), p.y(), p.z(), e.x(), e.y(), e.z()});
    }
  }
  for (const auto& [name, w] : wire_list_) {
    for (const char* c : {".length", ".span", ".tension", ".slack"}) col(name + c);
    v.insert(v.end(), {w->unstretched_length(t), w->length(), w->total_tension(), w->slack() ? 1.0 : 0.0});
  }
  for (const env::WaveProbe& p : doc_.sea.probes) {
    col(p.name + ".elevation");
    v.push_back(environment_.sea.waves ? environment_.sea.waves->elevation(p.x, p.y, t) : 0.0);
  }
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    col(actions_[i].ir->id + ".state");
    const auto* actor = runner_ ? runner_->elements().actors[i] : nullptr;
    v.push_back(static_cast<double>(actor ? actor->phase() : scenario::ActorPhase::kReady));
  }
  // CSV: the same row, actor phases by name.
  if (header) {
    for (std::size_t c = 0; c < columns_.size(); ++c) csv_ << (c ? "," : "") << columns_[c];
    csv_ << "\n";
  }
  const std::size_t n_state = actions_.size();
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    const double x = v[row_start + c];
    csv_ << (c ? "," : "");
    if (c + n_state >= columns_.size()) {
      csv_ << scenario::to_string(static_cast<scenario::ActorPhase>(static_cast<int>(x)));
    } else {
      csv_ << fmt(x);
    }
  }
  csv_ << "\n";
}

RunResult WorldHost::run(const RunOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  RunResult res;
  res.wires.resize(wire_list_.size());
  for (std::size_t i = 0; i < wire_list_.size(); ++i) res.wires[i].name = wire_list_[i].first;
  plan_.record_interval = o.record_interval;
  scenario::Runner runner(plan_, *this);
  runner_ = &runner;

  // Event log: every phase change of every actor.
  runner.simulator().set_trace([this](const devs::TraceRecord& r) {
    if (r.kind == devs::TraceRecord::Kind::kOutput) return;
    const auto* actor = dynamic_cast<const scenario::Actor*>(r.model);
    if (actor == nullptr) return;
    auto& last = phases_[static_cast<std::size_t>(actor->index())];
    if (actor->phase() == last) return;
    events_ << "{\"t\":" << fmt(r.time) << ",\"actor\":\"" << actor->name() << "\",\"from\":\""
            << scenario::to_string(last) << "\",\"to\":\"" << scenario::to_string(actor->phase()) << "\"}\n";
    last = actor->phase();
  });

  // Wire maxima after every advance (every step of a fixed-step method).
  auto track = [&res, this](double t) {
    for (std::size_t i = 0; i < wire_list_.size(); ++i) {
      const double T = wire_list_[i].second->total_tension();
      if (T > res.wires[i].max_tension) {
        res.wires[i].max_tension = T;
        res.wires[i].time_of_max = t;
      }
    }
  };
  track_ = track;

  runner.start();
  const double slice = 1.0;
  auto last_progress = Clock::now();
  try {
    for (;;) {
      const double target = std::min(o.until, runner.time() + slice);
      const scenario::Runner::End end = runner.run(target);
      if (end == scenario::Runner::End::kUntil && target < o.until) {
        if (o.interrupt && o.interrupt->load()) {
          runner.stop();
          runner.run(runner.time());
          res.end_reason = "interrupted (Ctrl-C)";
          break;
        }
        if (o.progress && Clock::now() - last_progress > std::chrono::milliseconds(500)) {
          last_progress = Clock::now();
          std::size_t done = 0;
          for (const auto& a : actions_) done += a.result.outcome == ActionOutcome::kDone || a.result.outcome == ActionOutcome::kInterrupted;
          const double wall = std::chrono::duration<double>(last_progress - wall0).count();
          std::fprintf(stderr, "\r  t = %.1f s   actions %zu/%zu ended   %.0fx real time   ", runner.time(), done,
                       actions_.size(), runner.time() / std::max(wall, 1e-9));
        }
        continue;
      }
      res.end_reason = end == scenario::Runner::End::kUntil ? "end time reached (--until)" : scenario::Runner::to_string(end);
      break;
    }
  } catch (const std::exception& e) {
    res.ok = false;
    res.error = e.what();
    res.end_reason = "failed";
  }
  if (o.progress) std::fprintf(stderr, "\r%70s\r", "");
  res.end_time = runner.time();
  // The final state, unless the last sample was taken at the end already.
  if (samples_ > 0 && integrator_->time() > last_sample_ && res.ok) record(integrator_->time());
  for (const ActionState& a : actions_) res.actions.push_back(a.result);
  const auto& st = integrator_->stats();
  res.integrator_steps = static_cast<std::uint64_t>(st.steps);
  res.rhs_evaluations = static_cast<std::uint64_t>(st.rhs_evaluations);
  res.devs_events = runner.simulator().statistics().events;
  res.devs_transitions = runner.simulator().statistics().transitions.total();
  res.samples = samples_;
  res.wall_seconds = std::chrono::duration<double>(Clock::now() - wall0).count();
  runner_ = nullptr;

  if (!o.output_dir.empty()) {
    fs::create_directories(o.output_dir);
    write_file_atomically((fs::path(o.output_dir) / "timeseries.csv").string(), csv_.str());
    write_file_atomically((fs::path(o.output_dir) / "events.jsonl").string(), events_.str());
    if (o.hdf5 || values_.size() > o.hdf5_threshold) {
      write_timeseries_hdf5((fs::path(o.output_dir) / "timeseries.h5").string(), columns_, values_);
    }
    nlohmann::ordered_json j;
    j["end_reason"] = res.end_reason;
    j["ok"] = res.ok;
    if (!res.ok) j["error"] = res.error;
    j["end_time"] = res.end_time;
    j["actions"] = nlohmann::ordered_json::array();
    for (const ActionResult& a : res.actions) {
      nlohmann::ordered_json x;
      x["id"] = a.id;
      x["title"] = a.title;
      x["outcome"] = scenario::to_string(a.outcome);
      x["start"] = a.start >= 0 ? nlohmann::ordered_json(a.start) : nlohmann::ordered_json(nullptr);
      x["end"] = a.end >= 0 ? nlohmann::ordered_json(a.end) : nlohmann::ordered_json(nullptr);
      j["actions"].push_back(x);
    }
    j["wires"] = nlohmann::ordered_json::array();
    for (const WireResult& w : res.wires) {
      j["wires"].push_back({{"name", w.name}, {"max_tension", w.max_tension}, {"time_of_max", w.time_of_max}});
    }
    j["statistics"] = {{"integrator", integrator_->name()},
                       {"integrator_steps", res.integrator_steps},
                       {"rhs_evaluations", res.rhs_evaluations},
                       {"devs_transitions", res.devs_transitions},
                       {"devs_events", res.devs_events},
                       {"samples", res.samples}};
    write_file_atomically((fs::path(o.output_dir) / "summary.json").string(), j.dump(2) + "\n");
    nlohmann::ordered_json timing;
    timing["wall_seconds"] = res.wall_seconds;
    timing["scenario_seconds"] = res.end_time;
    timing["speed_vs_real_time"] = res.wall_seconds > 0 ? res.end_time / res.wall_seconds : 0.0;
    // Where the time went: integrating the World (dynamics, event location), sampling the
    // time series, and the rest — the DEVS kernel, the scenario's models and the host.
    timing["profile"] = {{"dynamics_seconds", dynamics_seconds_},
                         {"recording_seconds", recording_seconds_},
                         {"devs_and_scenario_seconds", res.wall_seconds - dynamics_seconds_ - recording_seconds_}};
    write_file_atomically((fs::path(o.output_dir) / "timing.json").string(), timing.dump(2) + "\n");
  }
  return res;
}

// ============================================================== Simulation

Simulation::Simulation(const dsl::Document& doc, const dsl::SourceSet* sources, const Factories& factories)
    : doc_(doc), sources_(sources), factories_(factories), host_(std::make_unique<WorldHost>(doc, sources, factories)) {}
void Simulation::reset() {
  host_.reset();  // behaviours and force elements go before their factories' next objects
  host_ = std::make_unique<WorldHost>(doc_, sources_, factories_);
}
Simulation::~Simulation() = default;
RunResult Simulation::run(const RunOptions& options) { return host_->run(options); }
mbd::World& Simulation::world() { return host_->world(); }
const scenario::ScenarioPlan& Simulation::plan() const { return host_->plan(); }

}  // namespace scn::runtime
