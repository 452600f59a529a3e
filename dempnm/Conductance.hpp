// Conductance: throat laws of the pore network, registered by name (PnmOptions::conductance and
// PnmOptions::inertialLaw). Each law applies to one window (a facet, or the merged facets between
// two merged pores, PoreMerge.hpp).
//
// Every viscous law gives the conductance g = q / dP (m^3 / (Pa s)) and the diameter D* of the
// paper's Eq. 5,
//   dP = 32 C_s mu L U / D*^2 + (inertial loss),   U = q / A_f,
// so that dP = q / g + b q^2 with the inertial coefficient b of the inertial law.
//
// Viscous laws:
// - "thompson_fogler": the paper's Eq. 5 (Thompson & Fogler 1997 as used by the paper) with
//   D* = sqrt(4 A_f / pi), the area-equivalent diameter, and L the distance between the pore
//   centres: g = A_f D*^2 / (32 C_s mu L). C_s is the throat shape factor (PnmOptions::
//   shapeFactor): the paper says D* carries one and does not give it; C_s = 1 is the paper as
//   printed (Hagen-Poiseuille in a circular tube of the window's area over the whole
//   centre-to-centre length). The default is the C_s fitted against the converged lattice Boltzmann
//   permeability of random periodic packings (issue 11; reference/lbm_shape_factor, fitted by
//   tools/calibrate-shape-factor.sh): 0.7007 (ConductanceLaw::calibratedShapeFactor). Why this D*: it
//   reproduces the paper's own throat correlation (Eq. 12, D_throat = (1.07 eps^1.86 + 0.192) d) for its
//   regular-tetrahedron pore unit within 1-3 % over eps = 0.33-0.77 (docs/pnm.md, 'Throat laws'), and L = 2 x
//   inradius its Eq. 13 within 1-2 %.
// - "thompson_fogler_series" (issue 11; a model choice of this project): the same Hagen-Poiseuille
//   form per slice (g per unit length = A D*^2 / (32 C_s mu) = A^2 / (8 pi C_s mu)), integrated
//   along the centre-to-centre segment instead of applying the window's area over all of it: the
//   lubrication approximation, with the two halves (each L / 2) in series as pore-throat-pore
//   conductances are combined (Valvatne & Blunt 2004, Water Resour. Res. 40:W07406, Eq. for
//   L/g = L_i/g_i + L_t/g_t + L_j/g_j). The void cross-section at distance x from the window is
//   taken as the prism over the facet triangle less the slices of its three spheres,
//   A(x) = A_t - sum_k (theta_k / 2) (r_k^2 - x^2)_+, with one effective radius
//   rho^2 = (A_t - A_f) / S_theta, S_theta = sum theta_k / 2: A(x) = A_f + S_theta x^2 for
//   x < rho, A_t beyond. 1/g = 16 pi C_s mu I(L / 2), I(h) = int_0^h dx / A(x)^2 in closed form.
//   It tends to thompson_fogler when the spheres do not widen the section (S_theta -> 0). It
//   ignores the fourth sphere of each cell (which narrows the pore body) and the shape of the
//   section (only its area counts), so it is an upper bound of the conductance of the slices.
//   Its default C_s, fitted in the same way: 1.1769.
// - "chareyre_hydraulic_radius": Chareyre et al. 2012 (Transp. Porous Media 94:595; YADE
//   FlowBoundingSphere.ipp), g = alpha A_f R_h^2 / (mu L) with alpha = 1/2, R_h = V/S of the throat
//   region; D* = 4 R_h. As in YADE, the conductances are then clamped to [1e-4, 1e2] x a global
//   estimate (here the median), a numerical safeguard for near-zero R_h (co-spherical cells). C_s
//   does not apply.
//
// Inertial laws (b in dP = q / g + b q^2; used only with PnmOptions::inertial):
// - "paper_eq5": the paper's Eq. 5 as printed, rho L U^2 / (2 D*) at every window:
//   b = rho L / (2 D* A_f^2). Its L/D* ~ 1.4 makes every facet, also one inside a pore body, cost a
//   velocity head or so (issue 11: the quick bed's inertial coefficient 1.9 x Ergun's).
// - "constriction": a loss only where the window is narrower than the pores it joins: sudden
//   contraction plus Borda-Carnot expansion, dP = K rho U^2 / 2 with
//   K = 0.42 (1 - sigma) + (1 - sigma)^2, sigma = A_f / A_p, A_p the cross-section of the smaller
//   of the two pores (pi D_p^2 / 4, D_p the diameter of the sphere of the pore's void volume);
//   K = 0 for sigma >= 1. b = K rho / (2 A_f^2). Source: White, Fluid Mechanics (4th ed. 1999,
//   section 6.9, Eq. 6.80 and Fig. 6.22): K_SC ~ 0.42 (1 - d^2/D^2), K_SE = (1 - d^2/D^2)^2. A
//   model choice of this project, not a published pore-network law.
#pragma once

#include "dempnm/PoreGeometry.hpp"

#include <optional>
#include <string>
#include <vector>

namespace dempnm {

struct ThroatLaw {
  double conductance = 0.0;      // g, m^3 / (Pa s)
  double inertialDiameter = 0.0; // D*, m
};

struct LawParameters {
  double viscosity = 0.0;   // Pa s
  double shapeFactor = 1.0; // C_s of thompson_fogler
};

using ConductanceFunction = ThroatLaw (*)(const ThroatGeometry& throat, const LawParameters& p);

struct ConductanceLaw {
  const char* name;
  ConductanceFunction function;
  bool clampToMedian;       // the YADE safeguard (chareyre_hydraulic_radius only)
  bool usesHydraulicRadius; // reads ThroatGeometry::hydraulicRadius (computed only then)
  // C_s used when PnmOptions::shapeFactor is absent: the law's fit against the converged LBM
  // (reference/lbm_shape_factor/SOURCE.md, tools/calibrate-shape-factor.sh); 1 for a law without C_s.
  double calibratedShapeFactor;
  const char* citation;
};

// The C_s a run uses: the one set, else the law's calibrated one.
double shapeFactorOf(const ConductanceLaw& law, const std::optional<double>& set);

// The registered laws; throws std::invalid_argument listing the known names for an unknown one.
const ConductanceLaw& conductanceLaw(const std::string& name);
const std::vector<ConductanceLaw>& conductanceLaws();

// g and D* for every throat (or merged window, PoreMerge.hpp) with the named law (clamps applied).
std::vector<ThroatLaw> throatLaws(const std::vector<ThroatGeometry>& throats, const ConductanceLaw& law,
                                  const LawParameters& parameters);

// b (Pa s^2 / m^6) of one window: its geometry, its viscous law, the void volumes of the two pores
// it joins (m^3) and the fluid density (kg/m^3).
using InertialFunction = double (*)(const ThroatGeometry& window, const ThroatLaw& law, double voidA,
                                    double voidB, double density);

struct InertialLaw {
  const char* name;
  InertialFunction function;
  const char* citation;
};

const InertialLaw& inertialLaw(const std::string& name);
const std::vector<InertialLaw>& inertialLaws();
std::vector<std::string> inertialLawNames();

} // namespace dempnm
