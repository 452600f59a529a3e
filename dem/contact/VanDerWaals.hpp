// VanDerWaals: the van der Waals effect, the Hamaker attraction of the paper's Eq. 3 between two
// spheres and its sphere-plane limit, with the minimum-separation clamp. Pure functions; the pair
// and the wall kernel of dem::ContactKernel call them alike (the kernel applies the cut-off through
// its reach: pairs farther apart than the cut-off are never evaluated). Conventions:
// dem/contact/HertzNormal.hpp.
#pragma once

#include <algorithm>

namespace dem {

struct VanDerWaalsParams {
  double hamaker = 0.0;       // H_a, J
  double minSeparation = 0.0; // h_min, m: h is clamped to [h_min, ...), and h = h_min in contact
  double cutoff = 0.0;        // m: zero force for h > cutoff (applied by the kernel's reach)
};

// Magnitude (N, attractive) of the paper's Eq. 3 (Hamaker 1937, the Yang 2000 form; physics.md
// §1.1) at surface separation h > 0:
//   F = (H_a/6) 64 R_i^3 R_j^3 (h + R_i + R_j) / ((h^2 + 2 R_i h + 2 R_j h)^2 (h^2 + 2 R_i h + 2 R_j h
//   + 4 R_i R_j)^2).
inline double vanDerWaalsSphereSphere(double hamaker, double ri, double rj, double h) {
  const double a = h * h + 2.0 * ri * h + 2.0 * rj * h;
  const double b = a + 4.0 * ri * rj;
  return hamaker / 6.0 * 64.0 * ri * ri * ri * rj * rj * rj * (h + ri + rj) / (a * a * b * b);
}

// Sphere-plane limit of Eq. 3 (R_j -> infinity) [DERIVED]: F = 2 H_a R^3 / (3 h^2 (h + 2R)^2), N.
inline double vanDerWaalsSpherePlane(double hamaker, double r, double h) {
  const double s = h + 2.0 * r;
  return 2.0 * hamaker * r * r * r / (3.0 * h * h * s * s);
}

// The separation Eq. 3 is evaluated at: h = -overlap clamped at h_min (in contact h = h_min).
inline double vanDerWaalsSeparation(const VanDerWaalsParams& p, double overlap) {
  return std::max(-overlap, p.minSeparation);
}

// Attraction (N, along +n on particle i) between spheres ri, rj with signed overlap (< 0: gap).
// Reads: radii and the centre distance (through overlap). Writes nothing.
inline double vanDerWaalsPairForce(const VanDerWaalsParams& p, double ri, double rj, double overlap) {
  return vanDerWaalsSphereSphere(p.hamaker, ri, rj, vanDerWaalsSeparation(p, overlap));
}

// Attraction (N, towards the wall) between a sphere of radius r and a plane wall.
inline double vanDerWaalsWallForce(const VanDerWaalsParams& p, double r, double overlap) {
  return vanDerWaalsSpherePlane(p.hamaker, r, vanDerWaalsSeparation(p, overlap));
}

} // namespace dem
