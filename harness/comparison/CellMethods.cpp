// CellMethods: the two fluid models of the periodic cell (design in CellMethods.hpp).
#include "harness/comparison/CellMethods.hpp"

#include "dempnm/PnmCoupling.hpp"
#include "lbm/LbmCoupling.hpp"
#include "lbm/LbmFluidModel.hpp"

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

// tau from the target lattice slip: nu_lu = U_s,lu N / Re, tau = 3 nu_lu + 1/2, capped at maxTau and
// floored at 0.505 (lbm::stableTauRange).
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
  c.options.collision = lbm::Collision::Trt;
  c.options.boundaryLaw = lbm::BoundaryLaw::Bouzidi;
  c.options.precision = lbm::precisionFromName(s.precision);
  const double nuLu = s.latticeSlip * s.resolution / flow.reynolds;
  c.options.tau = std::clamp(3.0 * nuLu + 0.5, 0.505, s.maxTau);
  c.options.magic = s.magic;
  c.tauKey = "LbmSettings::maxTau / latticeSlip (harness/comparison/CellMethods.hpp)";
  c.resolutionKey = "SuiteParameters::resolution (harness/suites/PeriodicCellSuite.cpp)";
  c.speedKey = "the Reynolds number";
  return c;
}

} // namespace

MethodFactory pnmMethod(const CellParameters& cell, const FlowPoint& flow, const PnmSettings& settings) {
  if (!(settings.fluidTimeStep > 0.0))
    throw std::invalid_argument("pnmMethod: PnmSettings::fluidTimeStep must be > 0 s");
  return [cell, flow, settings](const dem::Scene& scene) {
    dempnm::PnmCouplingOptions o;
    o.network.inertial = settings.inertial;
    o.box = cellBox(cell);
    o.periodic = {true, true, false};
    o.viscosity = flow.viscosity;
    o.density = flow.density;
    o.fluidTimeStep = settings.fluidTimeStep;
    o.retessellationFraction = settings.retessellationFraction;
    o.initialPressureDrop = cell.driveGradient() * cell.side();
    o.targetForce = cell.buoyantWeight() * static_cast<double>(scene.particles.size());
    o.boundaryDrag = settings.boundaryDrag;
    o.largePoreFactor = settings.largePoreFactor;
    auto model = std::make_unique<dempnm::PnmCoupling>(o);
    const dempnm::PnmCoupling* raw = model.get();
    CoupledMethod m;
    m.name = "pnm";
    m.model = std::move(model);
    m.meanFluidVelocityZ = [raw] { return raw->meanFluidVelocityZ(); };
    m.diagnostics = [raw] { return raw->diagnostics(); };
    return m;
  };
}

// DEM-LBM through lbm::LbmCoupling rather than lbm::LbmFluidModel: both run the same solver step,
// but LbmFluidModel's health check stops at |u| > 0.173 lu (Mach 0.3), which local spikes at moving
// boundaries tripped within 100-650 steps at every Re of the quick suite (notes/comparison.md);
// LbmCoupling stops at 0.3 lu and the suite reports the sampled peak Mach instead.
MethodFactory lbmMethod(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& settings) {
  const lbm::LbmFluidConfig config = lbmConfig(cell, flow, settings);
  lbm::LbmCouplingOptions o;
  o.box = config.box;
  o.diameter = config.diameter;
  o.resolution = config.options.resolution;
  o.viscosity = config.viscosity;
  o.density = config.density;
  o.tau = config.options.tau;
  o.magic = config.options.magic;
  o.collision = config.options.collision;
  o.boundaryLaw = config.options.boundaryLaw;
  o.precision = config.options.precision;
  o.bodyForce = config.bodyForce;
  o.addGradientForce = true;
  return [o](const dem::Scene&) {
    auto model = std::make_unique<lbm::LbmCoupling>(o);
    const lbm::LbmCoupling* raw = model.get();
    CoupledMethod m;
    m.name = "lbm";
    m.model = std::move(model);
    m.meanFluidVelocityZ = [raw] { return raw->meanFluidVelocity().z; };
    m.diagnostics = [raw] { return raw->diagnostics(); };
    return m;
  };
}

} // namespace harness::comparison
