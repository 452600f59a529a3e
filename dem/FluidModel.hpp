// FluidModel: the interface through which a fluid model (dempnm::PnmFluidModel,
// lbm::LbmFluidModel) couples to the DEM engine. Only `dem` types cross it, all in SI.
//
// Each fluid step the Simulation calls exchange(): the model reads particle positions, velocities
// and radii and writes the hydrodynamic force and torque on every particle into `force`/`torque`
// (overwriting them). The DEM then sub-cycles for fluidTimeStep() holding that force constant
// (explicit sequential coupling, the paper's Fig. 2).
#pragma once

#include "dem/Vec3.hpp"

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace dem {

struct ParticleStateView {
  std::span<const Vec3> position;        // m
  std::span<const Vec3> velocity;        // m/s
  std::span<const Vec3> angularVelocity; // rad/s
  std::span<const double> radius;        // m
  double time = 0.0;                     // s
  std::span<const double> mass;          // kg; empty where the caller does not know it
};

class FluidModel {
public:
  virtual ~FluidModel() = default;
  virtual std::string name() const = 0;
  // Fluid time step in s; the DEM sub-cycles round(fluidTimeStep / dt_dem) steps in between.
  virtual double fluidTimeStep() const = 0;
  virtual void exchange(const ParticleStateView& state, std::span<Vec3> force, std::span<Vec3> torque) = 0;
  // Accumulated wall time per named component, seconds.
  virtual std::vector<std::pair<std::string, double>> componentWallSeconds() const = 0;
  // Mean interstitial fluid velocity after the last exchange, lab frame, m/s.
  virtual Vec3 meanFluidVelocity() const = 0;
  // Numbers worth reporting after a run (model-specific names, SI or dimensionless).
  virtual std::vector<std::pair<std::string, double>> diagnostics() const = 0;
};

} // namespace dem
