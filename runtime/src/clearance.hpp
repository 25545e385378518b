#pragma once
// Clearance between two bodies' shapes, for the verdict's clearance check.
#include <scn/mbd/world.hpp>

namespace scn::runtime {

/// A body's shape in the world at the current state.
struct Solid {
  mbd::BodyRef body;
  mbd::Shape shape;
};

/// Half the extent of the shape's projection on the unit axis n (its support function).
double half_extent(const mbd::Shape& s, const mbd::Mat3& R, const mbd::Vec3& n);

/// A lower bound of the distance between two shapes (m; negative: they overlap): the largest
/// gap between their projections on the candidate separating axes — both shapes' axes, their
/// nine cross products and the centre line. Exact for face-to-face and edge-to-edge
/// approaches of boxes; never larger than the true distance (a projection does not lengthen).
double distance_lower_bound(const mbd::World& w, const Solid& a, const Solid& b);

}  // namespace scn::runtime
