// Beetstra, van der Hoef & Kuipers 2007 (AIChE J. 53:489; the form used by MFIX DRAG_BVK and
// OpenFOAM's Beetstra drag model): drag on a sphere in a static random monodisperse array from LBM,
// F = F_d / (3 pi mu d U_s), with U_s = (1 - phi)|u - v| the superficial slip and
// Re = rho_f U_s d / mu. F_d excludes the mean-pressure-gradient part (F_d = eps F_tot,
// physics.md section 3.1). See SOURCE.md (validity 0.1 <= phi <= 0.6, Re <= 1000).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::beetstra {

// Dimensionless drag F(phi, Re) = F_d / (3 pi mu d U_s).
inline double dragF(double phi, double re) {
  if (!(phi >= 0.0 && phi < 1.0) || !(re >= 0.0))
    throw std::invalid_argument("beetstra::dragF: need 0 <= phi < 1 and Re >= 0, got phi = " +
                                std::to_string(phi) + ", Re = " + std::to_string(re));
  const double eps = 1.0 - phi;
  const double stokes = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
  if (re == 0.0)
    return stokes;
  const double inertial = 0.413 * re / (24.0 * eps * eps) *
                          (1.0 / eps + 3.0 * phi * eps + 8.4 * std::pow(re, -0.343)) /
                          (1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -(1.0 + 4.0 * phi) / 2.0));
  return stokes + inertial;
}

// Total force per particle normalised the Zick-Homsy way, F_tot/(3 pi mu d U_s) = F/(1 - phi).
inline double totalForceK(double phi, double re) {
  return dragF(phi, re) / (1.0 - phi);
}

// Drag force magnitude in N for superficial slip Us (m/s).
inline double dragForce(double phi, double us, double d, double mu, double rho) {
  const double re = rho * std::fabs(us) * d / mu;
  return dragF(phi, re) * 3.0 * M_PI * mu * d * std::fabs(us);
}

} // namespace reference::beetstra
