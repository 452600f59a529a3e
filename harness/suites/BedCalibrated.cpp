// BedCalibrated.cpp: the calibrated inertial laws judged on the bed (BedCalibrated.hpp).
#include "harness/suites/BedCalibrated.hpp"

#include "dem/Stopwatch.hpp"
#include "dempnm/Permeability.hpp"
#include "harness/Metrics.hpp"
#include "harness/Output.hpp"
#include "harness/models/FluidModels.hpp"

#include <algorithm>

namespace harness::bed {

const std::vector<CalibratedLaw>& calibratedLaws() {
  // C_I fitted on the calibration set (BedCalibrated.hpp; docs/pnm.md 'Inertial factor') at each
  // law's default shape factor (0.7007 / 1.1769, dempnm/Conductance.hpp): thompson_fogler 0.546 /
  // 0.474, 0.516 / 0.462, 0.443 / 0.420 (eps 0.40, 0.45, 0.50 at Re_p 100 / 300) -> 0.477;
  // thompson_fogler_series 0.555 / 0.478, 0.508 / 0.460, 0.421 / 0.412 -> 0.472. (At C_s = 1 they were
  // 0.380 and 0.508.)
  static const std::vector<CalibratedLaw> laws{{"thompson_fogler", 0.477}, {"thompson_fogler_series", 0.472}};
  return laws;
}

std::vector<CaseResult> calibratedLawCases(const dem::PermeabilityProblem& problem, double weightPerArea,
                                           double area, double diameter, double uMfReference,
                                           const std::function<double(double)>& dpReference,
                                           const std::string& referenceSource,
                                           const std::vector<double>& velocity) {
  std::vector<CaseResult> out;
  const double height = problem.packing.box.size()[problem.axis];
  // The suite's velocities start near Re_p 20; Re_p 1, 3 and 10 are added so the curve spans the
  // target's range 1-300.
  std::vector<double> speeds;
  for (double re : {1.0, 3.0, 10.0})
    speeds.push_back(re * problem.viscosity / (problem.density * diameter));
  speeds.insert(speeds.end(), velocity.begin(), velocity.end());
  std::sort(speeds.begin(), speeds.end());
  for (const CalibratedLaw& law : calibratedLaws()) {
    dem::Stopwatch clock;
    dempnm::PnmOptions opts;
    opts.conductance = law.viscous;
    opts.pressureDrop = weightPerArea;
    const double k = fluidPermeability("pnm", problem, opts).permeability_m2;
    opts.inertial = true;
    opts.inertialLaw = "paper_eq5";
    opts.inertialFactor = law.inertialFactor;
    const double umf = fluidPermeability("pnm", problem, opts).flow_rate_m3_s / area;
    const std::string tag =
        law.viscous + "_eq5_ci" + std::to_string(static_cast<int>(law.inertialFactor * 1000));
    CaseResult u;
    u.name = "u_mf_calibrated_" + tag + "_vs_ergun_layered";
    u.method = "pnm";
    u.params = {{"inertial_factor", law.inertialFactor}, {"pressure_drop_pa", weightPerArea}};
    u.metrics = {{"u_mf_m_s", umf},
                 {"k_over_d2_viscous", k / (diameter * diameter)},
                 {"re_mf", problem.density * umf * diameter / problem.viscosity},
                 {"rel_error", metrics::relativeError(umf, uMfReference)}};
    u.reference = ReferenceValue{uMfReference, referenceSource};
    u.tolerance = 0.10;
    u.pass = metrics::relativeError(umf, uMfReference) <= 0.10;
    u.effects = {"inertial_throat_term"};
    recordCost(u, clock);
    out.push_back(u);

    // dP-U by flux control, started from the Forchheimer form through k and u_mf.
    dem::Stopwatch curveClock;
    const double a = problem.viscosity * height / k;
    const double b = std::max(0.0, (weightPerArea - a * umf) / (umf * umf));
    dempnm::FluxControlOptions control;
    control.relaxation = 1.0;
    double maxErr = 0.0, reMin = 1e300, reMax = 0.0;
    bool converged = true;
    for (double v : speeds) {
      opts.pressureDrop = a * v + b * v * v;
      const dempnm::FluxControlResult fc = dempnm::solveForSuperficialVelocity(problem, v, opts, control);
      converged = converged && fc.converged;
      const double re = problem.density * v * diameter / problem.viscosity;
      if (re >= 1.0 - 1e-9 && re <= 300.0) {
        maxErr = std::max(maxErr, metrics::relativeError(fc.pressureDrop, dpReference(v)));
        reMin = std::min(reMin, re);
        reMax = std::max(reMax, re);
      }
    }
    CaseResult c;
    c.name = "dp_curve_calibrated_" + tag + "_vs_ergun_layered";
    c.method = "pnm";
    c.params = {{"inertial_factor", law.inertialFactor}, {"points", static_cast<double>(speeds.size())}};
    c.metrics = {{"max_rel_error", maxErr}, {"re_p_min_judged", reMin}, {"re_p_max_judged", reMax}};
    c.reference = ReferenceValue{dpReference(velocity.back()), referenceSource + ", at the largest U (Pa)"};
    c.tolerance = 0.20;
    c.pass = maxErr <= 0.20 && converged;
    c.effects = {"inertial_throat_term"};
    recordCost(c, curveClock);
    out.push_back(c);
  }
  return out;
}

} // namespace harness::bed
