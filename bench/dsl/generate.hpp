#pragma once
// Generates a lint-clean scenario of `n` actions over 50 joints and 50 wires: each target's
// actions run one after another (up and back), every tenth also waits for its neighbour.
#include <sstream>
#include <string>

namespace scn::bench {

inline std::string generate_scenario(int n) {
  constexpr int k = 100;  // targets: 50 joints, 50 wires
  std::ostringstream s;
  s << "import std.units\nparam luff = 1 deg/min\nparam hoist = 0.5 m/min\n";
  s << "body Ground { fixed = true";
  for (int t = 0; t < k / 2; ++t) s << "  point p" << t << " = [" << t << ", 0, 20] m";
  s << " }\n";
  for (int t = 0; t < k / 2; ++t) {
    s << "body L" << t << " { mass = 2 t  shape = box(10 m, 1 m, 1 m)  point tip = [10, 0, 0] m }\n";
    s << "joint J" << t << " { kind = revolute  parent = Ground  child = L" << t
      << "  axis = [0, 1, 0]  limits = [0 deg, 90 deg] }\n";
    s << "wire W" << t << " { from = Ground.p" << t << "  to = L" << t << ".tip  length = 15 m  EA = 200 MN }\n";
  }
  s << "init {";
  for (int t = 0; t < k / 2; ++t) s << " J" << t << ".angle = 10 deg";
  s << " }\n";
  for (int a = 0; a < n; ++a) {
    const int target = a % k;
    const int round = a / k;
    s << "action A" << a << " {\n  start ";
    if (a < k) s << "at 0 min";
    else s << "after A" << a - k;
    if (a >= k && a % 10 == 0) s << " & A" << a - 1;
    s << "\n  interval 1 min\n";
    if (target < k / 2) {
      const int j = target;
      if (round % 2 == 0) s << "  do joint J" << j << " rate = luff\n  until J" << j << ".angle reaches 20 deg\n";
      else s << "  do joint J" << j << " rate = -luff\n  until J" << j << ".angle reaches 10 deg\n";
    } else {
      const int w = target - k / 2;
      if (round % 2 == 0) s << "  do wire W" << w << " rate = -hoist\n  until W" << w << ".length reaches 10 m\n";
      else s << "  do wire W" << w << " rate = hoist\n  until W" << w << ".length reaches 15 m\n";
    }
    s << "}\n";
  }
  s << "stop when all done or time > 1000 h\n";
  return s.str();
}

}  // namespace scn::bench
