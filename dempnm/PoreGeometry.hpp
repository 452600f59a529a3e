// PoreGeometry: volumes, areas and lengths of the pores and throats of a Tessellation.
//
// Definitions (docs/pnm.md, 'Pore geometry', and the README's "Pore network" section):
// - Pore centre: the power (radical) centre of its four spheres (Chareyre et al. 2012), so that a
//   throat's centre-to-centre segment is normal to its facet.
// - Pore void volume: the tetrahedron (clipped by the box faces of its wall spheres) minus the four
//   sphere sectors r^3 Omega / 3 (Omega the solid angle at the vertex), plus, for each overlapping
//   pair, the lens volume times dihedral angle / (2 pi) (counted twice by the sectors).
// - Throat (facet) total area A_t: the triangle clipped by the box faces of its wall spheres.
//   Solid cross-sections a_k = r_k^2 theta_k / 2 (theta_k the facet angle at sphere k) minus half
//   the disc-lens area of each overlapping pair; fluid area A_f = max(A_t - sum a_k, 0).
// - Wetted perimeter P_f: the arcs r_k theta_k (less the arcs inside an overlapping neighbour) plus
//   the length of the facet's edge on each wall plane. D_area = sqrt(4 A_f / pi).
// - Throat length L: distance between the two pore centres, floored at
//   PnmOptions::minThroatLengthFactor x mean radius.
// - Hydraulic radius R_h (Chareyre): void volume / solid surface of the two pyramids joining the
//   facet to the two pore centres (solid surface = r^2 Omega per sphere, the cap area per no-slip
//   wall; slip walls: see computeGeometry).
// Spheres whose cross-section reaches past a facet edge, or spheres cut by a wall, are not
// corrected; the clamps (A_f >= 0, void >= 0) keep every quantity finite and are counted.
#pragma once

#include "dempnm/Tessellation.hpp"

#include <array>
#include <vector>

namespace dempnm {

struct PoreGeometry {
  dem::Vec3 centre;        // power centre, m (in the pore's own frame)
  double volume = 0.0;     // clipped tetrahedron, m^3
  double voidVolume = 0.0; // m^3
};

// The part of a box face bounding a pore (fluid pressure on a wall, or the inlet/outlet section).
struct PoreCap {
  int pore = 0;
  int face = 0;
  double area = 0.0; // m^2
};

struct ThroatGeometry {
  dem::Vec3 normal;             // unit facet normal, from pore[0] to pore[1]
  double totalArea = 0.0;       // A_t, m^2
  double fluidArea = 0.0;       // A_f, m^2
  double wettedPerimeter = 0.0; // P_f, m
  double sectorAngle = 0.0;     // S_theta = sum over particle sites of theta_k / 2 (rad), theta_k the
                                // facet angle at sphere k: the solid cross-section r_k^2 theta_k / 2
                                // per unit r_k^2 (thompson_fogler_series)
  double length = 0.0;          // L, m
  double hydraulicRadius = 0.0; // R_h, m
  double pyramidVoid = 0.0;     // void volume of the two pyramids behind R_h, m^3
  double pyramidSolid = 0.0;    // their solid surface, m^2 (R_h = radiusFactor pyramidVoid / pyramidSolid)
  double radiusFactor = 1.0;    // YADE's slip-wall symmetry factor (computeGeometry)
  // Per facet site: share of the solid cross-section (pressure part of the force) and of the wetted
  // perimeter (viscous part), each summing to 1 over the three sites (or 0 if there is none).
  std::array<double, 3> solidShare{0.0, 0.0, 0.0};
  std::array<double, 3> perimeterShare{0.0, 0.0, 0.0};
};

struct NetworkGeometry {
  std::vector<PoreGeometry> pores;
  std::vector<ThroatGeometry> throats;
  std::vector<PoreCap> caps;
  double meanRadius = 0.0;
  int clampedThroats = 0;    // A_f clamped at 0
  int clampedPores = 0;      // void volume clamped at 0
  int degenerateCentres = 0; // power centre undefined; the centroid is used
};

// slipWalls: the wall condition of the hydraulic radius (PnmOptions::walls), as YADE's FlowEngine
// (slipBoundary, Chareyre et al. 2012): with slip walls a wall's face is not solid surface of R_h,
// and R_h of a facet with one (two) box-face spheres is multiplied by 2^-1/4 (4^-1/4), YADE's
// symmetry factors (FlowBoundingSphere.ipp, computeHydraulicRadius). No-slip counts the wall face
// as solid surface and applies no factor. hydraulicRadius: compute R_h and its pyramids (two
// clipped pyramids and six solid angles per facet, ~40 % of the geometry's CPU at 8 000 spheres);
// without it they stay 0, for laws that do not read them (ConductanceLaw::usesHydraulicRadius).
NetworkGeometry computeGeometry(const Tessellation& tess, const dem::Box& box, double meanRadius,
                                double minThroatLengthFactor, bool slipWalls = false,
                                bool hydraulicRadius = true);

// Solid volume of the packing inside the box: spheres less their caps beyond wall faces, less the
// lens of each overlapping pair joined by a tessellation edge (exact for pairwise overlaps).
double solidVolume(const dem::Packing& packing, const Tessellation& tess);

} // namespace dempnm
