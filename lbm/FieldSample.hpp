// FieldSample: the macroscopic fields of a lattice, in SI, on every `stride`-th node, for views
// (harness/OutputLattice.hpp writes them for ParaView). Lattice units stay inside lbm/: this is
// the one place they are converted for output.
#pragma once

#include "dem/Vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace lbm {

class Solver;
class Units;
struct Lattice;

struct FieldSample {
  std::array<int, 3> nodes{};      // sampled nodes per axis (x fastest in the arrays)
  dem::Vec3 origin;                // m, position of sampled node (0, 0, 0)
  double spacing = 0.0;            // m, stride x dx
  int stride = 1;                  // lattice nodes between samples
  std::vector<double> velocity;    // m/s, 3 per node (0 in solids and walls)
  std::vector<double> density;     // kg/m^3
  std::vector<double> pressure;    // Pa, c_s^2 (rho - rho0) relative to the reference density
  std::vector<std::int32_t> flag;  // 0 fluid, 1 particle, 2 wall, 3 open (inlet/outlet) plane
  std::vector<std::int32_t> owner; // particle index for flag 1, else -1
};

// Samples `solver` (built on `lattice` over a box with lower corner `lo`). stride >= 1.
FieldSample sampleFields(const Solver& solver, const Lattice& lattice, const Units& units,
                         const dem::Vec3& lo, int stride);

} // namespace lbm
