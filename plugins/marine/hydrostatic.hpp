#pragma once
// The hydrostatic module's linear restoring coefficients (mode = linear), computed from the hull.
//
// Reference: the hull upright (no roll, pitch) with its keel `draft` below the still-water
// level. O is the point of the body on the still-water level above the body origin. With
// the waterplane integrals A_wp, ∫x dA, ∫y dA, ∫x² dA, ∫y² dA, ∫xy dA (about O) and the
// centre of buoyancy B = (x_B, y_B, z_B) relative to O (WAMIT's convention, the hydrostatic
// part only; the weight's −m g z_G comes from the gravity module):
//   C33 = ρ g A_wp            C34 = ρ g ∫y dA          C35 = −ρ g ∫x dA
//   C44 = ρ g (∫y² dA + ∇ z_B)  C55 = ρ g (∫x² dA + ∇ z_B)  C45 = −ρ g ∫xy dA
// so that, for heave ζ of O, roll φ and pitch θ, the wrench about O in axes turned with the
// body's yaw is F_z = ρ g ∇ − C33 ζ − C34 φ − C35 θ, M_x = ρ g ∇ y_B − C43 ζ − C44 φ − C45 θ,
// M_y = −ρ g ∇ x_B − C53 ζ − C54 φ − C55 θ. With the weight, GM_t = C44_total / (ρ g ∇).
#include "hull.hpp"

namespace scn::plugins::marine {

struct Restoring {
  double volume = 0;              ///< ∇ at the reference draft (m³)
  Vec3 centre = Vec3::Zero();     ///< centre of buoyancy relative to O (m)
  double waterplane_area = 0;     ///< A_wp (m²)
  double o_height = 0;            ///< z of O in the body's user frame (keel + draft) (m)
  double c33 = 0, c34 = 0, c35 = 0, c44 = 0, c45 = 0, c55 = 0;  ///< N/m, N, N·m/rad
};

/// Restoring coefficients of `hull` at `draft` (m, from its keel) in water of density `rho`
/// (kg/m³) under gravity `g` (m/s²).
Restoring restoring(const Hull& hull, double draft, double rho, double g);

}  // namespace scn::plugins::marine
