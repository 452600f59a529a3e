// Units: the one place where SI and lattice units meet (FluidX3D-style). Lattice units:
// dx = dt = 1 and the reference density rho0 = 1. Given the cell size dx (m), the relaxation time
// tau and the kinematic viscosity nu (m^2/s), the time step follows from nu_lu = (tau - 1/2)/3:
// dt = nu_lu dx^2 / nu. Nothing in lattice units leaves lbm/.
#pragma once

#include "lbm/Permeability.hpp"

#include <string>

namespace lbm {

class Units {
public:
  Units(double dx, double tau, double kinematicViscosity, double density);

  double dx() const { return dx_; } // m
  double dt() const { return dt_; } // s
  double tau() const { return tau_; }
  double latticeViscosity() const { return (tau_ - 0.5) / 3.0; }

  double lengthToSi(double lu) const { return lu * dx_; }
  double lengthToLattice(double m) const { return m / dx_; }
  double velocityToSi(double lu) const { return lu * dx_ / dt_; }
  double velocityToLattice(double ms) const { return ms * dt_ / dx_; }
  double angularVelocityToLattice(double rads) const { return rads * dt_; }
  double forceToSi(double lu) const { return lu * rho_ * dx_ * dx_ * dx_ * dx_ / (dt_ * dt_); }
  double torqueToSi(double lu) const { return forceToSi(lu) * dx_; }
  double pressureToSi(double lu) const { return lu * rho_ * dx_ * dx_ / (dt_ * dt_); }
  double forceDensityToLattice(double nPerM3) const { return nPerM3 * dt_ * dt_ / (rho_ * dx_); }
  double areaToSi(double lu) const { return lu * dx_ * dx_; }

  // Mach number of a lattice speed: |u| / c_s, c_s = 1/sqrt(3).
  static double mach(double latticeSpeed);

  // Throws std::invalid_argument naming the keys to change if tau is outside the stable range
  // of `collision` or if the expected peak speed (SI) gives Mach > 0.1.
  void checkStability(Collision collision, double expectedPeakSpeed, const std::string& keys) const;

  // One line: dx, dt, tau, nu_lu, Mach of `speed`, cells per diameter, Re.
  std::string describe(double diameter, double speed, double kinematicViscosity) const;

private:
  double dx_, dt_, tau_, rho_;
};

} // namespace lbm
