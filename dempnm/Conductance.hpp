// Conductance: throat laws of the pore network, registered by name (PnmOptions::conductance).
//
// Every law gives, for one throat, the viscous conductance g = q / dP (m^3 / (Pa s)) and the
// diameter D* used by the inertial term of the paper's Eq. 5,
//   dP = 32 mu L U / D*^2 + rho L U^2 / (2 D*),   U = q / A_f,
// so that with the inertial term dP = q / g + b q^2 with b = rho L / (2 D* A_f^2).
//
// - "thompson_fogler": the paper's Eq. 5 (Thompson & Fogler 1997 as used by the paper) with
//   D* = sqrt(4 A_f / pi), the area-equivalent diameter of the throat, and L the distance between
//   the pore centres: g = A_f D*^2 / (32 mu L). Why this D*: it reproduces the paper's own throat
//   correlation (Eq. 12, D_throat = (1.07 eps^1.86 + 0.192) d) for its regular-tetrahedron pore unit
//   within 1-3 % over eps = 0.33-0.77 (the hydraulic diameter 4 A_f / P_f is 17-90 % off and the
//   inscribed circle 20-35 % off; docs/pnm.md, 'Throat laws'), and L = 2 x inradius reproduces its
//   Eq. 13 L_throat within 1-2 %.
// - "chareyre_hydraulic_radius": Chareyre et al. 2012 (Transp. Porous Media 94:595; YADE
//   FlowBoundingSphere.ipp), g = alpha A_f R_h^2 / (mu L) with alpha = 1/2, R_h = V/S of the throat
//   region; D* = 4 R_h. As in YADE, the conductances are then clamped to [1e-4, 1e2] x a global
//   estimate (here the median), a numerical safeguard for near-zero R_h (co-spherical cells).
#pragma once

#include "dempnm/PoreGeometry.hpp"

#include <string>
#include <vector>

namespace dempnm {

struct ThroatLaw {
  double conductance = 0.0;      // g, m^3 / (Pa s)
  double inertialDiameter = 0.0; // D*, m
};

using ConductanceFunction = ThroatLaw (*)(const ThroatGeometry& throat, double viscosity);

struct ConductanceLaw {
  const char* name;
  ConductanceFunction function;
  bool clampToMedian; // the YADE safeguard (chareyre_hydraulic_radius only)
  const char* citation;
};

// The registered laws; throws std::invalid_argument listing the known names for an unknown one.
const ConductanceLaw& conductanceLaw(const std::string& name);
const std::vector<ConductanceLaw>& conductanceLaws();

// g and D* for every throat with the named law (clamps applied).
std::vector<ThroatLaw> throatLaws(const NetworkGeometry& geometry, const ConductanceLaw& law,
                                  double viscosity);

} // namespace dempnm
