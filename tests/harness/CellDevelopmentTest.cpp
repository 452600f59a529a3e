// The DEM-LBM periodic cell's flow-development stage (lbm::LbmFluidModel, developFlow), issue 16:
// the stage the quick plan spent 1100-1400 of its 1532-2212 lattice steps on, with a fixed
// 1000-step ramp of the body force. The cell now ramps over a few drive times T = rho_f u / |G|
// (LbmSettings::developFlowRampRelaxations). This study runs both starts on the cell's own packing
// and lattice and compares the developed state the coupled window starts from: the mean fluid
// speed and the particles' total force (the fluid's force balance sum F_MEM / (G V_f) - 1), each to
// 2e-3 relative (twice the stage's own convergence tolerance of 1e-3 per 50 steps, so that both
// starts, each within its tolerance of the steady state, must agree). Minutes per Re (not in
// ctest):
//   PC_RE=0.1,1,10 PC_N=8 build/release/tests/harness/harness_validation_tests
//     --gtest_also_run_disabled_tests --gtest_filter='CellDevelopment.*'
#include "harness/comparison/CellMethods.hpp"
#include "harness/comparison/CoupledRun.hpp"
#include "harness/suites/EnvKnobs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace harness::comparison;

struct Developed {
  std::map<std::string, double> diagnostics;
  double cpuSeconds = 0.0;
};

Developed develop(double reynolds, double resolution, double rampRelaxations) {
  const CellParameters cell;
  const FlowPoint flow = flowPointFor(cell, reynolds);
  const dem::Packing packing = cellPacking(cell);
  LbmSettings settings;
  settings.resolution = resolution;
  settings.developFlowRampRelaxations = rampRelaxations; // 0: the 1000-step ramp of before
  settings.developFlowMaxSteps = 4000;
  lbm::LbmFluidConfig config = lbmConfig(cell, flow, settings);
  lbm::LbmFluidModel model(config, nullptr);
  const std::size_t n = packing.size();
  std::vector<dem::Vec3> velocity(n), omega(n), force(n), torque(n);
  std::vector<double> mass(n);
  for (std::size_t p = 0; p < n; ++p)
    mass[p] = cell.particleDensity * 4.0 / 3.0 * M_PI * std::pow(packing.radius[p], 3);
  const dem::ParticleStateView view{packing.centre, velocity, omega, packing.radius, 0.0, mass};
  const std::clock_t start = std::clock();
  model.exchange(view, force, torque); // the development, then one coupled step at rest
  Developed d;
  d.cpuSeconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  for (const auto& [k, v] : model.diagnostics())
    d.diagnostics[k] = v;
  return d;
}

TEST(CellDevelopment, DISABLED_ShortRampGivesTheDevelopedStateOfTheLongRamp) {
  const std::vector<double> res = harness::envList("PC_RE", {1.0});
  const double n = harness::envList("PC_N", {8.0}).front();
  const double relaxations = harness::envList("PC_RAMP", {LbmSettings{}.developFlowRampRelaxations}).front();
  for (const double re : res) {
    const Developed before = develop(re, n, 0.0), after = develop(re, n, relaxations);
    for (const auto* d : {&before, &after})
      std::printf(
          "Re %g, %g cells/d, ramp %g steps: %g steps (converged %g), %.1f s CPU, mean speed %.6e m/s, "
          "force balance %+.2e\n",
          re, n, d->diagnostics.at("develop_flow_ramp_steps"), d->diagnostics.at("develop_flow_steps"),
          d->diagnostics.at("develop_flow_converged"), d->cpuSeconds,
          d->diagnostics.at("develop_flow_mean_speed_m_s"), d->diagnostics.at("develop_flow_force_balance"));
    const double u0 = before.diagnostics.at("develop_flow_mean_speed_m_s");
    const double u1 = after.diagnostics.at("develop_flow_mean_speed_m_s");
    std::printf("Re %g: speed ratio - 1 = %+.2e, force balance %+.2e -> %+.2e, steps %g -> %g\n", re,
                u1 / u0 - 1.0, before.diagnostics.at("develop_flow_force_balance"),
                after.diagnostics.at("develop_flow_force_balance"),
                before.diagnostics.at("develop_flow_steps"), after.diagnostics.at("develop_flow_steps"));
    EXPECT_EQ(after.diagnostics.at("develop_flow_converged"), 1.0);
    EXPECT_NEAR(u1 / u0, 1.0, 2e-3);
    EXPECT_NEAR(after.diagnostics.at("develop_flow_force_balance"),
                before.diagnostics.at("develop_flow_force_balance"), 2e-3);
  }
}

} // namespace
