#include "plant.hpp"

#include <algorithm>

#include <Eigen/Geometry>

#include "scn/env/spec.hpp"
#include "scn/runtime/compile.hpp"

namespace scn::runtime {

Plant::Plant(const RunSpec& spec, const Factories& factories) : spec_(spec) {
  build_bodies(spec);
  build_wires(spec);
  build_modules(spec, factories);
  build_initial_state(spec);
}

void Plant::build_bodies(const RunSpec& spec) {
  auto add = [&](const mbd::MultibodySpec& s, const Origin& origin, bool weld) {
    try {
      const int mb = world.add_multibody(mbd::Model(s));
      const mbd::Model& model = world.model(mb);
      for (int i = 0; i < model.num_bodies(); ++i) {
        plugin::Target body;
        body.kind = plugin::TargetKind::body;
        body.name = model.body_name(i);
        body.multibody = mb;
        body.body = mbd::BodyRef{mb, i};
        entities[body.name] = body;
        if (weld) continue;  // the weld of a fixed body is no joint of the model
        plugin::Target joint;
        joint.kind = plugin::TargetKind::joint;
        joint.name = model.joint_name(i);
        joint.multibody = mb;
        joint.joint = i;
        entities[joint.name] = joint;
      }
    } catch (const std::exception& e) {
      throw CompileError(origin + "multibody '" + s.name + "': " + e.what());
    }
  };
  for (std::size_t i = 0; i < spec.multibodies.size(); ++i) add(spec.multibodies[i], spec.multibody_origins[i], false);
  // A fixed body is a body welded to the ground at its placement, so that modules and
  // observables see its pose and shape. It has no coordinates: its mass takes no part.
  for (const FixedBodySpec& f : spec.fixed_bodies) {
    mbd::MultibodySpec s;
    s.name = f.name;
    mbd::BodySpec b;
    b.name = f.name;
    b.mass = 1.0;
    b.inertia = mbd::Mat3::Identity();
    b.shape = f.shape;
    s.bodies.push_back(b);
    mbd::JointSpec j;
    j.name = f.name + "_weld";
    j.type = mbd::JointType::fixed;
    j.child = f.name;
    j.parent_frame = f.placement;
    s.joints.push_back(j);
    add(s, f.origin, true);
    fixed_bodies.push_back(f.name);
  }
}

std::pair<mbd::BodyRef, mbd::Vec3> Plant::body_point(const std::string& body, const std::string& point,
                                                     const Origin& origin) const {
  const auto it = entities.find(body);
  if (it == entities.end() || it->second.kind != plugin::TargetKind::body)
    throw CompileError(origin + "unknown body '" + body + "'");
  if (point.empty()) return {it->second.body, mbd::Vec3::Zero()};
  if (const auto p = spec_.points.find(body); p != spec_.points.end()) {
    for (const auto& [name, position] : p->second)
      if (name == point) return {it->second.body, position};
  }
  throw CompileError(origin + "body '" + body + "' has no point '" + point + "'");
}

std::pair<std::string, std::string> Plant::split_body_point(const std::string& dotted) const {
  // The body's own name may be dotted (an instance's `FC.hull`): the longest prefix that
  // names a body, then the point (`FC.hull.fl_fwd_port`).
  for (std::size_t end = dotted.size(); end != std::string::npos && end > 0; end = dotted.rfind('.', end - 1)) {
    const auto it = entities.find(dotted.substr(0, end));
    if (it != entities.end() && it->second.kind == plugin::TargetKind::body)
      return {dotted.substr(0, end), end < dotted.size() ? dotted.substr(end + 1) : std::string()};
  }
  const auto dot = dotted.find('.');
  return {dotted.substr(0, dot), dot == std::string::npos ? std::string() : dotted.substr(dot + 1)};
}

plugin::PointRef Plant::point_ref(const std::string& dotted, const Origin& origin) const {
  const auto [body, point] = split_body_point(dotted);
  const auto [b, p] = body_point(body, point, origin);
  return plugin::PointRef{b, {p.x(), p.y(), p.z()}};
}

plugin::Settings Plant::resolve(const SettingsSpec& s, const Origin& origin) const {
  plugin::Settings out = s.values;
  for (const std::string& name : s.references) {
    plugin::Settings::Value v = out.get(name);
    const std::string body = split_body_point(v.text).first;
    if (const auto it = entities.find(body); it != entities.end() && it->second.kind == plugin::TargetKind::body) {
      v.point = point_ref(v.text, origin);
      v.body = v.point.body;
    }  // else: 'ground' or a module instance, read by name
    out.set(name, v);
  }
  return out;
}

plugin::Target Plant::target(const std::string& name, plugin::TargetKind kind, const Origin& origin) const {
  plugin::Target t;
  t.kind = kind;
  t.name = name;
  if (kind == plugin::TargetKind::none || name.empty()) return t;
  const auto it = entities.find(name);
  if (it == entities.end() || it->second.kind != kind)
    throw CompileError(origin + "'" + name + "' is not a " + plugin::to_string(kind) + " of the model");
  return it->second;
}

void Plant::build_wires(const RunSpec& spec) {
  for (const WireSpec& w : spec.wires) {
    const mbd::BodyRef ba = body_point(w.a.body, "", w.origin).first;
    const mbd::BodyRef bb = body_point(w.b.body, "", w.origin).first;
    try {
      auto& wire = world.add_force(std::make_unique<mbd::Wire>(w.name, world, ba, w.a.position, bb, w.b.position, w.params));
      wires.emplace_back(w.name, &wire);
      plugin::Target t;
      t.kind = plugin::TargetKind::wire;
      t.name = w.name;
      t.wire = &wire;
      entities[w.name] = t;
    } catch (const std::exception& e) {
      throw CompileError(w.origin + "wire '" + w.name + "': " + e.what());
    }
  }
}

void Plant::build_modules(const RunSpec& spec, const Factories& factories) {
  try {  // the sea and air of the scenario (wave and wind fields), with the model's gravity
    environment = env::build_environment(spec.sea, spec.air, spec.gravity.norm());
  } catch (const std::exception& e) {
    throw CompileError(spec.environment_origin + e.what());
  }
  bool has_gravity = false;
  for (const ModuleSpec& m : spec.modules) {
    const plugin::Target t = target(m.target, m.target_kind, m.origin);
    plugin::Settings s = resolve(m.settings, m.origin);
    if (m.kind == "gravity") {
      has_gravity = true;
      if (!s.has("g")) {  // the model's gravity is the module's default
        plugin::Settings::Value g;
        g.kind = plugin::ValueKind::vector3;
        g.vector = {spec.gravity.x(), spec.gravity.y(), spec.gravity.z()};
        s.set("g", g);
      }
    }
    std::unique_ptr<mbd::ForceElement> element;
    try {
      if (!factories.force) throw std::runtime_error("no force-module factory (plug-ins not loaded)");
      element = factories.force(m.kind, world, m.name, t, s, environment);
    } catch (const std::exception& e) {
      throw CompileError(m.origin + "force module '" + m.name + "' of kind '" + m.kind + "': " + e.what());
    }
    if (!element) throw CompileError(m.origin + "unknown force module kind '" + m.kind + "'");
    modules[m.name] = world.num_forces();
    world.add_force(std::move(element));
  }
  if (!has_gravity && spec.gravity.squaredNorm() > 0) world.add_force(std::make_unique<mbd::Gravity>(spec.gravity));
}

void Plant::build_initial_state(const RunSpec& spec) {
  x0 = world.initial_state();
  for (const JointInit& js : spec.joint_init) {
    const auto it = entities.find(js.joint);
    if (it == entities.end() || it->second.kind != plugin::TargetKind::joint)
      throw CompileError(js.origin + "init: '" + js.joint + "' is not a joint");
    const mbd::Model& model = world.model(it->second.multibody);
    if (model.joint_nq(it->second.joint) != 1)
      throw CompileError(js.origin + "init: joint '" + js.joint + "' has more than one coordinate");
    if (js.position) world.set_joint_position(x0, it->second.multibody, it->second.joint, mbd::VecX::Constant(1, *js.position));
    if (js.velocity) world.set_joint_velocity(x0, it->second.multibody, it->second.joint, mbd::VecX::Constant(1, *js.velocity));
  }
  for (const BodyInit& bp : spec.body_init) {
    const auto it = entities.find(bp.body);
    if (it == entities.end() || it->second.kind != plugin::TargetKind::body)
      throw CompileError(bp.origin + "init: unknown body '" + bp.body + "'");
    const mbd::BodyRef b = it->second.body;
    const mbd::Model& model = world.model(b.multibody);
    if (model.joint_type(b.body) != mbd::JointType::free)
      throw CompileError(bp.origin + "init: body '" + bp.body +
                         "' is not floating (its pose follows from its joints; set the joint positions instead)");
    const mbd::Mat3 R = mbd::rotation_from_euler_zyx(bp.rpy);
    const Eigen::Quaterniond q(R);
    mbd::VecX pose(7);
    pose << bp.position.x(), bp.position.y(), bp.position.z(), q.w(), q.x(), q.y(), q.z();
    world.set_joint_position(x0, b.multibody, b.body, pose);
    mbd::VecX vel = mbd::VecX::Zero(6);
    vel.tail<3>() = R.transpose() * bp.velocity;  // v = (ω, v_o) in the child frame
    world.set_joint_velocity(x0, b.multibody, b.body, vel);
  }
  for (const WireInit& ws : spec.wire_init) {
    const auto it = entities.find(ws.wire);
    if (it == entities.end() || it->second.kind != plugin::TargetKind::wire)
      throw CompileError(ws.origin + "init: unknown wire '" + ws.wire + "'");
    wire_lengths0.emplace_back(it->second.wire, ws.length);
  }
  if (spec.statics) hang_unplaced_bodies(spec);
  restore_initial_state();
}

void Plant::hang_unplaced_bodies(const RunSpec& spec) {
  auto floating_unplaced = [&](const std::string& body) {
    const auto it = entities.find(body);
    if (it == entities.end() || it->second.kind != plugin::TargetKind::body || it->second.body.is_ground()) return false;
    const mbd::BodyRef b = it->second.body;
    if (world.model(b.multibody).joint_type(b.body) != mbd::JointType::free) return false;
    // A body something else carries (a contact, a support, the water) is not guessed hanging.
    for (const ModuleSpec& m : spec.modules)
      if (m.target == body && m.kind != "damper") return false;
    return std::none_of(spec.body_init.begin(), spec.body_init.end(), [&](const BodyInit& i) { return i.body == body; });
  };
  std::vector<std::string> placed;
  for (const WireSpec& w : spec.wires) {
    for (const auto& [load, top] : {std::pair{&w.b, &w.a}, std::pair{&w.a, &w.b}}) {
      if (!floating_unplaced(load->body) || floating_unplaced(top->body)) continue;
      if (std::find(placed.begin(), placed.end(), load->body) != placed.end()) continue;
      world.update(0.0, x0);  // the other end's pose from the joints and the bodies placed so far
      const mbd::Vec3 p_top = world.point_position(body_point(top->body, "", w.origin).first, top->position);
      double L0 = w.params.L0;
      for (const WireInit& ws : spec.wire_init)
        if (ws.wire == w.name) L0 = ws.length;
      const mbd::Vec3 origin = p_top - mbd::Vec3(0, 0, L0) - load->position;  // upright: the point straight below
      const mbd::BodyRef b = entities.at(load->body).body;
      mbd::VecX pose(7);
      pose << origin.x(), origin.y(), origin.z(), 1, 0, 0, 0;
      world.set_joint_position(x0, b.multibody, b.body, pose);
      placed.push_back(load->body);
    }
  }
}

void Plant::restore_initial_state() {
  for (const auto& [name, w] : wires) w->set_unstretched_length(w->params().L0, 0.0);
  for (const auto& [w, L] : wire_lengths0) w->set_unstretched_length(L, 0.0);
  for (const auto& [name, w] : wires) w->set_pay_rate(0.0, 0.0);
  world.update(0.0, x0);
}

}  // namespace scn::runtime
