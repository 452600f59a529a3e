// Wen & Yu (1966) minimum fluidisation: Ar = rho_f (rho_p - rho_f) g d^3 / mu^2,
// Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, u_mf = Re_mf mu / (rho_f d). See SOURCE.md.
#pragma once

#include <cmath>
#include <stdexcept>

namespace reference::wen_yu {

inline double archimedes(double d, double rhoP, double rhoF, double mu, double g = 9.81) {
  if (!(d > 0.0 && rhoP > rhoF && rhoF > 0.0 && mu > 0.0))
    throw std::invalid_argument("wen_yu: need d > 0, rho_p > rho_f > 0, mu > 0");
  return rhoF * (rhoP - rhoF) * g * d * d * d / (mu * mu);
}

inline double reynoldsMf(double ar) {
  return std::sqrt(33.7 * 33.7 + 0.0408 * ar) - 33.7;
}

// m/s
inline double minimumFluidisationVelocity(double d, double rhoP, double rhoF, double mu, double g = 9.81) {
  return reynoldsMf(archimedes(d, rhoP, rhoF, mu, g)) * mu / (rhoF * d);
}

} // namespace reference::wen_yu
