// CellMethods: how the periodic-cell comparison builds its two fluid models, DEM-PNM and DEM-LBM,
// from the modules' public classes (dempnm::PnmFluidModel, lbm::LbmFluidModel), with
// the drive of the cell (harness/comparison/CoupledRun.hpp) translated into each model's terms:
// - PNM: periodic in x, y and z, the pressure difference a jump across the z period (default), or
//   periodic in x and y with inlet (bottom) and outlet (top) at fixed pressures (the paper's
//   set-up, a sensitivity case); the pressure difference starts at G L_z and is relaxed each fluid
//   step so that the particle-fluid force balances the bed's buoyant weight (the paper's "suitable pressure
//   difference", Fig. 4 style relaxation with delta = 0.5 applied to the force instead of the flow rate).
// - LBM: fully periodic, Guo body force G on the fluid, plus G V_p on each particle. The
//   defaults of lbm::LbmFluidConfig that the cell relies on (LbmFluidModel.hpp): the force averaged
//   over two LBM steps, the sub-grid lubrication, and the fluid mass kept by the particle boundary
//   (no damping, no global mass correction, issue 12). TRT below LbmSettings::regularisedFromRe
//   (Re = 100), the regularised operator from there up.
#pragma once

#include "harness/comparison/CoupledRun.hpp"
#include "lbm/LbmFluidModel.hpp"

namespace harness::comparison {

struct PnmSettings {
  // Re-tessellate when a particle has moved more than this fraction of its radius since the last
  // tessellation (or crossed the non-periodic z faces); 0 = every fluid step.
  double retessellationFraction = 0.1;
  double fluidTimeStep = 0.0; // s; 0 = the default of the suite (a tenth of the relaxation time)
  bool inertial = true;       // the inertial throat term of the paper's Eq. 5
  // Periodic in z with the pressure difference as a jump across the period (the LBM's problem,
  // issue 16 item 1); false: the paper's fixed-pressure bottom and top faces.
  bool periodicFlowAxis = true;
  bool boundaryDrag = true; // Rong et al. 2013 drag in large inlet/outlet pores (paper 2.2; faces only)
  double largePoreFactor = 3.0;
  // Issue 16 item 5 (dempnm::PnmFluidConfig): the paper's sum q = 0 instead of -dV/dt (a sensitivity
  // case), and the diagnostics of the force jump per re-tessellation and of the fixed-bed flux (an
  // extra solve per re-tessellation and per exchange; they change no force; the suite turns them on
  // at the Re of its checks).
  bool volumeChangeSources = true;
  bool forceJumpDiagnostics = false;
  bool fluxDiagnostics = false;
};

struct LbmSettings {
  double resolution = 8.0; // cells per diameter
  // The lattice speed (and with the Re, tau) comes from a density-variation budget, not from
  // Mach alone: the pore-scale pressure differences of the cell are ~G d, in lattice units a
  // density spread 3 G_lu d_lu = 3 C u_lu^2, C = G d / (rho_f U_s^2) the cell's drag coefficient at
  // the nominal superficial slip U_s, so u_lu = sqrt(densityVariation / (3 C)), at most
  // maxLatticeSlip. Measured at Re = 1, N = 8: a lattice slip of 0.01 (the first choice) gave
  // densities 0.87-1.14 and |u| up to 0.25 lu; 0.003 (what 1 % gives) 0.98-1.02 and 0.05 lu.
  double densityVariation = 0.01;
  double maxLatticeSlip = 0.03;
  double maxTau = 1.0; // tau is min(maxTau, from the lattice slip)
  std::string precision = "double";
  // TRT magic parameter: 1/4, the "most stable" choice (physics.md 5.2); with 3/16 the Re = 100 run
  // at 8 cells per diameter (tau = 0.505) diverged within 100 steps (docs/comparison.md).
  double magic = 0.25;
  // Collision operator (lbm::Collision): TRT below regularisedFromRe, the recursive regularised
  // operator (Malaspinas 2015) from it up. 100: on the fixed array at Re = 100, 16 cells/d, TRT at
  // tau 0.505 diverged where the regularised operator stayed bounded; at Re = 10, 12 cells/d both
  // stayed bounded over the developed start and 300 coupled steps (docs/lbm.md, 'Coupled cell at
  // Re >= 10'), so TRT, the operator of every earlier run, is kept there.
  lbm::Collision collision = lbm::Collision::Trt;
  double regularisedFromRe = 100.0;
  bool averageForceOverTwoSteps = true; // lbm::LbmFluidConfig (off only to show why it is on)
  // Develop the flow through the initial packing at rest first (lbm::LbmFluidConfig), at most
  // this many lattice steps: both methods then start from the steady flow through the packing.
  long long developFlowMaxSteps = 4000;
  // The body force of that stage rises over so many drive times T = rho_f u / |G| (lbm::LbmFluidConfig
  // developFlowRampRelaxations; 0: its fixed developFlowRampSteps, 1000). T is 3-30 lattice steps in
  // the quick cell, so the fixed ramp was 65-80 % of the LBM's steps; the developed state is the same
  // to 2e-3 (tests/harness/CellDevelopmentTest.cpp, docs/comparison.md).
  double developFlowRampRelaxations = 3.0;
};

MethodFactory pnmMethod(const CellParameters& cell, const FlowPoint& flow, const PnmSettings& settings);
MethodFactory lbmMethod(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& settings);
// The lbm::LbmFluidModel configuration lbmMethod builds (for tests and diagnostics).
lbm::LbmFluidConfig lbmConfig(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& settings);

} // namespace harness::comparison
