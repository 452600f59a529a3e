// CellMethods: the two fluid models of the periodic cell (design in CellMethods.hpp).
#include "harness/comparison/CellMethods.hpp"

#include "dempnm/PnmCoupling.hpp"
#include "lbm/LbmCoupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace harness::comparison {
namespace {

dem::Box cellBox(const CellParameters& cell) {
  const double l = cell.side();
  return dem::Box{{0.0, 0.0, 0.0}, {l, l, l}};
}

// tau from the target lattice slip: nu_lu = U_s,lu N / Re, tau = 3 nu_lu + 1/2, capped at maxTau and
// floored at 0.505 (lbm::stableTauRange).
lbm::LbmCouplingOptions lbmOptions(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& s) {
  lbm::LbmCouplingOptions o;
  o.box = cellBox(cell);
  o.diameter = cell.diameter;
  o.resolution = s.resolution;
  o.viscosity = flow.viscosity;
  o.density = flow.density;
  const double nuLu = s.latticeSlip * s.resolution / flow.reynolds;
  o.tau = std::clamp(3.0 * nuLu + 0.5, 0.505, s.maxTau);
  o.precision = lbm::precisionFromName(s.precision);
  o.bodyForce = {0.0, 0.0, cell.driveGradient()};
  o.addGradientForce = true;
  return o;
}

} // namespace

double lbmFluidTimeStep(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& settings) {
  return lbm::LbmCoupling::timeStepFor(lbmOptions(cell, flow, settings));
}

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

MethodFactory lbmMethod(const CellParameters& cell, const FlowPoint& flow, const LbmSettings& settings) {
  const lbm::LbmCouplingOptions o = lbmOptions(cell, flow, settings);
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
