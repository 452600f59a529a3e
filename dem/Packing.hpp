// Packing: a set of spheres in a box, and the permeability problem posed on it.
// This is the contract between the harness and both fluid models for fixed-bed questions
// (`porebench permeability`, the permeability and bed suites). Everything is SI.
#pragma once

#include "dem/Vec3.hpp"

#include <array>
#include <string>
#include <vector>

namespace dem {

struct Box {
  Vec3 lo, hi;
  Vec3 size() const { return hi - lo; }
  double volume() const {
    const Vec3 s = size();
    return s.x * s.y * s.z;
  }
};

struct Packing {
  Box box;
  std::array<bool, 3> periodic{false, false, false};
  std::vector<Vec3> centre;   // m
  std::vector<double> radius; // m
  std::size_t size() const { return centre.size(); }
};

// Fixed-bed permeability. Darcy: k = mu * U_s / |grad p| with U_s the superficial velocity along
// `axis`. If periodic[axis], the flow is driven by a mean pressure gradient (PNM: a pressure jump
// across the periodic boundary; LBM: a body force); otherwise the two faces normal to `axis` are
// inlet and outlet and the remaining non-periodic faces are no-slip walls.
struct PermeabilityProblem {
  Packing packing;
  int axis = 2;              // 0 = x, 1 = y, 2 = z
  double viscosity = 1.8e-5; // Pa s
  double density = 1.2;      // kg/m^3 (only the inertial term and LBM Mach/Re bookkeeping use it)
};

struct PermeabilityResult {
  double permeability_m2 = 0.0;
  double k_over_d2 = 0.0; // k / d_mean^2, d_mean the mean sphere diameter
  double porosity = 0.0;
  double pressure_drop_pa = 0.0; // over the box length along the axis
  double flow_rate_m3_s = 0.0;
  double force_balance_rel_error = 0.0; // |sum of fluid forces on particles and walls - dP A| / (dP A)
  double wall_s = 0.0;
  // Cost split by component, seconds (e.g. "tessellation", "geometry", "factorisation", "solve",
  // "forces" for PNM; "mapping", "collide_stream", "momentum_exchange" for LBM).
  std::vector<std::pair<std::string, double>> component_wall_s;
  // Model-specific diagnostics worth reporting (counts of excluded pores, iterations, tau, ...).
  std::vector<std::pair<std::string, double>> diagnostics;
};

} // namespace dem
