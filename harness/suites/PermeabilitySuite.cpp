// Suite `permeability` (issue 6 item 2): the Stokes permeability of fixed sphere packings by the
// pore network (both registered conductance laws) and by the lattice Boltzmann solver (a
// resolution sweep), against Zick & Homsy, Kozeny-Carman and each other.
//
// Cases (harness/suites/PermeabilityCases.hpp; all periodic in x, y, z, flow along z):
// - SC unit cells at Z&H Table 2 solid fractions. Reference: Z&H (exact Stokes solution, their
//   table to 3-4 digits). LBM (TRT, Bouzidi) at >= 24 cells/d: tolerance 3 % (the target;
//   physics.md 5.6 quotes 0.5-2 % for interpolated bounce-back + TRT at 10-40 lu, the largest
//   errors at high phi). PNM thompson_fogler (merged pores, default C_s) at phi 0.216-0.45:
//   tolerance 20 % on Z&H's drag coefficient K ~ 1/k (issue 11's target, stated as K_PNM / K_ZH;
//   its C_s was fitted on random packings, so SC is held out).
//   Coarser LBM, Ladd LBM and the other PNM laws are informational (error reported).
// - FCC unit cells. No exact reference is available (Z&H's FCC column is [NOT FOUND],
//   physics.md 3.2): the reference is the finest LBM of the same cell, whose self-convergence
//   (change from the second-finest resolution) is a pass/fail case with tolerance 5 % (enough to
//   rank PNM deviations of tens of per cent). Kozeny-Carman is shown beside it, informational
//   (KC is a random-packing correlation, not valid for ordered arrays).
// - Random packings (dem::randomPacking) at porosities 0.36-0.48, several seeds. The finest LBM
//   is checked against Kozeny-Carman with tolerance 25 %: KC's constant 180 is an empirical fit
//   whose spread for random sphere packs is of order +-20 % [MEM, not checked against a source],
//   and a periodic box of a few dozen spheres adds seed scatter (reported). Self-convergence as
//   for FCC. PNM against the finest LBM, informational.
// PNM is not exact (a Delaunay network with a throat law): its deviation is reported as a
// function of porosity, table and plot; only the SC target above passes or fails.
//
// Every (packing, method) runs in its own child process (runIsolated), so wall time, CPU time and
// peak memory are per case.
//
// Sample runs:
//   build/release/harness/porebench suite permeability --quick --out out/permeability-quick
// * build/release/harness/porebench suite permeability --out out/permeability   (see README for time)
#include "harness/Plot.hpp"
#include "harness/Report.hpp"
#include "harness/suites/Headlines.hpp"
#include "harness/suites/PermeabilityResults.hpp"
#include "harness/suites/Suites.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>

namespace harness {

namespace {

using namespace permeability_suite;

class PermeabilitySuite : public Suite {
public:
  std::string name() const override { return "permeability"; }
  std::string description() const override {
    return "Stokes permeability of SC, FCC and random sphere packings: PNM (both conductance laws) and LBM "
           "(resolution sweep) vs Zick-Homsy, Kozeny-Carman and each other";
  }

  SuiteResult run(const SuiteContext& context) override {
    const Plan plan = planFor(context.quick);
    const std::filesystem::path work = context.outDir / "permeability-cases";
    std::vector<PackingResult> results;

    auto runAll = [&](PackingCase pc, const std::vector<double>& resolutions, bool ladd) {
      PackingResult pr;
      pr.packing = std::move(pc);
      std::vector<MethodSpec> methods;
      for (const char* law : {"thompson_fogler", "chareyre_hydraulic_radius"}) {
        MethodSpec m;
        m.fluid = "pnm";
        m.conductance = law;
        methods.push_back(m);
      }
      {
        // The network before issue 11 (every cell a pore), beside the merged one.
        MethodSpec m;
        m.fluid = "pnm";
        m.poreMerge = "none";
        methods.push_back(m);
      }
      for (double n : resolutions) {
        MethodSpec m;
        m.fluid = "lbm";
        m.resolution = n;
        m.boundary = primaryBoundary(pr.packing.family);
        methods.push_back(m);
      }
      if (ladd)
        for (double n : plan.laddResolutions) {
          MethodSpec m;
          m.fluid = "lbm";
          m.resolution = n;
          m.boundary = "ladd";
          methods.push_back(m);
        }
      for (const MethodSpec& m : methods) {
        std::cerr << "permeability: " << pr.packing.name << " " << m.label() << " ...";
        Entry e{m, runIsolated(pr.packing, m, work, context.threads, runTimeout(context.quick))};
        std::cerr << (e.run.ok
                          ? fmt::format(" k/d^2 = {:.5g} ({:.2f} s)\n", e.run.k_over_d2, e.run.wallSeconds)
                          : " failed: " + e.run.error + "\n");
        pr.entries.push_back(std::move(e));
      }
      results.push_back(std::move(pr));
    };

    SuiteResult out;
    out.suite = name();
    std::vector<std::string> generationErrors;
    for (double phi : plan.scPhi)
      runAll(latticeCase(Family::SimpleCubic, phi), plan.latticeResolutions, true);
    for (double phi : plan.fccPhi)
      runAll(latticeCase(Family::FaceCentredCubic, phi), plan.fccResolutions, false);
    for (double eps : plan.randomEps)
      for (std::uint64_t seed : plan.seeds) {
        PackingCase pc;
        try {
          pc = randomCase(eps, seed, plan.spheres);
        } catch (const std::exception& e) {
          CaseResult failed;
          failed.name = fmt::format("random eps={:.2f} seed={} packing", eps, seed);
          failed.method = "dem";
          failed.pass = false;
          out.cases.push_back(failed);
          generationErrors.push_back(failed.name + ": `" + e.what() + "`");
          continue;
        }
        runAll(std::move(pc), plan.randomResolutions, false);
      }

    std::ostringstream md;
    describe(md, plan, context.quick);
    for (const PackingResult& pr : results)
      addCases(pr, out);
    tables(md, results);
    if (!generationErrors.empty()) {
      md << "### Packings that could not be generated\n\n";
      for (const std::string& e : generationErrors)
        md << "- " << e << "\n";
      md << "\n";
    }
    plots(context, results, out);
    datasets(results, out);
    out.markdown = md.str();
    out.headline = permeabilityHeadline(out.cases);
    return out;
  }
};

} // namespace

std::unique_ptr<Suite> makePermeabilitySuite() {
  return std::make_unique<PermeabilitySuite>();
}

} // namespace harness
