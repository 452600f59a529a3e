// CellMethods: the two fluid models of the periodic cell (design in CellMethods.hpp).
#include "harness/comparison/CellMethods.hpp"

#include "dempnm/PnmFluidModel.hpp"
#include "harness/models/FluidModels.hpp"
#include "lbm/LbmFluidModel.hpp"
#include "lbm/Solver.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace harness::comparison {
namespace {

dem::Box cellBox(const CellParameters& cell) {
  const double l = cell.side();
  return dem::Box{{0.0, 0.0, 0.0}, {l, l, l}};
}

} // namespace

// Lattice slip from the density-variation budget (CellMethods.hpp), then tau from
// nu_lu = U_s,lu N / Re, tau = 3 nu_lu + 1/2, capped at maxTau and floored at the collision's
// lbm::stableTauRange (0.505 TRT, 0.5005 regularised); at the floor or the cap the lattice slip
// follows from tau instead.
lbm::LbmFluidConfig lbmConfig(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& s) {
  lbm::LbmFluidConfig c;
  c.box = cellBox(cell);
  c.periodic = {true, true, true};
  c.diameter = cell.diameter;
  c.viscosity = flow.viscosity;
  c.density = flow.density;
  c.expectedSpeed = flow.superficialSlip / cell.porosity;
  c.bodyForce = {0.0, 0.0, cell.driveGradient()};
  c.addGradientForce = true;
  c.options.resolution = s.resolution;
  c.options.collision = flow.reynolds >= s.regularisedFromRe ? lbm::Collision::Regularised : s.collision;
  c.options.boundaryLaw = lbm::BoundaryLaw::Bouzidi;
  c.options.precision = lbm::precisionFromName(s.precision);
  const double dragCoefficient =
      cell.driveGradient() * cell.diameter / (flow.density * flow.superficialSlip * flow.superficialSlip);
  const double latticeSlip =
      std::min(s.maxLatticeSlip, std::sqrt(s.densityVariation / (3.0 * dragCoefficient)));
  const double nuLu = latticeSlip * s.resolution / flow.reynolds;
  c.options.tau = std::clamp(3.0 * nuLu + 0.5, lbm::stableTauRange(c.options.collision).lo, s.maxTau);
  c.options.magic = s.magic;
  c.tauKey = "LbmSettings::maxTau / densityVariation (harness/comparison/CellMethods.hpp)";
  c.resolutionKey = "SuiteParameters::resolution (harness/suites/PeriodicCellSuite.cpp)";
  c.speedKey = "the Reynolds number";
  c.averageForceOverTwoSteps = s.averageForceOverTwoSteps;
  c.developFlowMaxSteps = s.developFlowMaxSteps;
  c.developFlowRampRelaxations = s.developFlowRampRelaxations;
  return c;
}

MethodFactory pnmMethod(const CellParameters& cell, const FlowPoint& flow, const PnmSettings& settings) {
  if (!(settings.fluidTimeStep > 0.0))
    throw std::invalid_argument("pnmMethod: PnmSettings::fluidTimeStep must be > 0 s");
  return [cell, flow, settings](const dem::Scene& scene) {
    dempnm::PnmFluidConfig o;
    o.network.inertial = settings.inertial;
    o.box = cellBox(cell);
    o.periodic = {true, true, settings.periodicFlowAxis};
    o.viscosity = flow.viscosity;
    o.density = flow.density;
    o.fluidTimeStep = settings.fluidTimeStep;
    o.retessellationFraction = settings.retessellationFraction;
    o.initialPressureDrop = cell.driveGradient() * cell.side();
    o.targetForce = cell.buoyantWeight() * static_cast<double>(scene.particles.size());
    o.boundaryDrag = settings.boundaryDrag;
    o.largePoreFactor = settings.largePoreFactor;
    o.volumeChangeSources = settings.volumeChangeSources;
    o.forceJumpDiagnostics = settings.forceJumpDiagnostics;
    o.fluxDiagnostics = settings.fluxDiagnostics;
    return CoupledMethod{"pnm", buildFluidModel("pnm", o)};
  };
}

MethodFactory lbmMethod(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& settings) {
  const lbm::LbmFluidConfig config = lbmConfig(cell, flow, settings);
  return [config](const dem::Scene&) { return CoupledMethod{"lbm", buildFluidModel("lbm", config)}; };
}

} // namespace harness::comparison
