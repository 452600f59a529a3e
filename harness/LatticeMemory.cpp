// LatticeMemory: see LatticeMemory.hpp.
#include "harness/LatticeMemory.hpp"

#include "lbm/Solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace harness {

double lbmLatticeBytes(const dem::Box& box, const std::array<bool, 3>& periodic, double meanDiameter,
                       double cellsPerDiameter, bool singlePrecision) {
  const double dx = meanDiameter / cellsPerDiameter;
  double cells = 1.0;
  for (int k = 0; k < 3; ++k)
    cells *= std::max(1.0, std::round(box.size()[k] / dx)) + (periodic[k] ? 0.0 : 2.0);
  return cells * (populationLattices() * 19.0 * (singlePrecision ? 4.0 : 8.0) + 16.0);
}

double populationLattices() {
  // Single precision always runs in place (lbm/Solver.cpp, Solver::create); double runs in place
  // with the solver's default kernel, which every harness path uses.
  return lbm::isInPlace(lbm::SolverConfig{}.kernel) ? 1.0 : 2.0;
}

double physicalMemoryBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize) : 0.0;
}

std::string latticeMemoryProblem(const std::string& setting, double cellsPerDiameter, double bytes,
                                 double memory) {
  if (memory <= 0.0 || bytes <= 0.9 * memory)
    return "";
  constexpr double kGiB = 1073741824.0;
  return fmt::format("{}: the LBM lattice would need about {:.3g} GiB, more than 90 % of this "
                     "machine's memory ({:.3g} GiB); allowed: a resolution up to about {:.3g} cells per "
                     "diameter for this box",
                     setting, bytes / kGiB, memory / kGiB,
                     cellsPerDiameter * std::cbrt(0.9 * memory / bytes));
}

} // namespace harness
