#pragma once
// model.json: what a results folder needs to draw the run — the bodies' shapes and points,
// the wires' end points, and the actor graph (each action's trigger, each guard's
// interrupts). Plain data in, one JSON text out; `scn report` reads it (docs/report.md).
//
//   bodies  [{name, fixed, shape: {kind: box|cylinder|sphere|none, size: [m,m,m]},
//             center: [m] (the shape's centre in body axes, the COM), pose (fixed bodies),
//             points: {name: [x,y,z] m}}]
//   joints  [{name, kind: revolute|prismatic|fixed|spherical|free, parent, child}]
//   wires   [{name, a: {body, point, position: [m]}, b: {…}, parts}]
//   actions [{id, title, kind, target, interval: s, trigger}]
//           trigger = {kind: time, time: s} | {kind: action|guard, ref} | {kind: all|any, args}
//   guards  [{id, hold: s, interrupts: [action ids]}]
#include <array>
#include <string>
#include <vector>

#include "scn/dsl/ir.hpp"

namespace scn::runtime {

struct ModelShape {
  std::string kind = "none";          // box | cylinder | sphere | none
  std::array<double, 3> size{0, 0, 0};  // box: x, y, z; cylinder: r, r, length (z); sphere: r [m]
};

struct ModelBody {
  std::string name;
  bool fixed = false;
  ModelShape shape;                     // the display shape when given, else the mass shape
  std::array<double, 3> center{0, 0, 0};  // shape centre in body axes [m]
  std::array<double, 3> position{0, 0, 0}, rpy{0, 0, 0};  // pose of a fixed body [m], [rad] (z-y'-x'')
  std::vector<std::pair<std::string, std::array<double, 3>>> points;  // body axes [m]
};

struct ModelJoint {
  std::string name, kind, parent, child;
};

struct ModelWireEnd {
  std::string body, point;
  std::array<double, 3> position{0, 0, 0};  // the point in the body's axes [m]
};

struct ModelWire {
  std::string name;
  ModelWireEnd a, b;
  int parts = 1;
};

struct ModelTrigger {
  std::string kind = "time";            // time | action | guard | all | any
  double time = 0;                      // [s], kind time
  std::string ref;                      // action or guard id
  std::vector<ModelTrigger> args;       // all | any
};

struct ModelAction {
  std::string id, title, kind, target;
  double interval = 0;                  // [s]
  ModelTrigger trigger;
};

struct ModelGuard {
  std::string id;
  double hold = 0;                      // [s]
  std::vector<std::string> interrupts;
};

struct ModelDescription {
  std::vector<ModelBody> bodies;
  std::vector<ModelJoint> joints;
  std::vector<ModelWire> wires;
  std::vector<ModelAction> actions;
  std::vector<ModelGuard> guards;
};

/// The drawing model of a checked document.
ModelDescription describe_model(const dsl::Document& doc);
/// model.json text (ends with a newline).
std::string model_json(const ModelDescription& model);
/// Writes <dir>/model.json atomically.
void write_model_json(const std::string& dir, const ModelDescription& model);

}  // namespace scn::runtime
