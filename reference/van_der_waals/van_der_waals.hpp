// Van der Waals attraction between two spheres (Hamaker 1937), the paper's Eq. (3), its limits, and
// the h_min clamp. Magnitudes are returned (the force is attractive, along the line of centres).
// See SOURCE.md.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::van_der_waals {

// Paper Eq. (3): F = (H_a/6) 64 Ri^3 Rj^3 (h + Ri + Rj) / [(h^2 + 2Ri h + 2Rj h)^2 (h^2 + 2Ri h + 2Rj h + 4
// Ri Rj)^2] for surface separation h > 0 (m), radii Ri, Rj (m), Hamaker constant ha (J). Returns N.
inline double force(double h, double ri, double rj, double ha) {
  if (!(h > 0.0 && ri > 0.0 && rj > 0.0))
    throw std::invalid_argument("van_der_waals::force: need h > 0 and radii > 0, got h = " +
                                std::to_string(h));
  const double a = h * h + 2.0 * ri * h + 2.0 * rj * h;
  const double b = a + 4.0 * ri * rj;
  return ha / 6.0 * 64.0 * ri * ri * ri * rj * rj * rj * (h + ri + rj) / (a * a * b * b);
}

// Equal spheres: (H_a/6) 64 R^6 / [h^2 (h + 4R)^2 (h + 2R)^3] [DERIVED: exact reduction of Eq. (3)].
inline double forceEqual(double h, double r, double ha) {
  const double hp4 = h + 4.0 * r, hp2 = h + 2.0 * r;
  return ha / 6.0 * 64.0 * std::pow(r, 6) / (h * h * hp4 * hp4 * hp2 * hp2 * hp2);
}

// Near-contact limit h << R*: F -> H_a R* / (6 h^2) (Derjaguin); equal spheres H_a R/(12 h^2) = H_a d/(24
// h^2).
inline double forceNearContact(double h, double rStar, double ha) {
  return ha * rStar / (6.0 * h * h);
}

// Far limit: with centre distance r = h + Ri + Rj, Eq. (3) is exactly
// (32/3) H_a Ri^3 Rj^3 r / [(r^2 - (Ri+Rj)^2)^2 (r^2 - (Ri-Rj)^2)^2] [DERIVED], which tends to the
// London dispersion form (32/3) H_a Ri^3 Rj^3 / r^7 for r >> Ri + Rj.
inline double forceFarField(double r, double ri, double rj, double ha) {
  return 32.0 / 3.0 * ha * ri * ri * ri * rj * rj * rj / std::pow(r, 7);
}

// The paper's maximum cohesion force, F_coh^max = H_a d / (24 h_min^2) (section 3.3).
inline double maxCohesionForce(double d, double ha, double hMin) {
  return ha * d / (24.0 * hMin * hMin);
}

// Eq. (3) with the minimum separation: h is clamped to h_min (contact, h <= h_min, gives F(h_min)),
// and the force is zero beyond the cut-off.
inline double clampedForce(double h, double ri, double rj, double ha, double hMin, double cutoff) {
  if (!(hMin > 0.0))
    throw std::invalid_argument("van_der_waals::clampedForce: h_min must be > 0");
  if (h > cutoff)
    return 0.0;
  return force(h < hMin ? hMin : h, ri, rj, ha);
}

} // namespace reference::van_der_waals
