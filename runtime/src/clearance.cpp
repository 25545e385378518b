#include "clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scn::runtime {

double half_extent(const mbd::Shape& s, const mbd::Mat3& R, const mbd::Vec3& n) {
  switch (s.kind) {
    case mbd::Shape::Kind::box:
      return 0.5 * (s.size.x() * std::abs(R.col(0).dot(n)) + s.size.y() * std::abs(R.col(1).dot(n)) +
                    s.size.z() * std::abs(R.col(2).dot(n)));
    case mbd::Shape::Kind::cylinder: {  // radius size.x, length size.y along the body's z
      const double c = std::abs(R.col(2).dot(n));
      return 0.5 * s.size.y() * c + s.size.x() * std::sqrt(std::max(0.0, 1.0 - c * c));
    }
    case mbd::Shape::Kind::sphere: return s.size.x();
    case mbd::Shape::Kind::none: break;
  }
  return 0.0;
}

double distance_lower_bound(const mbd::World& w, const Solid& a, const Solid& b) {
  const mbd::Mat3 Ra = w.body_rotation(a.body), Rb = w.body_rotation(b.body);
  const mbd::Vec3 ca = w.point_position(a.body, a.shape.centre), cb = w.point_position(b.body, b.shape.centre);
  const mbd::Vec3 d = cb - ca;
  double best = -std::numeric_limits<double>::infinity();
  auto axis = [&](mbd::Vec3 n) {
    const double len = n.norm();
    if (len < 1e-9) return;
    n /= len;
    best = std::max(best, std::abs(d.dot(n)) - half_extent(a.shape, Ra, n) - half_extent(b.shape, Rb, n));
  };
  for (int i = 0; i < 3; ++i) {
    axis(Ra.col(i));
    axis(Rb.col(i));
    for (int j = 0; j < 3; ++j) axis(Ra.col(i).cross(Rb.col(j)));
  }
  axis(d);
  if (best == -std::numeric_limits<double>::infinity()) best = -(half_extent(a.shape, Ra, mbd::Vec3::UnitZ()) + half_extent(b.shape, Rb, mbd::Vec3::UnitZ()));
  return best;
}

}  // namespace scn::runtime
