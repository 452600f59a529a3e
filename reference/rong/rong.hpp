// Rong, Dong & Yu 2013 (Chem. Eng. Sci. 99:44): Di Felice form with a porosity- and Re-dependent
// exponent, beta(eps, Re) = 2.65 (eps + 1) - (5.3 - 3.5 eps) eps^2 exp(-(1.5 - log10 Re)^2 / 2),
// F_d = (1/2) C_d0 rho_f (pi d^2/4) eps^2 |W| W eps^(-beta), Re = rho_f eps |W| d / mu.
// [SRC: PhasicFlowPlus Rong.hpp; the original paper was not available, see SOURCE.md.]
// Validation reference for the pore network's large-boundary-pore drag (paper section 2.2,
// physics.md section 3.6), which the model computes with dempnm/BoundaryPoreDrag.hpp.
#pragma once

#include "reference/di_felice/di_felice.hpp"

#include <cmath>

namespace reference::rong {

inline double beta(double eps, double re) {
  di_felice::checkArgs(eps, re, "rong::beta");
  const double t = 1.5 - std::log10(re);
  return 2.65 * (eps + 1.0) - (5.3 - 3.5 * eps) * eps * eps * std::exp(-0.5 * t * t);
}

// Dimensionless F_d / (3 pi mu d U_s) with U_s = eps |W|.
inline double dragF(double eps, double re) {
  return di_felice::dragCoefficient(re) * re * std::pow(eps, -beta(eps, re)) / 24.0;
}

// Drag force magnitude in N for interstitial slip w (m/s).
inline double dragForce(double eps, double w, double d, double mu, double rho) {
  const double re = rho * eps * std::fabs(w) * d / mu;
  return 0.125 * di_felice::dragCoefficient(re) * rho * M_PI * d * d * eps * eps * w * w *
         std::pow(eps, -beta(eps, re));
}

} // namespace reference::rong
