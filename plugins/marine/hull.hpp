#pragma once
// Closed triangulated hulls and their exact wetted-volume integrals (hydrostatic module).
//
// A hull is a closed, consistently oriented triangle mesh in the body's user frame (m),
// normals outward. Immersed under a surface z = η(x, y) (world, z up), each triangle is
// clipped to its wetted part (z ≤ η; η linear between vertices, so a horizontal plane is
// clipped exactly) and, with h = z − η ≤ 0 on the wetted surface S_w and n the outward normal:
//   displaced volume    ∇ = ∫_Sw h n_z dA                 (divergence theorem: the lid, where
//   first moments      ∫x dV = ∫_Sw x h n_z dA             h = 0, contributes nothing)
//                      ∫z dV = ∫_Sw h (z + η)/2 n_z dA
//   pressure force      F = ρ g ∫_Sw h n dA                (p = ρ g (η − z) pushes along −n)
//   moment about O      M = ρ g ∫_Sw (x − O) × n h dA
//   waterplane (flat η) A_wp = −∫_Sw n_z dA, ∫x dA = −∫_Sw x n_z dA, ∫x² dA = −∫_Sw x² n_z dA, …
// Every integrand is a product of two linear functions on each triangle, integrated exactly
// by ∫ f g dA = A/12 (Σ f_i g_i + Σ f_i Σ g_i). For a calm sea F = ρ g ∇ e_z through the
// centre of buoyancy: correct at any heel, past deck-edge immersion and bottom emergence.
#include <array>
#include <string>
#include <vector>

#include <scn/mbd/spatial.hpp>

namespace scn::plugins::marine {

using mbd::Mat3;
using mbd::Vec3;

struct Hull {
  std::vector<Vec3> vertices;                  ///< body user frame (m)
  std::vector<std::array<int, 3>> triangles;   ///< counter-clockwise seen from outside
  [[nodiscard]] double volume() const;         ///< enclosed volume (m³), > 0 when outward
  [[nodiscard]] double keel() const;           ///< lowest z of the hull in its own frame (m)
};

/// Box L × B × D (x, y, z sizes, m) centred at `centre`; faces split into panels no longer
/// than `panel` (m; 0: two triangles per face).
Hull box_hull(const Vec3& size, const Vec3& centre, double panel = 0.0);
/// Vertical cylinder (axis along z) of `radius` and `length` centred at `centre`, as a prism of
/// `segments` sides whose polygon has the circle's area (radius scaled by √(2π/(n sin(2π/n)))).
Hull cylinder_hull(double radius, double length, const Vec3& centre, int segments = 96, double panel = 0.0);
/// A closed mesh from an STL or OBJ file (through Assimp), coordinates times `scale`.
/// Throws std::runtime_error naming the file and what is wrong (unreadable, not closed).
Hull read_hull(const std::string& path, double scale = 1.0);
/// Throws std::runtime_error unless every edge is shared by exactly two triangles with
/// opposite directions; flips an inward-oriented mesh.
void check_closed(Hull& hull, const std::string& who);

/// Wetted-surface integrals (world axes, SI), about the reference point O.
struct Wetted {
  double volume = 0;           ///< ∇ (m³)
  Vec3 centre = Vec3::Zero();  ///< centre of buoyancy (world, m); O when dry
  Vec3 force = Vec3::Zero();   ///< pressure force (N)
  Vec3 moment = Vec3::Zero();  ///< about O (N·m)
  // Waterplane integrals (flat surface), coordinates relative to O: A, ∫x, ∫y, ∫x², ∫y², ∫xy.
  double area = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
};

/// World positions of the hull's vertices at pose (R, p) (user frame → world), into `world`.
void place(const Hull& hull, const Mat3& R, const Vec3& p, std::vector<Vec3>& world);
/// Integrates the placed hull (`world`, from place) under surface heights `eta` (world z of
/// the surface above each vertex, m), with ρ g = `rho_g` (N/m³), moments about O.
Wetted integrate(const Hull& hull, const std::vector<Vec3>& world, const std::vector<double>& eta, double rho_g,
                 const Vec3& O);

}  // namespace scn::plugins::marine
