// Permeability.cpp: the public fixed-bed entry points (see Permeability.hpp) on top of FlowNetwork.
#include "dempnm/Permeability.hpp"

#include "dem/Stopwatch.hpp"
#include "dempnm/Conductance.hpp"
#include "dempnm/FlowNetwork.hpp"

#include <cmath>
#include <stdexcept>

namespace dempnm {

dem::PermeabilityResult computePermeability(const dem::PermeabilityProblem& problem,
                                            const PnmOptions& options) {
  const dem::Stopwatch stopwatch(dem::Stopwatch::Clocks::Wall);
  if (!(options.pressureDrop > 0.0) || !std::isfinite(options.pressureDrop))
    throw std::invalid_argument("pnm: PnmOptions::pressureDrop must be a finite value > 0 Pa");
  FlowNetwork net(problem, options);
  net.solve(options.pressureDrop);
  net.computeForces();
  dem::PermeabilityResult r = net.result();
  r.wall_s = stopwatch.wallSeconds();
  return r;
}

FluxControlResult solveForSuperficialVelocity(const dem::PermeabilityProblem& problem,
                                              double superficialVelocity, const PnmOptions& options,
                                              const FluxControlOptions& control) {
  const dem::Stopwatch stopwatch(dem::Stopwatch::Clocks::Wall);
  if (!(superficialVelocity > 0.0) || !std::isfinite(superficialVelocity))
    throw std::invalid_argument("pnm flux control: the superficial velocity must be a finite value > 0 m/s");
  if (!(control.relaxation > 0.0 && control.relaxation <= 1.0))
    throw std::invalid_argument("pnm flux control: relaxation must be in (0, 1]");
  if (!(control.tolerance > 0.0))
    throw std::invalid_argument("pnm flux control: tolerance must be > 0");
  FlowNetwork net(problem, options);
  FluxControlResult out;
  double dp = control.initialPressureDrop > 0.0 ? control.initialPressureDrop : options.pressureDrop;
  if (!(dp > 0.0))
    throw std::invalid_argument("pnm flux control: the initial pressure drop must be > 0 Pa");
  // Paper Fig. 4: dP_{n+1} = dP_n + delta (dP_n U* / U_n - dP_n), from the previous value.
  for (out.iterations = 1; out.iterations <= control.maxIterations; ++out.iterations) {
    net.solve(dp);
    const double u = net.superficialVelocity();
    if (!(u > 0.0))
      throw std::runtime_error("pnm flux control: no flow through the bed at dP = " + std::to_string(dp) +
                               " Pa (iteration " + std::to_string(out.iterations) + ")");
    if (std::abs(u - superficialVelocity) <= control.tolerance * superficialVelocity) {
      out.converged = true;
      break;
    }
    dp += control.relaxation * (dp * superficialVelocity / u - dp);
  }
  if (!out.converged)
    --out.iterations;
  net.computeForces();
  out.result = net.result();
  out.result.wall_s = stopwatch.wallSeconds();
  out.result.diagnostics.emplace_back("flux_control_iterations", out.iterations);
  out.pressureDrop = net.pressureDrop();
  out.superficialVelocity = net.superficialVelocity();
  return out;
}

std::vector<std::string> conductanceLawNames() {
  std::vector<std::string> names;
  for (const ConductanceLaw& law : conductanceLaws())
    names.emplace_back(law.name);
  return names;
}

} // namespace dempnm
