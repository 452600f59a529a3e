// Lattice: the one rule that turns a box (SI) into the D3Q19 lattice that covers it, used by the
// coupled model (LbmFluidModel) and the fixed-bed permeability (computePermeability) alike.
//
// The lattice is cubic (one dx on every axis; the D3Q19 velocity set needs it). dx starts from the
// requested resolution, dx = diameter / cellsPerDiameter, and is then adjusted so that the first
// periodic axis holds a whole number of cells: dx = L_a / round(L_a / dx). On every axis the box
// holds n = max(1, round(L / dx)) cells:
//   periodic axis:      n nodes, node k at lo + (k + 1/2) dx (offset +1/2); the lattice period n dx
//                       must equal the box side L;
//   non-periodic axis:  n + 2 nodes; nodes 0 and n + 1 are the boundary layers (no-slip walls, or
//                       the pressure planes of an open flow axis), fluid node k at lo + (k - 1/2) dx
//                       (offset -1/2), so the half-way walls lie at lo and lo + n dx: the upper one
//                       is up to dx/2 off its face, the staircase error a wall has anyway.
// Tolerance of the periodic check, 1e-6 L: the period must be the box's. A periodic side of
// n dx != L shifts every periodic image by n dx - L, so the spheres that cross that face overlap
// their neighbours or open a gap by that much and the porosity and k change with it; with the
// Kozeny-Carman form k ~ eps^3 / (1 - eps)^2 (Carman 1937, Trans. Inst. Chem. Eng. 15:150) a relative
// porosity error becomes 3 + 2 eps / (1 - eps) times larger in k (4.3 at eps = 0.4). Such a
// mismatch is an input error, not round-off; 1e-6 only absorbs the round-off of L / dx for sides
// given as decimals (7.5 d_p, 0.02 m). Before this function the permeability accepted 1 % of L (up
// to 0.6 cells at 60 cells) and the coupled model 1e-6; for a cube, and any box whose periodic sides
// are whole multiples of the adjusted dx, the two rules give the same lattice.
#pragma once

#include "dem/Packing.hpp"

#include <array>
#include <string>

namespace lbm {

struct Lattice {
  double dx = 0.0;                // m, cell size
  std::array<int, 3> interior{};  // n per axis: cells across the box
  std::array<int, 3> cells{};     // nodes per axis: n (periodic) or n + 2 (boundary layers)
  std::array<double, 3> offset{}; // node k of axis a sits at lo_a + (k + offset_a) dx
  double cellsPerDiameter = 0.0;  // diameter / dx, after the adjustment
  // Lattice coordinate of the SI coordinate x on axis a (box lower corner lo).
  double toLattice(int a, double x, double lo) const { return (x - lo) / dx - offset[a]; }
};

// Throws std::invalid_argument, naming `resolutionKey` (the scene key or option that sets
// cellsPerDiameter), when the diameter or the box side is not > 0, cellsPerDiameter is not > 2, or a
// periodic side is not a whole number of cells of the adjusted dx.
Lattice makeLattice(const dem::Box& box, const std::array<bool, 3>& periodic, double diameter,
                    double cellsPerDiameter, const std::string& resolutionKey);

} // namespace lbm
