// Lubrication: the sub-grid lubrication correction of the DEM-LBM (Nguyen and Ladd 2002, Phys.
// Rev. E 66:046708), in lattice units, as a pure function of the sphere states so that any LBM
// kernel can call it after its momentum exchange.
//
// Why. The lattice resolves the squeeze flow in a gap only while the gap holds fluid nodes; below
// about one lattice spacing the resolved force stops growing while the true force grows as 1/h.
// Nguyen and Ladd add only the part the lattice misses: the lubrication asymptote minus its value
// at a cut-off gap h_c, so the total force is continuous at h_c (the correction is zero there).
//
// Form (force on sphere 1 of a pair; n the unit vector from 1 to 2, gap h = |x2 - x1| - a1 - a2,
// V = (v2 + w2 x (-a2 n)) - (v1 + w1 x (a1 n)) the relative surface velocity at the gap,
// V_n = (V . n) n, V_t = V - V_n; mu the lattice dynamic viscosity rho nu_lu with rho = 1):
//   normal      F_n = 6 pi mu a*^2 (1/h - 1/h_c,n) V_n,   a* = a1 a2 / (a1 + a2),  h < h_c,n
//               (Brenner 1961, Cox and Brenner 1967: the leading squeeze term; equal spheres
//               6 pi mu a^2/4, a sphere at a plane wall, a2 -> infinity: 6 pi mu a^2);
//   tangential  F_t = 6 pi mu a1 g2(beta) ln(h_c,t / h) V_t,  beta = a2 / a1,
//               g2 = 4 beta (2 + beta + 2 beta^2) / (15 (1 + beta)^3),               h < h_c,t
//               (Jeffrey and Onishi 1984, J. Fluid Mech. 139:261, the ln term of Y^A_11; a1 g2(beta)
//               is symmetric in the pair; equal spheres 1/6, plane wall 8/15), acting at the gap, so
//               each sphere also gets the torque (a_k n_k) x F_t.
//   The rotation-only ln terms (Y^B, Y^C of Jeffrey and Onishi) are not included: the surface
//   velocity above carries rotation into F_t, the couple of counter-rotation does not.
//   Cut-offs (lattice spacings): h_c,n = 2/3 and h_c,t = 1/2 by default (Nguyen and Ladd 2002
//   [MEM]: the resolved normal force follows the asymptote down to about 2/3 of a spacing with
//   bounce-back). The gap is floored at h_min = minGapFraction a* (surface roughness), so 1/h stays
//   finite as h -> 0. Overlapping pairs (h <= 0, in contact) get no lubrication: the DEM contact law
//   acts there, and a held force C V with the contact's vibration velocity V pumped energy into the
//   periodic cell (it diverged within 30 LBM steps with lubrication on overlapping pairs).
//   No-slip walls of the lattice (the half-way planes of non-periodic axes) are spheres of
//   infinite radius and mass at rest.
//
// Time integration. The correction is computed once per LBM step from the velocities at its start
// and held while the DEM sub-cycles that step. Explicitly a held damping force C V overshoots (the
// relative velocity changes sign) when C dt / m_red > 1, which happens for any dt as h -> 0. So each
// pair is integrated implicitly (backward Euler of dV/dt = -C V / m_red over the LBM step dt):
// F = C V / (1 + C dt / m_red), 1 / m_red = 1/m1 + 1/m2 (1/m = 0 for a wall or an unknown mass).
// The impulse of one step then never exceeds m_red |V|, the one that stops the relative motion.
// Pairs are implicit one at a time (the others held), not the coupled system of Nguyen and Ladd.
#pragma once

#include "dem/Vec3.hpp"

#include <array>
#include <span>
#include <vector>

namespace lbm {

struct LubricationConfig {
  bool enabled = true;
  double normalCutoff = 2.0 / 3.0;   // h_c,n, lattice spacings
  double tangentialCutoff = 0.5;     // h_c,t, lattice spacings
  double minGapFraction = 0.01;      // h_min / a*
  double viscosity = 0.0;            // mu, lattice units (rho nu_lu, rho = 1)
  std::array<int, 3> cells{0, 0, 0}; // lattice nodes per axis (periodic period, or wall layers)
  std::array<bool, 3> periodic{true, true, true};
};

struct LubricationSphere {
  dem::Vec3 centre;          // lattice coordinates
  double radius = 0.0;       // lu
  dem::Vec3 velocity;        // lu per step
  dem::Vec3 angularVelocity; // rad per step
  double mass = 0.0;         // lattice mass units (rho = 1 per cell); <= 0: infinite (explicit)
};

// What the correction did in one call (reported by LbmFluidModel).
struct LubricationStats {
  long long pairs = 0;  // pairs (and sphere-wall pairs) inside a cut-off
  double minGap = 1e30; // smallest gap seen (lu), before the floor
};

// The two coefficients C of F = C V for one pair at gap h (lu); a2 <= 0 means a plane wall.
double normalLubricationCoefficient(double a1, double a2, double h, const LubricationConfig& c);
double tangentialLubricationCoefficient(double a1, double a2, double h, const LubricationConfig& c);

// Force on sphere 1 from sphere 2 (or a wall, s2.radius <= 0, n pointing from 1 to the wall) at
// gap h along the unit vector n, with the implicit factor over a step of dt; torques on both.
struct PairLubrication {
  dem::Vec3 force1, torque1, torque2;
};
PairLubrication pairLubrication(const LubricationSphere& s1, const LubricationSphere& s2, const dem::Vec3& n,
                                double h, double dt, const LubricationConfig& c);

// Adds the correction of every sphere pair and sphere-wall pair within the cut-offs to force and
// torque (lattice units, one LBM step dt = 1). Pairs are found with a cell list.
LubricationStats addLubrication(std::span<const LubricationSphere> spheres, const LubricationConfig& c,
                                std::span<dem::Vec3> force, std::span<dem::Vec3> torque);

} // namespace lbm
