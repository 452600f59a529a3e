// ContactLaws: the pure, per-contact formulas of the DEM engine and the material-pair constants
// they need. dem::Simulation's pair and wall kernels call these; the unit tests check them
// against closed forms.
//
// Conventions (one set, used everywhere; Tsuji-type damping, not the Yu-group c_n form):
// - Normal (Hertz): F_n = (4/3) E* sqrt(R*) delta^{3/2} = k_n delta with k_n = (4/3) E* sqrt(R* delta)
//   [MEM, Johnson 1985, Contact Mechanics, Eq. 4.22; physics.md §1].
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j;  R* = R_i R_j/(R_i + R_j);  m* = m_i m_j/(m_i + m_j).
// - Normal damping (Tsuji, Tanaka, Ishida 1992, Powder Technol. 71:239, in the form of the
//   LIGGGHTS/EDEM Hertz-Mindlin model [MEM]):
//   F_dn = -2 sqrt(5/6) |beta| sqrt(S_n m*) v_n,  S_n = 2 E* sqrt(R* delta),
//   beta = ln e / sqrt(ln^2 e + pi^2).
//   The damping grows like delta^{1/4}, so e does not depend on the impact speed; in normalised form
//   x'' = -x^{3/2} - sqrt(5) |beta| x^{1/4} x', whose numerical solution returns e to better than
//   1e-5 for e in [0.1, 0.95] (checked when this was written, and by the restitution unit test).
// - Tangential (Mindlin no-slip stiffness, incremental spring): F_t = -S_t delta_t - gamma_t v_t,
//   S_t = 8 G* sqrt(R* delta), 1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j,
//   gamma_t = 2 sqrt(5/6) |beta| sqrt(S_t m*) [MEM, Mindlin & Deresiewicz 1953; Di Renzo & Di Maio
//   2004, Chem. Eng. Sci. 59:525]. Coulomb: if |S_t delta_t| > mu_s |F_n| the spring is scaled to
//   the limit and F_t = mu_s |F_n| (sliding, no tangential damping), as in LIGGGHTS.
//   |F_n| is max(0, normal contact force (elastic + damping)), van der Waals excluded: near the end
//   of a damped impact the Tsuji force turns tensile, and a tensile force carries no friction.
// - Contact point: for a pair, the middle of the overlap (lever arms R_i - delta/2, R_j - delta/2,
//   used for the relative velocity and the torques), which makes the pair conserve angular momentum
//   exactly (with lever arms R_i, R_j the moments leave a residual delta n x F_t). Against a wall the
//   lever arm is R_i (the wall takes up angular momentum anyway; rigid-body theory uses R).
// - Rolling resistance (constant-torque, "CDT", Zhou et al. 1999 Physica A 269:536 with a
//   dimensionless mu_r as Scene.hpp states): M_r,i = -mu_r R* |F_n| w_hat, where w is the relative
//   rolling angular velocity (w_i - w_j) minus its component along n (twist is not rolling).
//   Why relative and not w_i (Yang 2000/Zhu 2007 use w_i): the relative form is objective (a rigid
//   rotation of a touching pair produces no torque) and M_r,j = -M_r,i conserves angular momentum;
//   against a wall (w_j = 0) the two forms coincide, which is the case the rolling test checks.
//   To stop the constant torque from reversing w within one step (chatter at rest) its magnitude is
//   capped at |w| / (dt (1/I_i + 1/I_j)), the torque that brings w to zero in one step.
// - Van der Waals: the paper's Eq. 3 (Hamaker 1937), h clamped to [h_min, ...) (in contact, h = h_min)
//   and zero for h > cut-off; sphere-plane walls use the R_j -> infinity limit of Eq. 3,
//   F = 2 H R^3 / (3 h^2 (h + 2R)^2) [DERIVED].
#pragma once

#include "dem/Scene.hpp"

#include <cmath>
#include <numbers>

namespace dem {

// beta of the Tsuji/LIGGGHTS damping; 0 for e = 1 (no damping).
inline double restitutionBeta(double e) {
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// Constants of one material pair (i, j): everything except the geometry of the contact.
struct MaterialPair {
  double hertz43E = 0.0;          // (4/3) E*, Pa: k_n = hertz43E * sqrt(R* delta)
  double shear8G = 0.0;           // 8 G*, Pa: S_t = shear8G * sqrt(R* delta)
  double normalDamping = 0.0;     // 2 sqrt(5/6) |beta| sqrt(2 E*): gamma_n = this * sqrt(m* sqrt(R* delta))
  double tangentialDamping = 0.0; // 2 sqrt(5/6) |beta| sqrt(8 G*): gamma_t likewise
  double slidingFriction = 0.0;   // mu_s (mean of the two materials)
  double rollingFriction = 0.0;   // mu_r dimensionless (mean of the two materials)
};

// Restitution and friction of unlike materials: the arithmetic mean (the Scene gives one value per
// material; LIGGGHTS asks for a pair matrix instead). Identical materials are unaffected.
inline MaterialPair makeMaterialPair(const Material& a, const Material& b) {
  const double invE = (1.0 - a.poissonRatio * a.poissonRatio) / a.youngModulus +
                      (1.0 - b.poissonRatio * b.poissonRatio) / b.youngModulus;
  const double invG = 2.0 * (2.0 - a.poissonRatio) * (1.0 + a.poissonRatio) / a.youngModulus +
                      2.0 * (2.0 - b.poissonRatio) * (1.0 + b.poissonRatio) / b.youngModulus;
  const double eStar = 1.0 / invE, gStar = 1.0 / invG;
  const double beta = std::abs(restitutionBeta(0.5 * (a.restitution + b.restitution)));
  MaterialPair p;
  p.hertz43E = 4.0 / 3.0 * eStar;
  p.shear8G = 8.0 * gStar;
  p.normalDamping = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * eStar);
  p.tangentialDamping = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(8.0 * gStar);
  p.slidingFriction = 0.5 * (a.slidingFriction + b.slidingFriction);
  p.rollingFriction = 0.5 * (a.rollingFriction + b.rollingFriction);
  return p;
}

// Magnitude (N, attractive) of the paper's Eq. 3 at surface separation h > 0.
inline double vanDerWaalsSphereSphere(double hamaker, double ri, double rj, double h) {
  const double a = h * h + 2.0 * ri * h + 2.0 * rj * h;
  const double b = a + 4.0 * ri * rj;
  return hamaker / 6.0 * 64.0 * ri * ri * ri * rj * rj * rj * (h + ri + rj) / (a * a * b * b);
}

// Sphere-plane limit of Eq. 3 (R_j -> infinity), N.
inline double vanDerWaalsSpherePlane(double hamaker, double r, double h) {
  const double s = h + 2.0 * r;
  return 2.0 * hamaker * r * r * r / (3.0 * h * h * s * s);
}

} // namespace dem
