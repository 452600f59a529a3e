// ExpandedBedUmb: u_mb measured in simulation (the expanded-bed suite, issue 17 item 4; paper
// section 3.3, Tables 2 and 3). Declared in ExpandedBedParts.hpp.
//
// Per powder (H_a, d_p, rho_p) the quick bed of cases/expanded_bed/table1_quick.toml (583 beads,
// 6 x 3 x 45 d_p, scaled with d_p) is deposited with the gas off, then the prescribed superficial
// velocity is ramped in steps u_k = f_k u_ref (f_k = 0.5 ... 1.6, u_ref the paper's u_mb of that case),
// each held for `hold` seconds. Over the second half of each hold the bed porosity (ExpandedBedAnalysis)
// is sampled every 1 ms; its standard deviation sigma_k is the bubbling indicator.
// Criterion: the onset of bubbling is the first step whose sigma_k exceeds the threshold
// (kSigma = 0.004: 5-9x the sigma of the expanded bed at 0.5-0.7 u_ref, 0.00045-0.00088 measured in the
// quick ramps of Table 2 cases 1 and 5; docs/expanded_bed.md) or whose bed leaves the box (a blow-out
// stops the coupled run with dem::InstabilityError); u_mb is that step's velocity and eps_mb the mean
// porosity of the step before it (the last expanded state). Sensitivity: the onset is reported
// again for kSigma / 2 and 2 kSigma.
#include "dem/Simulation.hpp"
#include "dempnm/PnmFluidModel.hpp"
#include "harness/Builder.hpp"
#include "harness/suites/CaseFiles.hpp"
#include "harness/suites/ExpandedBedAnalysis.hpp"
#include "harness/suites/ExpandedBedParts.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace harness::expanded_bed {

namespace {

constexpr double kSigma = 0.004;

std::string literal(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  std::string s = o.str();
  if (s.find_first_of(".e") == std::string::npos)
    s += ".0";
  return s;
}

// The step index of the first sigma above `threshold` (or the blow-out step), -1 if none.
int onsetStep(const std::vector<double>& sigma, int blownOut, double threshold) {
  for (std::size_t k = 0; k < sigma.size(); ++k)
    if (sigma[k] > threshold)
      return static_cast<int>(k);
  return blownOut;
}

} // namespace

SimulatedUmb simulateUmb(const UmbCase& c, bool quick, int threads) {
  const auto start = std::chrono::steady_clock::now();
  const double d = c.diameter;
  const SceneOverrideList overrides = {
      {"domain.hi", "[" + literal(6 * d) + ", " + literal(3 * d) + ", " + literal(45 * d) + "]"},
      {"walls.2.point", "[" + literal(6 * d) + ", 0.0, 0.0]"},
      {"particles.0.radius", literal(0.5 * d)},
      {"materials.0.density", literal(c.density)},
      {"van_der_waals.hamaker", literal(c.hamaker)},
      {"pnm.superficial_velocity", literal(0.5 * c.umbReference)},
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

  SimulatedUmb out;
  out.input = c;
  const double hold = quick ? 0.03 : 0.08;
  const std::vector<double> factors = {0.5, 0.7, 0.85, 1.0, 1.15, 1.3, 1.6};
  int blownOut = -1;
  for (std::size_t k = 0; k < factors.size() && blownOut < 0; ++k) {
    const double u = factors[k] * c.umbReference;
    model->setSuperficialVelocity(u);
    std::vector<double> eps;
    try {
      sim->runFor(0.5 * hold);
      sim->runFor(
          0.5 * hold,
          [&](const dem::Simulation& s) {
            eps.push_back(bedState(s.packing(), scene.scene.domain.box.lo.z).porosity);
          },
          1e-3);
    } catch (const dem::InstabilityError&) {
      blownOut = static_cast<int>(k);
    }
    double mean = 0.0, var = 0.0;
    for (double e : eps)
      mean += e / static_cast<double>(eps.size());
    for (double e : eps)
      var += (e - mean) * (e - mean) / static_cast<double>(eps.size());
    out.velocity.push_back(u);
    out.meanPorosity.push_back(eps.empty() ? NAN : mean);
    out.sigma.push_back(eps.empty() ? INFINITY : std::sqrt(var));
  }
  auto fill = [&](double threshold, double& umb, double& epsMb) {
    const int k = onsetStep(out.sigma, blownOut, threshold);
    umb = k >= 0 ? out.velocity[k] : NAN;
    epsMb = k > 0 ? out.meanPorosity[k - 1] : NAN;
  };
  double ignored = 0.0;
  fill(kSigma, out.umb, out.epsMb);
  fill(0.5 * kSigma, out.umbLowThreshold, ignored);
  fill(2.0 * kSigma, out.umbHighThreshold, ignored);
  out.threshold = kSigma;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

} // namespace harness::expanded_bed
