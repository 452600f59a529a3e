// Units: see Units.hpp.
#include "lbm/Units.hpp"

#include "lbm/Solver.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lbm {

Units::Units(double dx, double tau, double nu, double rho) : dx_(dx), dt_(0.0), tau_(tau), rho_(rho) {
  if (!(dx > 0.0))
    throw std::invalid_argument("lbm: cell size must be > 0 (check the resolution and the diameters)");
  if (!(nu > 0.0))
    throw std::invalid_argument(
        "lbm: kinematic viscosity must be > 0 (check the fluid viscosity and density)");
  if (!(tau > 0.5))
    throw std::invalid_argument("lbm: tau must be > 0.5 (lattice viscosity (tau - 1/2)/3 > 0)");
  dt_ = latticeViscosity() * dx * dx / nu;
}

double Units::mach(double latticeSpeed) {
  return latticeSpeed * std::sqrt(3.0);
}

void Units::checkStability(Collision collision, double peakSpeed, const std::string& keys) const {
  const TauRange r = stableTauRange(collision);
  if (tau_ < r.lo || tau_ > r.hi) {
    std::ostringstream m;
    m << "lbm: tau = " << tau_ << " is outside the stable range [" << r.lo << ", " << r.hi << "] for "
      << toString(collision) << "; change " << keys;
    throw std::invalid_argument(m.str());
  }
  const double ma = mach(velocityToLattice(peakSpeed));
  if (ma > 0.1) {
    std::ostringstream m;
    m << "lbm: Mach number " << ma << " > 0.1 (peak speed " << peakSpeed
      << " m/s = " << velocityToLattice(peakSpeed) << " lu at dx = " << dx_ << " m, dt = " << dt_
      << " s); raise tau or the resolution, or lower the speed: change " << keys;
    throw std::invalid_argument(m.str());
  }
}

std::string Units::describe(double diameter, double speed, double nu) const {
  std::ostringstream m;
  m << "lbm units: dx = " << dx_ << " m, dt = " << dt_ << " s, tau = " << tau_
    << ", nu_lu = " << latticeViscosity() << ", cells per diameter = " << diameter / dx_
    << ", Mach = " << mach(velocityToLattice(speed)) << ", Re = " << speed * diameter / nu;
  return m.str();
}

} // namespace lbm
