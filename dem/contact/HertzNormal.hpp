// HertzNormal: the normal contact law of the DEM engine, elastic Hertz force plus the Tsuji-type
// damping that gives a set coefficient of restitution. Pure functions; dem::ContactKernel calls
// them for particle pairs and for particle-wall contacts alike.
//
// The laws of dem/contact/ (one header each, shared by the pair and the wall kernel):
//   HertzNormal.hpp        this file: normal force, its damping from restitution, elastic energy
//   MindlinTangential.hpp  tangential spring with Coulomb limit (sliding friction)
//   RollingResistance.hpp  constant-torque rolling resistance
//   VanDerWaals.hpp        Hamaker attraction, the paper's Eq. 3, with the h_min clamp
//   MaterialPair.hpp       the constants of one material pair, built once from two dem::Material
// Conventions shared by all of them: n is the unit normal from particle i to j (or from the
// particle towards the wall), delta > 0 the overlap, R* = R_i R_j / (R_i + R_j), m* = m_i m_j /
// (m_i + m_j) (against a wall R* = R_i, m* = m_i). Forces are on particle i unless stated.
#pragma once

#include <cmath>
#include <numbers>

namespace dem {

// beta of the Tsuji/LIGGGHTS damping, beta = ln e / sqrt(ln^2 e + pi^2); 0 for e = 1 (no damping).
inline double restitutionBeta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

// Constants of the normal law for one material pair.
struct HertzNormalParams {
  double hertz43E = 0.0;      // (4/3) E*, Pa: k_n = hertz43E * sqrt(R* delta)
  double normalDamping = 0.0; // 2 sqrt(5/6) |beta| sqrt(2 E*): gamma_n = this * sqrt(m* sqrt(R* delta))
};

// effectiveModulus E*, 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j; restitution e of the pair.
inline HertzNormalParams hertzNormalParams(double effectiveModulus, double restitution) {
  const double beta = std::abs(restitutionBeta(restitution));
  HertzNormalParams p;
  p.hertz43E = 4.0 / 3.0 * effectiveModulus;
  p.normalDamping = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * effectiveModulus);
  return p;
}

// The two square roots every Hertz-Mindlin law of one contact uses, computed once per contact.
struct HertzContactScale {
  double sqrtRadiusOverlap = 0.0; // sqrt(R* delta), m
  double sqrtMassScale = 0.0;     // sqrt(m* sqrt(R* delta))
};

inline HertzContactScale hertzContactScale(double effectiveRadius, double effectiveMass, double overlap) {
  const double sqrtRadiusOverlap = std::sqrt(effectiveRadius * overlap);
  return {sqrtRadiusOverlap, std::sqrt(effectiveMass * sqrtRadiusOverlap)};
}

// Normal contact force magnitude (N, > 0 repulsive, along -n on particle i):
//   F_n = (4/3) E* sqrt(R*) delta^{3/2} - 2 sqrt(5/6) |beta| sqrt(S_n m*) v_n,  S_n = 2 E* sqrt(R* delta).
// Elastic part: Hertz [MEM, Johnson 1985, Contact Mechanics, Eq. 4.22; physics.md §1]. Damping:
// Tsuji, Tanaka, Ishida 1992, Powder Technol. 71:239, in the form of the LIGGGHTS/EDEM
// Hertz-Mindlin model [MEM]; it grows like delta^{1/4}, so e does not depend on the impact speed (in
// normalised form x'' = -x^{3/2} - sqrt(5) |beta| x^{1/4} x', whose solution returns e to better than
// 1e-5 for e in [0.1, 0.95]; the restitution unit test checks it).
// normalSpeed: v_n = (v_j - v_i at the contact point) . n, > 0 when the particles separate.
// Reads (through its arguments): overlap, R*, m*, relative normal velocity. Writes nothing.
// Near the end of a damped impact the result turns tensile; friction laws use max(0, F_n).
inline double hertzNormalForce(const HertzNormalParams& p, const HertzContactScale& scale, double overlap,
                               double normalSpeed) {
  return p.hertz43E * scale.sqrtRadiusOverlap * overlap - p.normalDamping * scale.sqrtMassScale * normalSpeed;
}

// Elastic energy stored in one Hertz contact, J: the integral of the elastic force,
// (8/15) E* sqrt(R*) delta^{5/2} = (2/5) k_n delta^2 with k_n = (4/3) E* sqrt(R* delta).
inline double hertzElasticEnergy(const HertzNormalParams& p, double effectiveRadius, double overlap) {
  return 0.4 * p.hertz43E * std::sqrt(effectiveRadius * overlap) * overlap * overlap;
}

} // namespace dem
