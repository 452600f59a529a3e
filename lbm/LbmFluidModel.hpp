// LbmFluidModel: the D3Q19 solver as a dem::FluidModel for coupled DEM-LBM runs (design.md data
// flow). Everything crossing this interface is SI; the single Units object converts.
//
// One exchange() = one LBM step of Units::dt: particles are converted to lattice units and
// re-mapped (covering/refilling), the step runs (moving bounce-back, Galilean-invariant momentum
// exchange of Wen et al. 2014), and force and torque come back in SI. The Simulation sub-cycles
// the DEM round(fluidTimeStep / dt_DEM) times in between with the force held.
//
// Domain: every periodic axis wraps; every non-periodic axis gets no-slip wall layers whose
// half-way wall lies on the box face. Optional driving: a uniform body force density G (N/m^3) on
// the fluid nodes (Guo forcing), the same flow as a mean pressure gradient -dp/dx = G; with
// addGradientForce the mean-gradient share G V_p (absent from the periodic lattice's momentum
// exchange, physics.md 3.1) is added to each particle so that N F_tot = G V.
//
// At construction the model logs dx, dt, tau, nu_lu, cells per diameter, Mach and Re of
// `expectedSpeed`, and throws std::invalid_argument naming the scene keys to change when tau is
// outside the stable range of the collision or Mach > 0.1. During the run, a health check every
// healthEvery steps throws DivergenceError (Solver.hpp) naming the step, the cell and the fix.
#pragma once

#include "dem/FluidModel.hpp"
#include "dem/Packing.hpp"
#include "lbm/Permeability.hpp"

#include <array>
#include <iosfwd>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lbm {

class Solver;
class Units;

struct LbmFluidConfig {
  dem::Box box;
  std::array<bool, 3> periodic{true, true, true};
  double density = 0.0;       // kg/m^3
  double viscosity = 0.0;     // Pa s (dynamic)
  double diameter = 0.0;      // m, reference particle diameter (sets dx with options.resolution)
  double expectedSpeed = 0.0; // m/s, the largest fluid speed expected (Mach and Re check)
  dem::Vec3 bodyForce;        // N/m^3
  bool addGradientForce = true;
  LbmOptions options;   // resolution, collision, boundary law, precision, tau, magic
  int healthEvery = 50; // steps between NaN/Mach checks
  // Scene keys named in error messages.
  std::string tauKey = "[lbm] tau";
  std::string resolutionKey = "[lbm] resolution";
  std::string speedKey = "the flow velocity";
};

class LbmFluidModel : public dem::FluidModel {
public:
  // Throws std::invalid_argument for a bad configuration (message names the key). Logs the
  // derived numbers to `log` (nullptr: no log).
  LbmFluidModel(const LbmFluidConfig& config, std::ostream* log);
  ~LbmFluidModel() override;

  std::string name() const override { return "lbm"; }
  double fluidTimeStep() const override;
  void exchange(const dem::ParticleStateView& state, std::span<dem::Vec3> force,
                std::span<dem::Vec3> torque) override;
  std::vector<std::pair<std::string, double>> componentWallSeconds() const override;

  const Units& units() const { return *units_; }
  long long steps() const { return steps_; }
  // Total fluid momentum (kg m/s) and mass (kg) over fluid nodes, SI.
  dem::Vec3 fluidMomentum() const;
  double fluidMass() const;

private:
  LbmFluidConfig config_;
  std::unique_ptr<Units> units_;
  std::unique_ptr<Solver> solver_;
  double offset_[3] = {0.5, 0.5, 0.5};
  long long steps_ = 0;
};

} // namespace lbm
