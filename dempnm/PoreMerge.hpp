// PoreMerge: the pores and windows the pressure solve sees, built from the cells and facets of
// the tessellation.
//
// Why (issue 11): when more than four spheres lie on one sphere (the 8 corners of a simple-cubic
// cube; less cleanly in random packings) the regular triangulation splits one pore into several
// cells that share a power centre, and one window into several facets. With g ~ A_f^2 a window
// split in two conducts half as much, so the network is too resistive by up to a factor 2 (SC).
//
// Modes (PnmOptions::poreMerge):
// - "none": every cell is a pore and every facet a window (the network of Chareyre et al. 2012 and
//   YADE's FlowEngine, which do not merge).
// - "coincident" (default): cells joined by a facet whose power centres coincide within
//   mergeTolerance x the mean radius become one pore (one pore body by construction: the shared
//   power centre is equidistant, in power, from all the spheres of both cells).
// - "inscribed_overlap": in addition, two cells of particles only are merged when the spheres
//   inscribed at their power centres overlap by the fraction `mergeOverlap` of their radius sum,
//   |c_a - c_b| < mergeOverlap (r_a + r_b), r = min_k |c - x_k| - r_k (the criterion of Al-Raoush,
//   Thompson & Willson 2003, Soil Sci. Soc. Am. J. 67:1687, with the power centre standing in for
//   the inscribed-sphere centre; cells with a wall sphere are never merged this way).
// The volumes of merged cells add (void volume, and -dV/dt per cell in FlowNetwork::solve), the
// facets between the same two merged pores (same period image) become one window whose fluid area,
// total area and wetted perimeter are the sums, whose hydraulic radius is the summed pyramid void
// over the summed solid surface (times the area-weighted slip-wall factor, PoreGeometry.hpp), and whose
// length is the distance between the two merged pores' centres (void-weighted means of their cells' power
// centres; the facet length itself when neither pore is merged). The throat law is then applied to the
// window. Facets inside one merged pore carry no flux and, at one pressure, no force.
//
// The merge is a function of the tessellation and the geometry: FlowNetwork recomputes it with each
// tessellation, and keeps it (updating the window geometry) while particles move on one topology.
#pragma once

#include "dempnm/PoreGeometry.hpp"
#include "dempnm/Tessellation.hpp"

#include <array>
#include <string>
#include <vector>

namespace dempnm {

struct PoreMergeOptions {
  std::string mode = "coincident"; // "none" | "coincident" | "inscribed_overlap"
  double tolerance = 1e-6;         // coincidence of power centres, x mean radius
  double overlap = 1.0;            // inscribed_overlap: merge when |c_a - c_b| < overlap (r_a + r_b)
};

struct Window {
  std::array<int, 2> pore;           // merged pores
  std::array<int, 3> shift{0, 0, 0}; // image of pore[1] adjacent to pore[0] = pore[1] + shift * L
};

struct MergedNetwork {
  int poreCount = 0;
  std::vector<int> poreOf;                // cell -> merged pore
  std::vector<std::array<int, 3>> offset; // cell -> period image of the cell in its pore's frame
  std::vector<Window> windows;
  std::vector<int> windowOf;             // facet (throat) -> window, -1 inside one merged pore
  std::vector<signed char> windowSign;   // facet orientation relative to its window (+1 / -1)
  std::vector<std::vector<int>> members; // window -> its facets
  std::vector<ThroatGeometry> windowGeometry;
  std::vector<dem::Vec3> centre;  // merged pore centre, in its first cell's frame
  std::vector<double> voidVolume; // merged pore void volume (sum of its cells'), m^3
  int mergedCells = 0;            // cells folded into another cell's pore
  int mergedFacets = 0;           // facets folded into a window with another facet
  int internalFacets = 0;         // facets inside one merged pore
};

// Names accepted by PoreMergeOptions::mode.
std::vector<std::string> poreMergeModes();

// Groups cells and facets; throws std::invalid_argument for an unknown mode.
MergedNetwork mergePores(const Tessellation& tess, const NetworkGeometry& geom, const dem::Box& box,
                         const PoreMergeOptions& options, double minThroatLength);

// Window geometry (and pore centres) from the current cell and facet geometry, grouping kept.
void updateWindowGeometry(MergedNetwork& merged, const NetworkGeometry& geom, const dem::Box& box,
                          double minThroatLength);

} // namespace dempnm
