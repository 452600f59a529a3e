// PermeabilityResults: what the permeability suite (harness/suites/PermeabilitySuite.cpp) hands
// to its report (harness/suites/PermeabilityReport.cpp): the plan, the runs of each packing, and
// the functions that turn them into cases, tables, plots and datasets. Internal to the suite.
#pragma once

#include "harness/Suite.hpp"
#include "harness/suites/PermeabilityCases.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace harness::permeability_suite {

using namespace permeability_cases;

constexpr double kLbmTolerance = 0.03;          // SC, Bouzidi, >= 24 cells/d vs Z&H
constexpr double kConvergenceTolerance = 0.05;  // finest vs second-finest LBM
constexpr double kKozenyCarmanTolerance = 0.25; // random packs, finest LBM vs KC
constexpr double kPassResolution = 24.0;
// SC, PNM thompson_fogler (merged pores, default C_s) vs Z&H at phi 0.216-0.45, on the drag
// coefficient K = K_ZH (Z&H's tabulated quantity, as issue 11 states it): issue 11's target.
// The network is not exact; its C_s was fitted on random packings against the LBM (no SC array in
// the fit), so this is a held-out judgement of the law.
constexpr double kPnmScTolerance = 0.20;
constexpr double kPnmScPhiMin = 0.216, kPnmScPhiMax = 0.45;

struct Plan {
  std::vector<double> scPhi, fccPhi, randomEps;
  std::vector<std::uint64_t> seeds;
  int spheres = 0;
  std::vector<double> latticeResolutions, fccResolutions, randomResolutions;
  std::vector<double> laddResolutions; // SC only
};

inline Plan planFor(bool quick) {
  Plan p;
  if (quick) {
    p.scPhi = {0.343, 0.45};
    p.fccPhi = {0.5};
    p.randomEps = {0.40, 0.48};
    p.seeds = {1};
    p.spheres = 27;
    p.latticeResolutions = {16, 24};
    // The finest two resolutions must be close enough for the 5 % self-convergence case to be
    // meaningful: FCC phi = 0.5 moved 12 % from 8 to 16 and 9.5 % from 12 to 24 cells/d, 3 % from
    // 16 to 24; random (Ladd) 16 % from 8 to 12, 3.4 % from 12 to 16 (measured 2026-12-12).
    p.fccResolutions = {16, 24};
    p.randomResolutions = {12, 16};
  } else {
    p.scPhi = {0.064, 0.125, 0.216, 0.343, 0.45};
    p.fccPhi = {0.3, 0.4, 0.52, 0.56, 0.6, 0.64, 0.7};
    p.randomEps = {0.36, 0.40, 0.44, 0.48};
    p.seeds = {1, 2, 3};
    p.spheres = 64;
    p.latticeResolutions = {8, 12, 16, 24, 32};
    p.fccResolutions = {8, 12, 16, 24};
    p.randomResolutions = {8, 12, 16};
    p.laddResolutions = {24};
  }
  return p;
}

struct Entry {
  MethodSpec method;
  CaseRun run;
};

struct PackingResult {
  PackingCase packing;
  std::vector<Entry> entries;
  const Entry* finestLbm() const { // finest run of the family's primary boundary law that succeeded
    const Entry* best = nullptr;
    for (const Entry& e : entries)
      if (e.method.fluid == "lbm" && e.method.boundary == primaryBoundary(packing.family) && e.run.ok &&
          (!best || e.method.resolution > best->method.resolution))
        best = &e;
    return best;
  }
  const Entry* secondFinestLbm() const {
    const Entry* f = finestLbm();
    const Entry* best = nullptr;
    for (const Entry& e : entries)
      if (f && &e != f && e.method.fluid == "lbm" && e.method.boundary == primaryBoundary(packing.family) &&
          e.run.ok && (!best || e.method.resolution > best->method.resolution))
        best = &e;
    return best;
  }
  const Entry* find(const std::string& label) const {
    for (const Entry& e : entries)
      if (e.method.label() == label)
        return &e;
    return nullptr;
  }
};

inline double relErr(double value, double reference) {
  return (value - reference) / reference;
}

inline std::string pct(double x) {
  return std::isfinite(x) ? fmt::format("{:+.1f} %", 100.0 * x) : "-";
}

CaseResult baseCase(const PackingResult& p, const Entry& e);
void describe(std::ostringstream& md, const Plan& plan, bool quick);
void addCases(const PackingResult& pr, SuiteResult& out);
void tables(std::ostringstream& md, const std::vector<PackingResult>& results);
void plots(const SuiteContext& context, const std::vector<PackingResult>& results, SuiteResult& out);
void datasets(const std::vector<PackingResult>& results, SuiteResult& out);

} // namespace harness::permeability_suite
