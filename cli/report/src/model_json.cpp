// model.json: bodies, wires and the actor graph of a document, for `scn report`.
#include "scn/report/model_json.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include <stdexcept>

#include "scn/io/files.hpp"

namespace scn::runtime {

namespace {

using Json = nlohmann::ordered_json;

ModelShape shape_of(const dsl::Shape& s) {
  ModelShape m;
  switch (s.kind) {
    case dsl::ShapeKind::box: m.kind = "box"; break;
    case dsl::ShapeKind::cylinder: m.kind = "cylinder"; break;
    case dsl::ShapeKind::sphere: m.kind = "sphere"; break;
    case dsl::ShapeKind::none: m.kind = "none"; break;
  }
  m.size = s.size;
  return m;
}

ModelTrigger trigger_of(const dsl::Trigger& t) {
  ModelTrigger m;
  switch (t.kind) {
    case dsl::Trigger::Kind::time: m.kind = "time"; break;
    case dsl::Trigger::Kind::action: m.kind = "action"; break;
    case dsl::Trigger::Kind::guard: m.kind = "guard"; break;
    case dsl::Trigger::Kind::all: m.kind = "all"; break;
    case dsl::Trigger::Kind::any: m.kind = "any"; break;
  }
  m.time = t.time;
  m.ref = t.ref;
  for (const dsl::Trigger& a : t.args) m.args.push_back(trigger_of(a));
  return m;
}

Json trigger_json(const ModelTrigger& t) {
  Json j;
  j["kind"] = t.kind;
  if (t.kind == "time") j["time"] = t.time;
  if (t.kind == "action" || t.kind == "guard") j["ref"] = t.ref;
  if (t.kind == "all" || t.kind == "any") {
    j["args"] = Json::array();
    for (const ModelTrigger& a : t.args) j["args"].push_back(trigger_json(a));
  }
  return j;
}

Json vec_json(const std::array<double, 3>& v) { return Json::array({v[0], v[1], v[2]}); }

}  // namespace

ModelDescription describe_model(const dsl::Document& doc) {
  ModelDescription d;
  const dsl::Model& m = doc.model;
  for (const dsl::Body& b : m.bodies) {
    ModelBody x;
    x.name = b.name;
    x.fixed = b.fixed;
    x.shape = shape_of(b.display.kind != dsl::ShapeKind::none ? b.display : b.shape);
    x.center = b.shape_centre;
    for (const dsl::BodyPose& p : m.init.bodies) {
      if (p.body == b.name) {
        x.position = p.pose.position;
        x.rpy = p.pose.rpy;
      }
    }
    for (const dsl::Point& p : b.points) x.points.emplace_back(p.name, p.position);
    d.bodies.push_back(std::move(x));
  }
  for (const dsl::Joint& jt : m.joints) d.joints.push_back(ModelJoint{jt.name, dsl::to_string(jt.kind), jt.parent, jt.child});
  auto end_of = [&m](const std::string& body, const std::string& point) {
    ModelWireEnd e{body, point, {0, 0, 0}};
    if (const dsl::Body* b = m.body(body)) {
      for (const dsl::Point& p : b->points) {
        if (p.name == point) e.position = p.position;
      }
    }
    return e;
  };
  for (const dsl::Wire& w : m.wires) {
    d.wires.push_back(ModelWire{w.name, end_of(w.from_body, w.from_point), end_of(w.to_body, w.to_point), w.parts});
  }
  for (const dsl::Action& a : doc.scenario.actions) {
    d.actions.push_back(ModelAction{a.id, a.title, a.actor_kind, a.target, a.interval, trigger_of(a.trigger)});
  }
  for (const dsl::Guard& g : doc.scenario.guards) d.guards.push_back(ModelGuard{g.id, g.hold, g.interrupts});
  return d;
}

std::string model_json(const ModelDescription& model) {
  Json j;
  j["bodies"] = Json::array();
  for (const ModelBody& b : model.bodies) {
    Json x;
    x["name"] = b.name;
    x["fixed"] = b.fixed;
    x["shape"] = {{"kind", b.shape.kind}, {"size", vec_json(b.shape.size)}};
    x["center"] = vec_json(b.center);
    if (b.fixed) x["pose"] = {{"position", vec_json(b.position)}, {"rpy", vec_json(b.rpy)}};
    x["points"] = Json::object();
    for (const auto& [name, p] : b.points) x["points"][name] = vec_json(p);
    j["bodies"].push_back(x);
  }
  j["joints"] = Json::array();
  for (const ModelJoint& jt : model.joints) {
    j["joints"].push_back({{"name", jt.name}, {"kind", jt.kind}, {"parent", jt.parent}, {"child", jt.child}});
  }
  j["wires"] = Json::array();
  for (const ModelWire& w : model.wires) {
    auto end = [](const ModelWireEnd& e) {
      return Json{{"body", e.body}, {"point", e.point}, {"position", vec_json(e.position)}};
    };
    j["wires"].push_back({{"name", w.name}, {"a", end(w.a)}, {"b", end(w.b)}, {"parts", w.parts}});
  }
  j["actions"] = Json::array();
  for (const ModelAction& a : model.actions) {
    j["actions"].push_back({{"id", a.id},
                            {"title", a.title},
                            {"kind", a.kind},
                            {"target", a.target},
                            {"interval", a.interval},
                            {"trigger", trigger_json(a.trigger)}});
  }
  j["guards"] = Json::array();
  for (const ModelGuard& g : model.guards) {
    j["guards"].push_back({{"id", g.id}, {"hold", g.hold}, {"interrupts", g.interrupts}});
  }
  return j.dump(2) + "\n";
}

void write_model_json(const std::string& dir, const ModelDescription& model) {
  std::filesystem::create_directories(dir);
  io::write_atomically((std::filesystem::path(dir) / "model.json").string(), model_json(model));
}

}  // namespace scn::runtime
