// ExpandedBedUmb: u_mb measured in simulation (the expanded-bed suite, issue 17; paper section 3.3,
// Tables 2 and 3). Declared in ExpandedBedParts.hpp.
//
// Per powder (H_a, d_p, rho_p) and per deposition seed, the quick bed of
// cases/expanded_bed/table1_quick.toml (583 beads, 6 x 3 x 45 d_p, scaled with d_p) is deposited
// with the gas off. The ramp's grid is placed by the run itself, never by the paper's u_mb or Eq. 11
// (the values it is judged against):
// - our u_mf: one exchange at the fixed probe velocity u_probe = 0.2 cm/s gives the packed bed's
//   dP; in the viscous (Darcy) regime dP is proportional to U, so u_mf = u_probe (W/A) / dP with
//   W = N m_p g, A the box cross-section (the velocity at which the packed bed's dP equals its weight
//   per area; Kunii & Levenspiel 1991, Fluidization Engineering, ch. 3, Eq. 1);
// - the steps u_k = u_mf r^k, r = 1.1, k = 0 ... 29, each held for `hold` seconds; over the second
//   half of each hold the bed porosity (ExpandedBedAnalysis) is sampled every 1 ms, and its standard
//   deviation sigma_k is the bubbling indicator. The ramp stops at the first step above twice the
//   threshold (the sensitivity's upper end), 3 steps (+33 %) after the first step above the threshold
//   (the cost of the fluidised steps; the double-threshold onset is then "beyond the ramp"), or when
//   the bed leaves the box (dem::InstabilityError), or when its network cannot be built or solved
//   (the reason kept in `stoppedBy`; not counted as an onset: in the first run of this ramp it
//   happened to calm beds of Table 3 case 5 below the threshold, so an onset not yet seen is then
//   only bounded from below by the last step).
// Criterion (bubblingOnset): the onset lies between the last step at or below the threshold
// kSigma = 0.004 and the first step above it (or the blown-out step); u_mb is interpolated there
// linearly in (log u, log sigma) (the geometric midpoint of the bracket for a blow-out), so its
// resolution is the bracket, one grid ratio (10 %, +-5 % about the midpoint). kSigma is 5-9x the
// sigma floor of the expanded bed (0.00045-0.00088) measured in the first quick ramps
// (docs/expanded_bed.md); the onset is reported again for kSigma / 2 and 2 kSigma. eps_mb is the
// mean porosity of the last step at or below the threshold (the last expanded state).
// The seeds' u_mb are combined as their mean and their range (combineSeeds).
#include "dem/Simulation.hpp"
#include "dempnm/PnmFluidModel.hpp"
#include "harness/Builder.hpp"
#include "harness/Interrupt.hpp"
#include "harness/suites/CaseFiles.hpp"
#include "harness/suites/ExpandedBedAnalysis.hpp"
#include "harness/suites/ExpandedBedParts.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace harness::expanded_bed {

namespace {

constexpr double kSigma = 0.004;
constexpr double kProbeVelocity = 2e-3; // m/s
constexpr double kGridRatio = 1.1;
constexpr int kMaxSteps = 30;
constexpr int kStepsAfterOnset = 3;

std::string literal(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  std::string s = o.str();
  if (s.find_first_of(".e") == std::string::npos)
    s += ".0";
  return s;
}

double cpuSeconds() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

} // namespace

Onset bubblingOnset(const std::vector<double>& velocity, const std::vector<double>& sigma, int blownOut,
                    double threshold) {
  Onset o;
  int k = blownOut;
  for (std::size_t i = 0; i < sigma.size() && (blownOut < 0 || static_cast<int>(i) < blownOut); ++i)
    if (sigma[i] > threshold) {
      k = static_cast<int>(i);
      break;
    }
  if (k < 0)
    return o; // no onset within the ramp
  o.step = k;
  o.hi = velocity[static_cast<std::size_t>(k)];
  if (k == 0)
    return o; // at or below the first step: not resolved
  const auto km = static_cast<std::size_t>(k - 1);
  o.lo = velocity[km];
  const double sLo = sigma[km], sHi = sigma[static_cast<std::size_t>(k)];
  if (k == blownOut || !std::isfinite(sHi) || !(sLo > 0.0)) {
    o.umb = std::sqrt(o.lo * o.hi);
    return o;
  }
  const double f = (std::log(threshold) - std::log(sLo)) / (std::log(sHi) - std::log(sLo));
  o.umb = std::exp(std::log(o.lo) + f * (std::log(o.hi) - std::log(o.lo)));
  return o;
}

UmbRamp simulateUmbRamp(const UmbCase& c, bool quick, int threads, unsigned seed) {
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = cpuSeconds();
  const double d = c.diameter;
  const SceneOverrideList overrides = {
      {"domain.hi", "[" + literal(6 * d) + ", " + literal(3 * d) + ", " + literal(45 * d) + "]"},
      {"walls.2.point", "[" + literal(6 * d) + ", 0.0, 0.0]"},
      {"particles.0.radius", literal(0.5 * d)},
      {"particles.0.seed", std::to_string(seed)},
      {"materials.0.density", literal(c.density)},
      {"van_der_waals.hamaker", literal(c.hamaker)},
      {"pnm.superficial_velocity", literal(kProbeVelocity)},
      {"pnm.pressure_drop", literal(0.58 * c.density * 9.81 * 29 * d)}};
  const SceneFile scene = loadCaseFile("expanded_bed/table1_quick.toml", overrides);
  std::unique_ptr<dem::Simulation> sim = buildSimulation(scene.scene, {threads});
  sim->runFor(scene.settling ? scene.settling->duration : 0.0);
  auto cfg = std::any_cast<dempnm::PnmFluidConfig>(scene.fluid->config);
  cfg.box = scene.scene.domain.box;
  cfg.periodic = scene.scene.domain.periodic;
  cfg.viscosity = scene.fluid->viscosity;
  cfg.density = scene.fluid->density;
  auto owned = std::make_unique<dempnm::PnmFluidModel>(cfg);
  dempnm::PnmFluidModel* model = owned.get();
  sim->setFluidModel(std::move(owned));

  UmbRamp out;
  out.seed = seed;
  const dem::Box box = scene.scene.domain.box;
  double weight = 0.0;
  for (double m : sim->masses())
    weight += m * 9.81;
  sim->step(); // the first exchange: the packed bed at the probe velocity
  out.umf = kProbeVelocity * (weight / (box.size().x * box.size().y)) / model->pressureDrop();

  const double hold = quick ? 0.03 : 0.08;
  int firstAbove = -1;
  for (int k = 0; k < kMaxSteps && out.blownOut < 0; ++k) {
    if (interruptRequested()) {
      out.stoppedBy = "a signal";
      break;
    }
    const double u = out.umf * std::pow(kGridRatio, k);
    model->setSuperficialVelocity(u);
    std::vector<double> eps;
    try {
      sim->runFor(0.5 * hold);
      sim->runFor(
          0.5 * hold,
          [&](const dem::Simulation& s) { eps.push_back(bedState(s.packing(), box.lo.z).porosity); }, 1e-3);
    } catch (const dem::InstabilityError&) {
      out.blownOut = k;
      out.stoppedBy = "the bed left the box";
    } catch (const std::runtime_error& e) {
      // The network of the state could not be built or solved (a ghost layer that does not close, a
      // pore without a path to a fixed pressure). Not evidence of bubbling (it happened below the
      // threshold too): the ramp ends, and an onset not yet seen is only bounded from below.
      out.stoppedBy = std::string("the pore network failed at ") + std::to_string(100 * u) +
                      " cm/s, so an onset not seen before lies above the previous step (" + e.what() + ")";
      break;
    }
    double mean = 0.0, var = 0.0;
    for (double e : eps)
      mean += e / static_cast<double>(eps.size());
    for (double e : eps)
      var += (e - mean) * (e - mean) / static_cast<double>(eps.size());
    out.velocity.push_back(u);
    out.meanPorosity.push_back(out.blownOut >= 0 || eps.empty() ? NAN : mean);
    out.sigma.push_back(out.blownOut >= 0 || eps.empty() ? INFINITY : std::sqrt(var));
    if (out.sigma.back() > 2.0 * kSigma) {
      if (out.stoppedBy.empty())
        out.stoppedBy = "sigma above twice the threshold";
      break;
    }
    if (firstAbove < 0 && out.sigma.back() > kSigma)
      firstAbove = k;
    if (firstAbove >= 0 && k >= firstAbove + kStepsAfterOnset) {
      out.stoppedBy = std::to_string(kStepsAfterOnset) + " steps after the onset";
      break;
    }
  }
  if (out.stoppedBy.empty())
    out.stoppedBy = "the end of the grid";
  out.onset = bubblingOnset(out.velocity, out.sigma, out.blownOut, kSigma);
  out.onsetLow = bubblingOnset(out.velocity, out.sigma, out.blownOut, 0.5 * kSigma);
  out.onsetHigh = bubblingOnset(out.velocity, out.sigma, out.blownOut, 2.0 * kSigma);
  out.epsMb = out.onset.step > 0 ? out.meanPorosity[static_cast<std::size_t>(out.onset.step - 1)] : NAN;
  out.cpu_s = cpuSeconds() - cpuStart;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "u_mb ramp: Table " << c.table << " case " << c.caseNo << " seed " << seed << ": u_mf "
            << 100 * out.umf << " cm/s, onset " << 100 * out.onset.umb << " cm/s in [" << 100 * out.onset.lo
            << ", " << 100 * out.onset.hi << "], eps_mb " << out.epsMb << ", half / double threshold "
            << 100 * out.onsetLow.umb << " / " << 100 * out.onsetHigh.umb << " cm/s, " << out.velocity.size()
            << " steps, stopped by " << out.stoppedBy << ", " << out.cpu_s << " s CPU\n";
  return out;
}

SimulatedUmb combineSeeds(const UmbCase& c, std::vector<UmbRamp> ramps) {
  SimulatedUmb out;
  out.input = c;
  out.ramps = std::move(ramps);
  out.threshold = kSigma;
  out.gridRatio = kGridRatio;
  auto meanOf = [&](auto get, double* lo, double* hi) -> double {
    double sum = 0.0;
    double a = INFINITY, b = -INFINITY;
    for (const UmbRamp& r : out.ramps) {
      const double v = get(r);
      if (!std::isfinite(v))
        return NAN;
      sum += v;
      a = std::min(a, v);
      b = std::max(b, v);
    }
    if (lo)
      *lo = a;
    if (hi)
      *hi = b;
    return out.ramps.empty() ? NAN : sum / static_cast<double>(out.ramps.size());
  };
  out.umb = meanOf([](const UmbRamp& r) { return r.onset.umb; }, &out.umbMin, &out.umbMax);
  out.epsMb = meanOf([](const UmbRamp& r) { return r.epsMb; }, &out.epsMin, &out.epsMax);
  out.umbLowThreshold = meanOf([](const UmbRamp& r) { return r.onsetLow.umb; }, nullptr, nullptr);
  out.umbHighThreshold = meanOf([](const UmbRamp& r) { return r.onsetHigh.umb; }, nullptr, nullptr);
  out.umf = meanOf([](const UmbRamp& r) { return r.umf; }, nullptr, nullptr);
  for (const UmbRamp& r : out.ramps) {
    out.wall_s += r.wall_s;
    out.cpu_s += r.cpu_s;
  }
  return out;
}

SimulatedUmb simulateUmb(const UmbCase& c, bool quick, int threads, const std::vector<unsigned>& seeds) {
  std::vector<UmbRamp> ramps;
  for (unsigned s : seeds) {
    if (interruptRequested())
      break;
    ramps.push_back(simulateUmbRamp(c, quick, threads, s));
  }
  return combineSeeds(c, std::move(ramps));
}

} // namespace harness::expanded_bed
