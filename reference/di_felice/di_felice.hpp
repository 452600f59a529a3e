// Di Felice 1994 (Int. J. Multiphase Flow 20:153): drag on a particle in a suspension,
// F_d = (1/2) C_d0 rho_f (pi d^2/4) eps^2 |W| W eps^(-chi), C_d0 = (0.63 + 4.8/sqrt(Re))^2,
// chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2), Re = rho_f eps |W| d / mu, W the interstitial slip.
// [SRC: PhasicFlowPlus DiFeliceGrain.hpp for chi; see SOURCE.md, including the waLBerla variant that
// is NOT this function.]
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::di_felice {

inline void checkArgs(double eps, double re, const char* where) {
  if (!(eps > 0.0 && eps <= 1.0) || !(re > 0.0))
    throw std::invalid_argument(std::string(where) + ": need 0 < eps <= 1 and Re > 0, got eps = " +
                                std::to_string(eps) + ", Re = " + std::to_string(re));
}

// Single-particle drag coefficient of Dallavalle used by Di Felice.
inline double dragCoefficient(double re) {
  const double a = 0.63 + 4.8 / std::sqrt(re);
  return a * a;
}

inline double chi(double re) {
  const double t = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * t * t);
}

// Dimensionless F_d / (3 pi mu d U_s) with U_s = eps |W|: C_d0 Re eps^(-chi) / 24 [DERIVED].
inline double dragF(double eps, double re) {
  checkArgs(eps, re, "di_felice::dragF");
  return dragCoefficient(re) * re * std::pow(eps, -chi(re)) / 24.0;
}

// Drag force magnitude in N for interstitial slip w (m/s).
inline double dragForce(double eps, double w, double d, double mu, double rho) {
  const double re = rho * eps * std::fabs(w) * d / mu;
  checkArgs(eps, re, "di_felice::dragForce");
  return 0.125 * dragCoefficient(re) * rho * M_PI * d * d * eps * eps * w * w * std::pow(eps, -chi(re));
}

} // namespace reference::di_felice
