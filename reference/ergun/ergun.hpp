// Ergun (1952) packed-bed pressure gradient, 150/1.75 form, and the minimum fluidisation velocity it
// implies for spheres (sphericity 1): the balance (rho_p - rho_f) g (1 - eps) = -dp/dx. See SOURCE.md.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::ergun {

struct PressureGradient {
  double viscous;  // Pa/m, Blake-Kozeny part 150 mu (1-eps)^2 U / (eps^3 d^2)
  double inertial; // Pa/m, Burke-Plummer part 1.75 rho (1-eps) U^2 / (eps^3 d)
  double total() const { return viscous + inertial; }
};

// -dp/dx for superficial velocity U (m/s), porosity eps, diameter d (m), viscosity mu (Pa s),
// fluid density rho (kg/m^3).
inline PressureGradient pressureGradient(double U, double eps, double d, double mu, double rho) {
  if (!(eps > 0.0 && eps < 1.0))
    throw std::invalid_argument("ergun: porosity " + std::to_string(eps) + " outside (0, 1)");
  if (!(d > 0.0 && mu > 0.0 && rho >= 0.0))
    throw std::invalid_argument("ergun: need d > 0, mu > 0, rho >= 0");
  const double s = 1.0 - eps;
  const double e3 = eps * eps * eps;
  return {150.0 * mu * s * s * U / (e3 * d * d), 1.75 * rho * s * U * std::fabs(U) / (e3 * d)};
}

// Buoyant weight of the bed per unit area and per unit height: (rho_p - rho_f) g (1 - eps), Pa/m.
inline double buoyantWeightGradient(double eps, double rhoP, double rhoF, double g = 9.81) {
  return (rhoP - rhoF) * g * (1.0 - eps);
}

// u_mf (m/s) where Ergun's -dp/dx equals the buoyant weight gradient: the positive root of
// 1.75 rho (1-eps)/(eps^3 d) U^2 + 150 mu (1-eps)^2/(eps^3 d^2) U - (rho_p-rho_f) g (1-eps) = 0.
inline double minimumFluidisationVelocity(double eps, double d, double rhoP, double rhoF, double mu,
                                          double g = 9.81) {
  const PressureGradient unit = pressureGradient(1.0, eps, d, mu, rhoF);
  const double a = unit.inertial, b = unit.viscous, c = buoyantWeightGradient(eps, rhoP, rhoF, g);
  if (a == 0.0)
    return c / b;
  return (-b + std::sqrt(b * b + 4.0 * a * c)) / (2.0 * a);
}

} // namespace reference::ergun
