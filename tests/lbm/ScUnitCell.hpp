// ScUnitCell: the periodic simple-cubic unit cell of Zick & Homsy (1982) as a permeability
// problem, shared by the LBM validation tests. One sphere of diameter d centred in a cube whose
// side follows from the solid fraction (reference/zick_homsy: a/L = (3 phi / (4 pi))^(1/3));
// periodic on every axis, flow along x, water-like fluid (SI).
#pragma once

#include "dem/Packing.hpp"
#include "reference/zick_homsy/zick_homsy.hpp"

namespace lbmtest {

inline dem::PermeabilityProblem scUnitCell(double phi, double d) {
  const double a = 0.5 * d;
  const double L = a / reference::zick_homsy::radiusOverCell(phi);
  dem::PermeabilityProblem p;
  p.packing.box = {{0, 0, 0}, {L, L, L}};
  p.packing.periodic = {true, true, true};
  p.packing.centre = {{0.5 * L, 0.5 * L, 0.5 * L}};
  p.packing.radius = {a};
  p.axis = 0;
  p.viscosity = 1e-3;
  p.density = 1000.0;
  return p;
}

} // namespace lbmtest
