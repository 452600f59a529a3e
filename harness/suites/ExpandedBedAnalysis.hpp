// ExpandedBedAnalysis: the measurements of the paper's section 3.2 (Figs. 9, 10, 12, 13) on one
// state of a bed, as pure functions of the particles and of a pore network, for the expanded-bed
// suite (harness/suites/ExpandedBedSuite.cpp) and its tests.
//
// - Bed height and porosity (Fig. 9): H = the 99th percentile of z + r above the floor (robust to a
//   few beads thrown up), eps = 1 - sum V_p / (A H) over the particles below H.
// - Pore pressure against height (Fig. 10): the network of the state solved at the prescribed
//   superficial velocity with dV/dt = 0 (the quasi-static pressures of that packing; the coupled run's
//   transient pore-volume sources are left out, exact at t = 0 where the bed is at rest); a least
//   squares line p(z) over the pores inside the bed, its slope, R^2, and the r.m.s. residual of the
//   upper half of the bed (the paper's "more scattered" upper region at 0.2 s).
// - Tortuosity (Fig. 12): the pore graph (pores at their power centres, throats as edges weighted by
//   the network's throat length). The shortest path from the inlet pores to the top layer of the
//   bed (pore centres above H - d) by Dijkstra, one per sixth of the bed width (the paper's six
//   paths), L_e = path length / its vertical extent. The paper's recursive depth-first search
//   (exhaustive with pruning, exponential) is kept as a cross-check for small graphs.
// - Contacts (Fig. 13): touching pairs (centre distance < r_i + r_j, minimum image along the
//   periodic axes); the mean coordination number 2 N_c / N over the particles (walls excluded); the
//   Hertz normal elastic force of each contact F = (4/3) E* sqrt(R*) delta^1.5 (Hertz 1882,
//   E* = E / (2 (1 - nu^2)) for one material; damping, friction and van der Waals not included), its
//   mean, maximum and the share of contacts above twice the mean ("strong chains").
#pragma once

#include "dem/Packing.hpp"
#include "dem/Vec3.hpp"

#include <span>
#include <utility>
#include <vector>

namespace dempnm {
class FlowNetwork;
}

namespace harness::expanded_bed {

struct BedState {
  double height = 0.0;   // m above the floor
  double porosity = 0.0; // of the bed below `height`
};
BedState bedState(const dem::Packing& packing, double floorZ);

struct Contact {
  int i = 0, j = 0;
  double force = 0.0; // N, Hertz normal elastic
};
struct ContactStatistics {
  double coordination = 0.0; // 2 N_c / N
  double meanForce = 0.0, maxForce = 0.0;
  double strongShare = 0.0; // fraction of contacts with F > 2 <F>
  std::vector<Contact> contacts;
};
ContactStatistics contactStatistics(const dem::Packing& packing, double youngModulus, double poissonRatio);

struct PoreGraph {
  std::vector<dem::Vec3> centre;                        // m
  std::vector<std::vector<std::pair<int, double>>> adj; // neighbour pore, edge length (m)
  std::vector<char> inlet;                              // touches the inlet (bottom) face
};
PoreGraph poreGraph(const dempnm::FlowNetwork& network);

struct PorePath {
  std::vector<int> pores;  // from an inlet pore to a top pore
  double length = 0.0;     // m
  double tortuosity = 0.0; // length / (z_end - z_start)
};
// Shortest path from any of `sources` to a pore with centre z >= zTop; empty if none.
PorePath dijkstraToTop(const PoreGraph& graph, const std::vector<int>& sources, double zTop);
// The same by recursive depth-first search over simple paths, pruned at the best length so far
// (the paper's method); exponential in the graph size.
PorePath depthFirstToTop(const PoreGraph& graph, const std::vector<int>& sources, double zTop);
// One Dijkstra path per width bin along x (inlet pores of that bin as sources).
std::vector<PorePath> shortestPathsByWidth(const PoreGraph& graph, double xLo, double xHi, int bins,
                                           double zTop);

struct PressureProfile {
  std::vector<double> height, pressure; // pores inside the bed (centre z in [0, H])
  double slope = 0.0;                   // Pa/m (negative: pressure falls with height)
  double intercept = 0.0;               // Pa
  double rSquared = 0.0;
  double upperRms = 0.0;     // Pa, r.m.s. residual of the pores in the upper half of the bed
  double pressureDrop = 0.0; // Pa, inlet minus outlet at the prescribed flux
};
// Solves `network` (built from the state) at `superficialVelocity` without pore-volume sources.
PressureProfile pressureProfile(dempnm::FlowNetwork& network, double superficialVelocity, double bedHeight);

} // namespace harness::expanded_bed
