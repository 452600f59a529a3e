// CellMethods: how the periodic-cell comparison builds its two fluid models, DEM-PNM and DEM-LBM,
// from the modules' public classes (dempnm::PnmCoupling, lbm::LbmFluidModel — the LBM engineer's class), with
// the drive of the cell (harness/comparison/CoupledRun.hpp) translated into each model's terms:
// - PNM: periodic in x and y, inlet (bottom) and outlet (top) at fixed pressures; the pressure
//   difference starts at G L_z and is relaxed each fluid step so that the particle-fluid force
//   balances the bed's buoyant weight (the paper's "suitable pressure difference", Fig. 4 style
//   relaxation with delta = 0.5 applied to the force instead of the flow rate).
// - LBM: fully periodic, Guo body force G on the fluid, plus G V_p on each particle.
// Each factory returns a CoupledMethod whose meanFluidVelocityZ hook reads the model's mean
// interstitial fluid velocity (SI).
#pragma once

#include "harness/comparison/CoupledRun.hpp"

namespace harness::comparison {

struct PnmSettings {
  // Re-tessellate when a particle has moved more than this fraction of its radius since the last
  // tessellation (or crossed the non-periodic z faces); 0 = every fluid step.
  double retessellationFraction = 0.1;
  double fluidTimeStep = 0.0; // s; 0 = the default of the suite (a tenth of the relaxation time)
  bool inertial = true;       // the inertial throat term of the paper's Eq. 5
  bool boundaryDrag = true;   // Rong et al. 2013 drag in large inlet/outlet pores (paper 2.2)
  double largePoreFactor = 3.0;
};

struct LbmSettings {
  double resolution = 8.0;   // cells per diameter
  double latticeSlip = 0.01; // target superficial slip in lattice units (sets tau with the Re)
  double maxTau = 1.0;       // tau is min(maxTau, from latticeSlip)
  std::string precision = "double";
  // TRT magic parameter: 1/4, the "most stable" choice (physics.md 5.2); with 3/16 the Re = 100 run
  // at 8 cells per diameter (tau = 0.505) diverged within 100 steps (notes/comparison.md).
  double magic = 0.25;
};

MethodFactory pnmMethod(const CellParameters& cell, const FlowPoint& flow, const PnmSettings& settings);
MethodFactory lbmMethod(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& settings);

} // namespace harness::comparison
