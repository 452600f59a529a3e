// BoundaryPoreDrag: the empirical drag the pore network gives the particles of its large boundary
// pores (the paper's section 2.2; PnmFluidModel.hpp, step 4), where a tetrahedral pore is too
// large for the throat law to mean anything.
//
// Rong, Dong & Yu 2013, "Lattice-Boltzmann simulation of fluid flow through packed beds of uniform
// spheres: effect of porosity", Chem. Eng. Sci. 99:44-58: the Di Felice (1994) form with a
// porosity- and Re-dependent exponent beta in place of Di Felice's chi,
//   F_d = (1/2) C_d0 rho_f (pi d^2 / 4) eps^2 |W| W eps^(-beta),
//   C_d0 = (0.63 + 4.8 / sqrt(Re))^2                (Dallavalle, as Di Felice uses it),
//   beta = 2.65 (eps + 1) - (5.3 - 3.5 eps) eps^2 exp(-(1.5 - log10 Re)^2 / 2),
//   Re = rho_f eps |W| d / mu,  W the interstitial slip u_f - v.
// The paper's equation number is not given: the original was not available; the formula was read
// from PhasicFlowPlus and matches physics.md 3.6 term by term (reference/rong/SOURCE.md).
// Validity (from the literature, not checked against the original): packed and expanded beds,
// eps about 0.4-0.9, Re about 1-1000. The model applies it to the cell-averaged porosity.
//
// reference/rong/ keeps the same formula as the validation reference; tests/pnm checks that this
// function equals it bit for bit (same operations in the same order).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace dempnm {

// Drag force magnitude in N on a sphere of diameter d (m) for the interstitial slip speed w (m/s),
// at porosity eps, viscosity mu (Pa s) and fluid density rho (kg/m^3). Throws std::invalid_argument
// unless 0 < eps <= 1 and Re > 0.
inline double boundaryPoreDragForce(double eps, double w, double d, double mu, double rho) {
  const double re = rho * eps * std::fabs(w) * d / mu;
  if (!(eps > 0.0 && eps <= 1.0) || !(re > 0.0))
    throw std::invalid_argument("dempnm::boundaryPoreDragForce: need 0 < eps <= 1 and Re > 0, got eps = " +
                                std::to_string(eps) + ", Re = " + std::to_string(re));
  const double a = 0.63 + 4.8 / std::sqrt(re);
  const double cd0 = a * a;
  const double t = 1.5 - std::log10(re);
  const double beta = 2.65 * (eps + 1.0) - (5.3 - 3.5 * eps) * eps * eps * std::exp(-0.5 * t * t);
  return 0.125 * cd0 * rho * M_PI * d * d * eps * eps * w * w * std::pow(eps, -beta);
}

} // namespace dempnm
