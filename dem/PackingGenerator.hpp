// PackingGenerator: sphere packings for fixed-bed problems and DEM initial states.
//
// - latticePacking: simple cubic (SC), body-centred cubic (BCC) and face-centred cubic (FCC)
//   arrays of equal spheres, n cells per axis, in a box periodic on all three axes.
// - randomPacking: a random, (nearly) overlap-free packing at a target porosity. Radii are drawn
//   uniformly from meanRadius * [1 - spread, 1 + spread] and then scaled so the solid volume is
//   exactly (1 - porosity) * box volume. Positions start uniformly random; overlaps are then
//   removed by minimising the harmonic overlap energy sum_ij (delta_ij / (R_i + R_j))^2 with FIRE
//   (Bitzek et al. 2006, Phys. Rev. Lett. 97:170201) on a linked-cell list that is periodic-aware.
//   Non-periodic axes are walls at the box faces: the same harmonic repulsion during the relaxation,
//   and every centre at least R inside at the end.
//   Dense targets approach the random-close-packing limit (porosity ~0.36 for equal spheres), where
//   the minimisation slows down (jamming); the result reports the overlap actually reached.
// - loosePacking: the same algorithm for a dilute insertion state (solid fraction ~0.25) for gravity
//   deposition, with a positive minimum gap so no contact exists at t = 0.
// Deterministic for a given seed (std::mt19937_64). All lengths SI.
#pragma once

#include "dem/Packing.hpp"

#include <array>
#include <cstdint>

namespace dem {

enum class Lattice { SimpleCubic, BodyCentredCubic, FaceCentredCubic };

// Spheres per cubic cell: 1 (SC), 2 (BCC), 4 (FCC).
int spheresPerCell(Lattice lattice);
// Largest solid fraction of the lattice (touching spheres): pi/6, pi sqrt(3)/8, pi sqrt(2)/6.
double maxSolidFraction(Lattice lattice);
// Cell edge length giving `solidFraction` for spheres of `radius`; throws std::invalid_argument if
// solidFraction is not in (0, maxSolidFraction(lattice)].
double latticeCellSize(Lattice lattice, double radius, double solidFraction);

// cells[k] cubic cells of edge cellSize along axis k, starting at `origin`; periodic on all axes.
// Throws std::invalid_argument for non-positive cells, radius or cellSize, or if spheres overlap
// (cellSize below the touching value).
Packing latticePacking(Lattice lattice, std::array<int, 3> cells, double radius, double cellSize,
                       Vec3 origin = {});

struct RandomPackingOptions {
  double maxOverlapFraction = 1e-3; // stop when max delta_ij / min(R_i, R_j) is below this
  double minGapFraction = 0.0;      // required surface gap / mean radius (loosePacking uses > 0)
  int maxIterations = 200000;       // FIRE iterations before giving up
};

struct RandomPackingReport {
  std::size_t spheres = 0;
  double porosity = 0.0;           // 1 - solid volume / box volume, as generated
  double maxOverlapFraction = 0.0; // reached: max delta_ij / min(R_i, R_j) (negative: all apart)
  int iterations = 0;
  double wallSeconds = 0.0;
  bool converged = false; // maxOverlapFraction below the requested tolerance
};

// Random packing at `targetPorosity` in (0, 1); relativeRadiusSpread in [0, 0.9). Throws
// std::invalid_argument for bad arguments and std::runtime_error (naming the overlap reached and
// the fix) if the overlap tolerance is not met within options.maxIterations. `report` (optional)
// receives the figures.
Packing randomPacking(const Box& box, std::array<bool, 3> periodic, double targetPorosity, double meanRadius,
                      double relativeRadiusSpread, std::uint64_t seed,
                      const RandomPackingOptions& options = {}, RandomPackingReport* report = nullptr);

// Dilute insertion state for gravity deposition: solid fraction (default 0.25) in (0, 0.5], every
// surface gap at least minGapFraction * meanRadius.
Packing loosePacking(const Box& box, std::array<bool, 3> periodic, double meanRadius,
                     double relativeRadiusSpread, std::uint64_t seed, double solidFraction = 0.25,
                     double minGapFraction = 0.02, RandomPackingReport* report = nullptr);

// Porosity of a packing: 1 - sum(4/3 pi R^3) / box volume (spheres assumed inside the box or
// wrapped periodically, overlaps not subtracted).
double porosity(const Packing& packing);
// Largest overlap delta_ij / min(R_i, R_j) over all pairs (periodic-aware); negative if no pair
// touches (then minus the smallest relative gap).
double maxOverlapFraction(const Packing& packing);

} // namespace dem
