// Carman-Kozeny permeability of a random packing of monodisperse spheres (Kozeny constant 5,
// specific surface 6/d): k = d^2 eps^3 / (180 (1 - eps)^2). See SOURCE.md (range 0.35 <= eps <= 0.5).
#pragma once

#include <stdexcept>
#include <string>

namespace reference::kozeny_carman {

inline void checkPorosity(double eps, const char* where) {
  if (!(eps > 0.0 && eps < 1.0))
    throw std::invalid_argument(std::string(where) + ": porosity " + std::to_string(eps) + " outside (0, 1)");
}

// k / d^2 (dimensionless).
inline double permeabilityOverD2(double eps) {
  checkPorosity(eps, "kozeny_carman::permeabilityOverD2");
  const double s = 1.0 - eps;
  return eps * eps * eps / (180.0 * s * s);
}

// k in m^2 for sphere diameter d in m.
inline double permeability(double d, double eps) {
  return d * d * permeabilityOverD2(eps);
}

// -dp/dx in Pa/m for superficial velocity U in m/s and viscosity mu in Pa s (Darcy with k above).
inline double pressureGradient(double U, double eps, double d, double mu) {
  return mu * U / permeability(d, eps);
}

// The same as a Zick-Homsy-style drag K = F_tot/(3 pi mu d U_s) = 10 phi/eps^3 [DERIVED].
inline double dragK(double eps) {
  checkPorosity(eps, "kozeny_carman::dragK");
  return 10.0 * (1.0 - eps) / (eps * eps * eps);
}

} // namespace reference::kozeny_carman
