// Rayleigh time step of a DEM particle: the time a Rayleigh surface wave needs to cross the particle,
// dt_R = pi R sqrt(rho_p / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)). See SOURCE.md.
#pragma once

#include <cmath>
#include <stdexcept>

namespace reference::rayleigh {

inline double shearModulus(double e, double nu) {
  return e / (2.0 * (1.0 + nu));
}

// s, for radius r (m), density rho (kg/m^3), Young's modulus e (Pa), Poisson's ratio nu.
inline double timeStep(double r, double rho, double e, double nu) {
  if (!(r > 0.0 && rho > 0.0 && e > 0.0 && nu > -1.0 && nu < 0.5))
    throw std::invalid_argument("rayleigh::timeStep: need r, rho, E > 0 and -1 < nu < 0.5");
  return M_PI * r * std::sqrt(rho / shearModulus(e, nu)) / (0.1631 * nu + 0.8766);
}

} // namespace reference::rayleigh
