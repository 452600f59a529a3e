// LbmCoupling: the D3Q19 solver as a dem::FluidModel for coupled DEM-LBM dynamics in a fully
// periodic box driven by a body force (issue 5; written by the comparison engineer on top of
// lbm::Solver, lbm::Units and lbm::Geometry).
//
// One exchange = one LBM step of Units::dt (the DEM sub-cycles round(dt / dt_DEM) steps in
// between with the force held): the particles are converted to lattice units (centre, radius,
// velocity, angular velocity), mapped (covering/refilling, Solver.hpp), the step runs (moving
// bounce-back, Galilean-invariant momentum exchange of Wen et al. 2014, Guo forcing), and the
// momentum-exchange force and torque come back in SI.
//
// Drive (physics.md 5.5): a Guo body force density G (N/m^3) on the fluid nodes is the same flow as
// a mean pressure gradient -dp/dz = G; the periodic lattice's momentum exchange then gives the
// particles F_d = eps F_tot only, so the mean-gradient force G V_p (the buoyancy-like part of a
// real pressure gradient) is added to each particle when addGradientForce is set. Then
// N F_tot = G V, as for the pore network with a pressure difference G L.
//
// Lattice: cell size dx = L / round(L / (d / resolution)) along x (every side must hold a whole
// number of cells); node (i, j, k) sits at lo + (i + 1/2) dx. Lattice units stay in this file.
#pragma once

#include "dem/FluidModel.hpp"
#include "dem/Packing.hpp"
#include "lbm/Permeability.hpp"

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lbm {

class Solver;
class Units;

struct LbmCouplingOptions {
  dem::Box box;              // fully periodic
  double diameter = 0.0;     // m, sets dx with resolution
  double resolution = 8.0;   // cells per diameter
  double viscosity = 0.0;    // Pa s
  double density = 0.0;      // kg/m^3
  double tau = 1.0;          // relaxation time (lu)
  double magic = 3.0 / 16.0; // TRT Lambda
  Collision collision = Collision::Trt;
  BoundaryLaw boundaryLaw = BoundaryLaw::Bouzidi;
  Precision precision = Precision::Double;
  dem::Vec3 bodyForce; // G, N/m^3
  bool addGradientForce = true;
  double maxLatticeSpeed = 0.3; // health check: |u| in lu beyond which the run stops
  int healthEvery = 50;         // steps between health checks
};

class LbmCoupling : public dem::FluidModel {
public:
  // Throws std::invalid_argument naming the option (box not a whole number of cells, tau range,
  // non-positive viscosity, density, diameter or resolution).
  explicit LbmCoupling(const LbmCouplingOptions& options);
  ~LbmCoupling() override;

  // The fluid step the options give, without building the lattice (s).
  static double timeStepFor(const LbmCouplingOptions& options);

  std::string name() const override { return "lbm"; }
  double fluidTimeStep() const override;
  void exchange(const dem::ParticleStateView& state, std::span<dem::Vec3> force,
                std::span<dem::Vec3> torque) override;
  std::vector<std::pair<std::string, double>> componentWallSeconds() const override;

  // Mean interstitial fluid velocity (mass-weighted over fluid nodes), SI, after the last step.
  dem::Vec3 meanFluidVelocity() const;
  std::vector<std::pair<std::string, double>> diagnostics() const;

private:
  LbmCouplingOptions options_;
  std::unique_ptr<Solver> solver_;
  std::unique_ptr<Units> units_;
  int cells_[3] = {0, 0, 0};
  long long steps_ = 0;
  double maxMach_ = 0.0;
};

} // namespace lbm
