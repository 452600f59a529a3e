// The paper's minimum-bubbling-velocity correlation (section 3.3, Eqs. 8 and 10-14) and its data:
// Table 2 (the 14 DEM-PNM cases the correlation was calibrated on) and Table 3 (10 "blind" cases with
// the paper's own predicted and simulated u_mb). See SOURCE.md.
//
//   u_mb = (alpha P_t + P_g) <D_throat>^2 / (32 beta mu <L_throat>)          (Eq. 11)
//   P_t  = (1 - eps) F_coh^max CN / (pi d^2),  F_coh^max = H_a d / (24 h_min^2)  (Eq. 8)
//   CN   = 2.0 + 26.6 exp(-6 eps)                                       (Wu et al. 2017)
//   P_g  = m_p g / (0.25 pi d^2) = (2/3) rho_p g d                         (after Eq. 10)
//   <D_throat>/d = 1.07 eps^1.86 + 0.192,  <L_throat>/d = 0.445 eps^2.78 + 0.405   (Eqs. 13, 14)
//   l_tet/d = 0.988 eps^2.70 + 1                                         (Eq. 12)
//   alpha = 0.28, beta = 8.5; eps = eps_mb; the paper's Table 1 gives h_min = 1 nm, mu = 1.8e-5 Pa s.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::umb_correlation {

struct Parameters {
  double alpha = 0.28;
  double beta = 8.5;
  double viscosity = 1.8e-5;   // Pa s (paper Table 1)
  double minSeparation = 1e-9; // h_min, m (paper Table 1)
  double gravity = 9.81;       // m/s^2
};

// Paper's stated range for Eqs. 12-14: approximately 0.3 < eps < 0.7.
inline void checkPorosity(double eps) {
  if (!(eps > 0.3 && eps < 0.7))
    throw std::invalid_argument("umb_correlation: porosity " + std::to_string(eps) +
                                " outside the paper's range 0.3 < eps < 0.7 (section 3.3)");
}

inline double coordinationNumber(double eps) {
  return 2.0 + 26.6 * std::exp(-6.0 * eps);
}
inline double throatDiameterOverD(double eps) {
  return 1.07 * std::pow(eps, 1.86) + 0.192;
}
inline double throatLengthOverD(double eps) {
  return 0.445 * std::pow(eps, 2.78) + 0.405;
}
inline double tetrahedronSideOverD(double eps) {
  return 0.988 * std::pow(eps, 2.70) + 1.0;
}

inline double maxCohesionForce(double ha, double d, double hMin) {
  return ha * d / (24.0 * hMin * hMin);
}

// Tensile strength P_t (Pa), Rumpf form, Eq. 8.
inline double tensileStrength(double ha, double d, double eps, const Parameters& p = {}) {
  return (1.0 - eps) * maxCohesionForce(ha, d, p.minSeparation) * coordinationNumber(eps) / (M_PI * d * d);
}

// Weight-induced pressure P_g (Pa) = m_p g / (pi d^2 / 4).
inline double weightPressure(double rhoP, double d, const Parameters& p = {}) {
  return 2.0 / 3.0 * rhoP * p.gravity * d;
}

// u_mb (m/s), Eq. 11, for Hamaker constant ha (J), diameter d (m), particle density rhoP (kg/m^3) and
// porosity eps at the onset of bubbling.
inline double minimumBubblingVelocity(double ha, double d, double rhoP, double eps,
                                      const Parameters& p = {}) {
  checkPorosity(eps);
  const double dThroat = throatDiameterOverD(eps) * d;
  const double lThroat = throatLengthOverD(eps) * d;
  return (p.alpha * tensileStrength(ha, d, eps, p) + weightPressure(rhoP, d, p)) * dThroat * dThroat /
         (32.0 * p.beta * p.viscosity * lThroat);
}

// Paper Table 2: calibration cases (DEM-PNM).
struct Table2Row {
  int caseNo;
  double hamaker;  // J
  double diameter; // m
  double density;  // kg/m^3
  double umb;      // m/s (paper gives cm/s)
  double epsMb;
};

inline constexpr std::array<Table2Row, 14> kTable2{{
    {1, 2.10e-21, 96e-6, 2460, 1.30e-2, 0.423},
    {2, 2.10e-21, 100e-6, 1440, 1.00e-2, 0.447},
    {3, 4.20e-21, 100e-6, 1440, 1.20e-2, 0.469},
    {4, 6.50e-21, 100e-6, 1440, 1.50e-2, 0.499},
    {5, 6.50e-21, 96e-6, 2460, 1.80e-2, 0.462},
    {6, 8.40e-21, 100e-6, 1440, 1.60e-2, 0.514},
    {7, 1.05e-20, 100e-6, 1440, 1.70e-2, 0.515},
    {8, 1.58e-20, 100e-6, 1440, 2.00e-2, 0.535},
    {9, 1.90e-20, 100e-6, 1440, 2.20e-2, 0.543},
    {10, 2.10e-20, 100e-6, 1440, 2.40e-2, 0.548},
    {11, 4.20e-21, 75e-6, 1440, 0.90e-2, 0.508},
    {12, 2.10e-21, 75e-6, 1440, 0.65e-2, 0.460},
    {13, 2.10e-21, 50e-6, 1440, 0.45e-2, 0.537},
    {14, 4.20e-21, 50e-6, 1440, 0.60e-2, 0.564},
}};

// Paper Table 3: cases beyond the calibration domain, with the paper's predicted and simulated u_mb.
struct Table3Row {
  int caseNo;
  double hamaker;  // J
  double diameter; // m
  double density;  // kg/m^3
  double epsMb;
  double umbPredicted; // m/s, the paper's column u_mb,pred
  double umbSimulated; // m/s, the paper's column u_mb,sim
};

inline constexpr std::array<Table3Row, 10> kTable3{{
    {1, 2.1e-21, 45e-6, 1600, 0.44, 0.31e-2, 0.34e-2},
    {2, 4.2e-21, 55e-6, 2800, 0.46, 1.09e-2, 1.04e-2},
    {3, 1.5e-21, 70e-6, 2000, 0.43, 0.67e-2, 0.71e-2},
    {4, 2.5e-20, 90e-6, 1500, 0.52, 1.96e-2, 2.08e-2},
    {5, 1.0e-20, 110e-6, 1800, 0.50, 2.15e-2, 2.02e-2},
    {6, 6.5e-21, 60e-6, 3000, 0.48, 1.38e-2, 1.46e-2},
    {7, 8.4e-21, 40e-6, 2200, 0.45, 0.57e-2, 0.62e-2},
    {8, 3.0e-20, 80e-6, 1700, 0.55, 1.85e-2, 1.74e-2},
    {9, 4.2e-21, 95e-6, 1400, 0.42, 1.08e-2, 1.14e-2},
    {10, 1.2e-20, 65e-6, 2600, 0.58, 1.61e-2, 1.52e-2},
}};

} // namespace reference::umb_correlation
