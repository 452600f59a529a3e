// LatticeMemory: the memory a D3Q19 lattice would take, checked where the resolution enters and
// before anything is allocated (issue 14): `porebench permeability --fluid lbm --resolution N` and
// `porebench run` with [lbm] resolution. The estimate follows the lattice rule of lbm/Lattice.hpp
// (dx = mean diameter / cells per diameter, two boundary layers on every non-periodic axis) with one
// distribution array of 19 values per cell for the in-place solver (two for a two-lattice kernel;
// populationLattices() reads which from the solver's default) plus ~16 bytes of geometry per cell. It is
// computed in double, so an absurd resolution gives a huge number, not an integer overflow in lbm's int
// sizes. A lattice fits when it needs at most 90 % of the physical memory (10 % left for the particles, the
// outputs and the rest of the process).
#pragma once

#include "dem/Packing.hpp"

#include <array>
#include <string>

namespace harness {

double lbmLatticeBytes(const dem::Box& box, const std::array<bool, 3>& periodic, double meanDiameter,
                       double cellsPerDiameter, bool singlePrecision);

// Distribution arrays the solver the harness builds keeps: 1 (in place, the default) or 2.
double populationLattices();

// Bytes of physical memory of this machine (sysconf); 0 when unknown.
double physicalMemoryBytes();

// "" when `bytes` fits in 90 % of `memory` (or `memory` is 0, unknown); otherwise what is wrong and
// what is allowed, after `setting` (the option or scene key that sets the resolution, with its
// value): "--resolution 100000: the LBM lattice would need about 3.1e+06 GiB, more than 90 % of this
// machine's memory (23.4 GiB); allowed: a resolution up to about 85 cells per diameter for this box".
std::string latticeMemoryProblem(const std::string& setting, double cellsPerDiameter, double bytes,
                                 double memory);

} // namespace harness
