// Tenneti, Garg & Subramaniam 2011 (Int. J. Multiphase Flow 37:1072): force on a sphere in a fixed
// random array from particle-resolved DNS, normalised as F_tot / (3 pi mu d eps W) with W the mean
// interstitial slip, i.e. per superficial velocity U_s = eps W, and Re = rho_f eps W d / mu.
// The form is [SRC: waLBerla DragForceCorrelations.h dragForceTenneti], which multiplies it by eps to
// get the drag F_d = eps F_tot (physics.md section 3.1). Validity 0.1 <= phi <= 0.5, 0.01 <= Re <= 300.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::tenneti {

// F_tot / (3 pi mu d U_s).
inline double totalForceF(double phi, double re) {
  if (!(phi >= 0.0 && phi < 1.0) || !(re >= 0.0))
    throw std::invalid_argument("tenneti::totalForceF: need 0 <= phi < 1 and Re >= 0, got phi = " +
                                std::to_string(phi) + ", Re = " + std::to_string(re));
  const double eps = 1.0 - phi;
  const double e3 = eps * eps * eps;
  const double isolated = (1.0 + 0.15 * std::pow(re, 0.687)) / e3;
  const double fPhi = 5.81 * phi / e3 + 0.48 * std::cbrt(phi) / (e3 * eps);
  const double p3 = phi * phi * phi;
  const double fPhiRe = p3 * re * (0.95 + 0.61 * p3 / (eps * eps));
  return isolated + fPhi + fPhiRe;
}

// Drag without the mean-pressure-gradient part, F_d / (3 pi mu d U_s) = eps F_tot/(3 pi mu d U_s).
inline double dragF(double phi, double re) {
  return (1.0 - phi) * totalForceF(phi, re);
}

} // namespace reference::tenneti
