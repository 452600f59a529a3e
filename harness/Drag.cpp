// Drag: the flux-controlled fixed-bed drag (design in harness/Drag.hpp).
#include "harness/Drag.hpp"

#include <cmath>
#include <stdexcept>

namespace harness {

std::vector<std::string> assignmentKeys(const std::vector<std::string>& assignments) {
  std::vector<std::string> keys;
  for (const auto& a : assignments)
    keys.push_back(a.substr(0, a.find('=')));
  return keys;
}

DragResult fixedBedDrag(const FluidModelRow& model, const dem::PermeabilityProblem& problem, std::any options,
                        double reynolds, const std::vector<std::string>& keysSet, int threads) {
  if (!model.drag || !model.prepareDrag)
    throw std::invalid_argument("--fluid \"" + model.name + "\": this fluid model has no drag run");
  if (!problem.packing.periodic[problem.axis])
    throw std::invalid_argument("--periodic: the flow axis must be periodic for the fixed-array drag (the "
                                "mean pressure gradient is carried by the particles alone); allowed: "
                                "--periodic including --axis, e.g. x,y,z");
  if (!(reynolds > 0.0) || !(reynolds <= 1000.0) || !std::isfinite(reynolds))
    throw std::invalid_argument("--reynolds: allowed: 0 < Re <= 1000 (the range of Beetstra et al. 2007)");
  const dem::Packing& pk = problem.packing;
  double d = 0.0, solid = 0.0;
  for (double r : pk.radius) {
    d += 2.0 * r / static_cast<double>(pk.size());
    solid += 4.0 / 3.0 * M_PI * r * r * r;
  }
  const double volume = pk.box.volume();
  const double length = pk.box.size()[problem.axis];
  const double area = volume / length;
  const double mu = problem.viscosity;
  const double target = reynolds * mu / (problem.density * d);

  model.prepareDrag(options, problem, reynolds, keysSet);
  DragResult r;
  r.fluid = model.drag(problem, options, target, threads);
  r.reynoldsTarget = reynolds;
  r.porosity = 1.0 - solid / volume;
  r.superficialVelocity = r.fluid.flow_rate_m3_s / area;
  if (!(r.superficialVelocity > 0.0) || !(r.fluid.pressure_drop_pa > 0.0))
    throw std::runtime_error("drag (" + model.name + "): no net flow along the axis (blocked packing?)");
  r.reynolds = problem.density * r.superficialVelocity * d / mu;
  const double forceTotal = r.fluid.pressure_drop_pa / length * volume / static_cast<double>(pk.size());
  r.normalizedTotalForce = forceTotal / (3.0 * M_PI * mu * d * r.superficialVelocity);
  r.normalizedDrag = r.porosity * r.normalizedTotalForce;
  return r;
}

} // namespace harness
