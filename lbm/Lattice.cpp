// Lattice: see Lattice.hpp for the rule and the tolerance.
#include "lbm/Lattice.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lbm {

namespace {
constexpr double kPeriodicTolerance = 1e-6; // relative to the side: round-off only (Lattice.hpp)
}

Lattice makeLattice(const dem::Box& box, const std::array<bool, 3>& periodic, double diameter,
                    double cellsPerDiameter, const std::string& resolutionKey) {
  if (!(diameter > 0.0) || !(cellsPerDiameter > 2.0))
    throw std::invalid_argument("lbm: particle diameter must be > 0 and " + resolutionKey +
                                " (cells per diameter) > 2");
  const dem::Vec3 L = box.size();
  if (!(L.x > 0.0 && L.y > 0.0 && L.z > 0.0))
    throw std::invalid_argument("lbm: the box must have positive size on every axis");
  Lattice lattice;
  lattice.dx = diameter / cellsPerDiameter;
  int first = -1;
  for (int a = 0; a < 3 && first < 0; ++a)
    if (periodic[a]) {
      lattice.dx = L[a] / std::max(1.0, std::round(L[a] / lattice.dx));
      first = a;
    }
  for (int a = 0; a < 3; ++a) {
    const int n = std::max(1, static_cast<int>(std::lround(L[a] / lattice.dx)));
    if (periodic[a] && std::abs(n * lattice.dx - L[a]) > kPeriodicTolerance * L[a]) {
      std::ostringstream m;
      m << "lbm: periodic side "
        << "xyz"[a] << " = " << L[a] << " m is not a whole number of cells: " << L[a] / lattice.dx
        << " cells of dx = " << lattice.dx << " m (dx makes side "
        << "xyz"[first] << " = " << L[first] << " m whole); change " << resolutionKey
        << " or the box so that every periodic side is a whole number of cells";
      throw std::invalid_argument(m.str());
    }
    lattice.interior[a] = n;
    lattice.cells[a] = periodic[a] ? n : n + 2;
    lattice.offset[a] = periodic[a] ? 0.5 : -0.5;
  }
  lattice.cellsPerDiameter = diameter / lattice.dx;
  return lattice;
}

} // namespace lbm
