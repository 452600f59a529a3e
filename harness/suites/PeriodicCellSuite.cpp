// Suite `periodic-cell`: the paper's section 3.1 validation (Figs. 6-7), DEM-PNM against DEM-LBM
// in a periodic cube of 7.5 d_p with the drive balancing the particles' buoyant weight, at
// Re = 0.1, 1, 10 and 100 (issue 5). The cell, the drive correspondence, the sampling of
// v' = (v - <v>)/<v> and the quasi-steady criterion are defined in harness/comparison/CoupledRun.hpp;
// how each model is built in harness/comparison/CellMethods.hpp.
//
// Per Re it reports the PDFs of v' of both methods (common bins), the Hellinger distance (on those
// bins), the Kolmogorov-Smirnov statistic and Wasserstein-1 (exact, on the samples), the relative
// error of the window-mean particle-fluid force and of the bed's apparent permeability
// k = mu U_s / G (U_s the measured superficial slip), with DEM-LBM as the reference; the cost of
// each method (wall, CPU, peak memory, wall time per simulated second split by component). Besides:
// - the Stokes permeability of the initial (fixed) packing by both methods, the LBM at several
//   resolutions, so the reader sees how much of the PNM-LBM deviation is LBM discretisation error;
// - the re-tessellation study: at one Re, DEM-PNM re-tessellating every fluid step against
//   re-tessellating only when a particle moved more than a fraction of its radius: the deviation the
//   second costs (same metrics) and the time it saves.
// The paper's claim (close agreement at low Re, worse at Re = 100) is a hypothesis: nothing here
// passes or fails on it; the numbers are reported as they come out.
//
// Sample runs:
//   build/release/harness/porebench suite periodic-cell --quick --out out/periodic-cell-quick
// * build/release/harness/porebench suite periodic-cell --out out/periodic-cell      (hours, see README)
#include "dem/PackingGenerator.hpp"
#include "dempnm/Permeability.hpp"
#include "harness/Metrics.hpp"
#include "harness/Output.hpp"
#include "harness/Plot.hpp"
#include "harness/Suite.hpp"
#include "harness/comparison/CellMethods.hpp"
#include "harness/comparison/CoupledRun.hpp"
#include "harness/suites/Suites.hpp"
#include "harness/models/FluidModels.hpp"
#include "lbm/Permeability.hpp"
#include "reference/kozeny_carman/kozeny_carman.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace harness {
namespace {

using namespace comparison;

struct SuiteParameters {
  std::vector<double> reynolds{0.1, 1.0, 10.0, 100.0};
  double resolution = 8.0;                         // LBM cells per diameter of the coupled runs
  std::vector<double> staticResolutions{6, 8, 12}; // fixed-bed LBM permeability series
  std::vector<double> dynamicResolutions;          // extra coupled LBM runs at retessellationRe
  // Settle blocks and the window last at least so many particle relaxation times tau_p and so
  // many fluid times (FlowPoint::fluidTime). Quick: a few tau_p and a fraction of a fluid time, so
  // the four Re finish in minutes; the particles then move a small fraction of a diameter relative
  // to each other and the PDFs sample one structure (stated in the report).
  double blockRelaxationTimes = 3.0;
  double blockFluidTimes = 0.1;
  double windowRelaxationTimes = 6.0;
  double windowFluidTimes = 0.25;
  double windowSamples = 16.0; // samples in the window (also the sample spacing in blocks)
  // DEM-PNM fluid step (exchange interval), in relaxation times; DEM-LBM exchanges every lattice
  // step (its dt follows from the resolution and tau). Each method runs at its own natural step.
  double pnmStepRelaxationTimes = 0.2;
  int maxSettleBlocks = 8;
  // DEM-LBM: lattice steps at most to develop the flow through the initial packing at rest
  // before the particles move (lbm::LbmFluidConfig::developFlowMaxSteps).
  long long lbmDevelopMaxSteps = 1500;
  double retessellationRe = 1.0;
  std::size_t pdfBins = 40;
};

// Developer knobs (documented in the README): PERIODIC_CELL_RE="1,10" runs a subset of the Reynolds
// numbers, PERIODIC_CELL_PARTS="static,coupled,retess" a subset of the parts.
std::vector<double> envList(const char* name, std::vector<double> fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v)
    return fallback;
  std::vector<double> out;
  std::stringstream in(v);
  std::string item;
  while (std::getline(in, item, ','))
    out.push_back(std::stod(item));
  return out;
}
bool partEnabled(const std::string& part) {
  const char* v = std::getenv("PERIODIC_CELL_PARTS");
  return !v || !*v || std::string(v).find(part) != std::string::npos;
}

SuiteParameters parametersFor(bool quick) {
  SuiteParameters p;
  p.reynolds = envList("PERIODIC_CELL_RE", p.reynolds);
  if (!quick) {
    // Full: the paper's 40 cells per diameter; convergence at 10, 20, 30 (static and coupled).
    p.resolution = 40.0;
    p.staticResolutions = {10, 20, 30, 40};
    p.dynamicResolutions = {10, 20, 30};
    p.blockRelaxationTimes = 4.0;
    p.blockFluidTimes = 0.5;
    p.windowRelaxationTimes = 24.0;
    p.windowFluidTimes = 2.0;
    p.windowSamples = 64.0;
    p.maxSettleBlocks = 10;
    p.lbmDevelopMaxSteps = 40000;
  }
  if (const std::vector<double> n = envList("PERIODIC_CELL_N", {}); !n.empty())
    p.resolution = n.front();
  if (const std::vector<double> b = envList("PERIODIC_CELL_BLOCKS", {}); !b.empty())
    p.maxSettleBlocks = static_cast<int>(b.front());
  return p;
}

std::string reLabel(double re) {
  return fmt::format("{:g}", re);
}

CaseResult costCase(const RunResult& r, const std::string& name) {
  CaseResult c;
  c.name = name;
  c.method = r.method;
  c.wall_s = r.wall_s;
  c.cpu_s = r.cpu_s;
  c.peak_rss_mb = r.peak_rss_mb;
  c.effects = {"gravity", "hertz_mindlin", "sliding_friction", "fluid:" + r.method};
  for (const auto& [k, v] : r.componentWall) {
    c.effect_wall_s[k] = v;
    c.metrics["s_per_simulated_s:" + k] = v / r.simulatedTime;
  }
  c.metrics["wall_s_per_simulated_s"] = r.wall_s / r.simulatedTime;
  c.metrics["simulated_s"] = r.simulatedTime;
  c.metrics["settle_s"] = r.settleTime;
  c.metrics["steady"] = r.steady ? 1.0 : 0.0;
  c.metrics["settle_blocks"] = r.settleBlocks;
  c.metrics["samples"] = static_cast<double>(r.samples);
  c.metrics["dem_steps"] = static_cast<double>(r.demSteps);
  c.metrics["dem_time_step_s"] = r.demTimeStep;
  c.metrics["fluid_time_step_s"] = r.fluidTimeStep;
  c.metrics["mean_slip_m_s"] = r.meanSlip;
  c.metrics["mean_force_z_n"] = r.meanForceZ;
  c.metrics["measured_re"] = r.measuredReynolds;
  c.metrics["apparent_permeability_m2"] = r.apparentPermeability;
  for (const auto& [k, v] : r.diagnostics)
    c.metrics["diag:" + k] = v;
  return c;
}

struct Comparison {
  double hellinger = 0, ks = 0, w1 = 0, forceRel = 0, permRel = 0;
  metrics::Histogram a, b;
};

Comparison compare(const RunResult& test, const RunResult& ref, std::size_t bins) {
  Comparison c;
  const std::vector<double> va = fluctuation(test.vzRelative), vb = fluctuation(ref.vzRelative);
  const std::vector<double> edges = metrics::commonEdges(va, vb, bins);
  c.a = metrics::histogram(va, edges);
  c.b = metrics::histogram(vb, edges);
  c.hellinger = metrics::hellinger(c.a, c.b);
  c.ks = metrics::kolmogorovSmirnov(va, vb);
  c.w1 = metrics::wasserstein1(va, vb);
  c.forceRel = metrics::relativeError(test.meanForceZ, ref.meanForceZ);
  c.permRel = metrics::relativeError(test.apparentPermeability, ref.apparentPermeability);
  return c;
}

double stdev(const std::vector<double>& v) {
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v)
    s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

// Spread of v' over the particles of the middle 60 % of the cell height only (the same <v> as
// the whole sample): the pore network has fixed-pressure faces at z = 0 and L, so this tells a
// boundary-layer effect from one of the whole bed; the periodic lattice has no such faces.
double coreSpread(const RunResult& r, double side) {
  const std::vector<double> all = fluctuation(r.vzRelative);
  std::vector<double> core;
  for (std::size_t i = 0; i < all.size() && i < r.zPosition.size(); ++i)
    if (r.zPosition[i] > 0.2 * side && r.zPosition[i] < 0.8 * side)
      core.push_back(all[i]);
  return core.empty() ? 0.0 : stdev(core);
}

// One row of the coupled-runs table.
std::string runRow(double re, const FlowPoint& flow, const CellParameters& cell, const RunResult& r,
                   const CaseResult& c) {
  return fmt::format(
      "| {:g} | {:.4g} | {} | {} | {:.4g} | {} | {:.4g} | {:.4f} | {:.4g} | {:.4g} | {:.1f} | {:.4g} |\n", re,
      flow.viscosity, r.method, r.steady ? "yes" : "no", r.settleTime, r.samples, r.measuredReynolds,
      r.meanForceZ / cell.buoyantWeight(), c.metrics.at("vprime_std"), c.metrics.at("vprime_std_core"),
      r.wall_s, r.wall_s / r.simulatedTime);
}

std::vector<double> centres(const metrics::Histogram& h) {
  std::vector<double> c;
  for (std::size_t i = 0; i + 1 < h.edges.size(); ++i)
    c.push_back(0.5 * (h.edges[i] + h.edges[i + 1]));
  return c;
}

class PeriodicCellSuite : public Suite {
public:
  std::string name() const override { return "periodic-cell"; }
  std::string description() const override {
    return "DEM-PNM vs DEM-LBM in the periodic 7.5 d_p cell at Re = 0.1-100 (paper section 3.1, Figs. 6-7)";
  }

  SuiteResult run(const SuiteContext& context) override {
    const SuiteParameters p = parametersFor(context.quick);
    const CellParameters cell;
    SuiteResult out;
    out.suite = name();
    std::ostringstream md;

    const dem::Packing packing = cellPacking(cell);
    const dem::Scene scene = cellScene(cell, packing);
    const double eps0 = dem::porosity(packing);
    md << "Cell: cube of " << cell.sideInDiameters << " d_p, d_p = " << cell.diameter << " m, "
       << packing.size() << " monodisperse spheres, porosity " << fmt::format("{:.4f}", eps0)
       << " (dem::randomPacking, seed " << cell.seed << ", the same initial packing for both methods). "
       << "rho_p = " << cell.particleDensity << " kg/m^3, rho_f = " << cell.fluidDensity
       << " kg/m^3, buoyant gravity g' = " << fmt::format("{:.4g}", cell.reducedGravity())
       << " m/s^2. Drive G = (1 - eps)(rho_p - rho_f) g = " << fmt::format("{:.5g}", cell.driveGradient())
       << " Pa/m: PNM pressure difference G L_z between the bottom and top faces (relaxed so the particle "
          "force balances the buoyant weight), LBM Guo body force G on the fluid nodes plus G V_p per "
          "particle (physics.md 5.5). DEM: Hertz-Mindlin with sliding friction, E = "
       << cell.youngModulus << " Pa, e = " << cell.restitution << ", mu_s = " << cell.slidingFriction
       << ", time step " << cell.rayleighFraction << " x Rayleigh. LBM: " << p.resolution
       << " cells per diameter in the coupled runs.\n\n";

    if (partEnabled("static"))
      staticPermeability(context, p, cell, packing, out, md);

    std::optional<RunResult> lbmAtStudyRe;
    std::vector<double> reDone, hel, ks, w1, fRel, kRel, costPnm, costLbm, reMeasPnm, reMeasLbm;
    md << "\n### Coupled runs\n\n"
       << "| Re (nominal) | mu (Pa s) | method | steady | settle (s) | window samples | measured Re | "
          "mean F_z / W | std v' | std v' (middle 60 % of z) | wall (s) | wall / simulated s "
          "|\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::ostringstream metricsTable, stops;
    metricsTable << "\n| Re | hellinger (" << p.pdfBins << " bins) | ks | wasserstein1 | force_rel_error | "
                 << "permeability_rel_error |\n|---|---|---|---|---|---|\n";
    for (double re : partEnabled("coupled") ? p.reynolds : std::vector<double>{}) {
      const FlowPoint flow = flowPointFor(cell, re);
      const RunControl control = controlFor(p, flow, context.threads);
      std::cerr << fmt::format(
          "periodic-cell: Re = {:g}: mu = {:.4g} Pa s, U_s = {:.4g} m/s, tau_p = {:.3g} s\n", re,
          flow.viscosity, flow.superficialSlip, flow.relaxationTime);
      // Each method runs on its own: a method that stops (instability, with its diagnostic) is
      // reported as a failed case and the other method's results are kept.
      LbmSettings ls;
      ls.resolution = p.resolution;
      ls.developFlowMaxSteps = p.lbmDevelopMaxSteps;
      PnmSettings ps;
      ps.fluidTimeStep = p.pnmStepRelaxationTimes * flow.relaxationTime;
      std::optional<RunResult> pnmRun, lbmRun;
      for (const std::string method : {"pnm", "lbm"}) {
        try {
          std::cerr << "  DEM-" << (method == "pnm" ? "PNM" : "LBM") << " ...\n";
          const MethodFactory factory =
              method == "pnm" ? pnmMethod(cell, flow, ps) : lbmMethod(cell, flow, ls);
          (method == "pnm" ? pnmRun : lbmRun) = runCoupled(scene, cell, flow, factory, control);
        } catch (const std::exception& e) {
          CaseResult failed;
          failed.name = "Re=" + reLabel(re) + " " + method;
          failed.method = method;
          failed.pass = false;
          failed.params = {{"re", re}, {"lbm_cells_per_diameter", p.resolution}};
          failed.metrics["stopped"] = 1.0;
          out.cases.push_back(failed);
          stops << "\n**Re = " << re << ", DEM-" << (method == "pnm" ? "PNM" : "LBM") << " stopped:** `"
                << e.what() << "`\n";
          std::cerr << "periodic-cell: Re = " << re << ", " << method << ": " << e.what() << "\n";
        }
      }
      if (!pnmRun || !lbmRun) {
        for (const std::optional<RunResult>* r : {&pnmRun, &lbmRun}) {
          if (!*r)
            continue;
          CaseResult c = costCase(**r, "Re=" + reLabel(re) + " " + (*r)->method);
          c.params = {
              {"re", re}, {"viscosity_pa_s", flow.viscosity}, {"lbm_cells_per_diameter", p.resolution}};
          c.metrics["force_to_buoyant_weight"] = (*r)->meanForceZ / cell.buoyantWeight();
          c.metrics["vprime_std"] = stdev(fluctuation((*r)->vzRelative));
          c.metrics["vprime_std_core"] = coreSpread(**r, cell.side());
          out.cases.push_back(c);
          md << runRow(re, flow, cell, **r, c);
          const std::string base = "/periodic_cell/Re_" + reLabel(re) + "/" + (*r)->method;
          out.datasets.push_back({base + "/vprime", fluctuation((*r)->vzRelative), {}, "1"});
          out.datasets.push_back({base + "/sample_slip", (*r)->sampleSlip, {}, "m/s"});
        }
        metricsTable << fmt::format("| {:g} | - | - | - | - | - |\n", re);
        continue;
      }
      const RunResult& pnm = *pnmRun;
      const RunResult& lbm = *lbmRun;
      const Comparison cmp = compare(pnm, lbm, p.pdfBins);
      for (const RunResult* r : {&pnm, &lbm}) {
        CaseResult c = costCase(*r, "Re=" + reLabel(re) + " " + r->method);
        c.params = {{"re", re},
                    {"viscosity_pa_s", flow.viscosity},
                    {"fluid_density", flow.density},
                    {"nominal_superficial_slip_m_s", flow.superficialSlip},
                    {"relaxation_time_s", flow.relaxationTime},
                    {"lbm_cells_per_diameter", p.resolution},
                    {"particles", static_cast<double>(packing.size())},
                    {"porosity", eps0}};
        c.metrics["force_to_buoyant_weight"] = r->meanForceZ / cell.buoyantWeight();
        c.metrics["vprime_std"] = stdev(fluctuation(r->vzRelative));
        c.metrics["vprime_std_core"] = coreSpread(*r, cell.side());
        if (r == &pnm) {
          c.metrics["hellinger"] = cmp.hellinger;
          c.metrics["ks"] = cmp.ks;
          c.metrics["wasserstein1"] = cmp.w1;
          c.metrics["force_rel_error"] = cmp.forceRel;
          c.metrics["permeability_rel_error"] = cmp.permRel;
          c.reference = ReferenceValue{
              lbm.apparentPermeability,
              fmt::format("DEM-LBM apparent permeability (m^2), same cell, {:g} cells/d_p", p.resolution)};
        }
        out.cases.push_back(c);
        md << runRow(re, flow, cell, *r, c);
        const std::string base = "/periodic_cell/Re_" + reLabel(re) + "/" + r->method;
        out.datasets.push_back({base + "/vprime", fluctuation(r->vzRelative), {}, "1"});
        out.datasets.push_back({base + "/vz_relative", r->vzRelative, {}, "m/s"});
        out.datasets.push_back({base + "/z_position", r->zPosition, {}, "m"});
        out.datasets.push_back({base + "/sample_time", r->sampleTime, {}, "s"});
        out.datasets.push_back({base + "/sample_slip", r->sampleSlip, {}, "m/s"});
        out.datasets.push_back({base + "/sample_mean_force_z", r->sampleMeanForce, {}, "N"});
        out.datasets.push_back({base + "/settle_block_slip", r->blockSlip, {}, "m/s"});
        const metrics::Histogram& h = r == &pnm ? cmp.a : cmp.b;
        out.datasets.push_back({base + "/pdf_density", h.density, {}, "1"});
      }
      out.datasets.push_back({"/periodic_cell/Re_" + reLabel(re) + "/pdf_edges", cmp.a.edges, {}, "1"});
      metricsTable << fmt::format("| {:g} | {:.4f} | {:.4f} | {:.4g} | {:.4g} | {:.4g} |\n", re,
                                  cmp.hellinger, cmp.ks, cmp.w1, cmp.forceRel, cmp.permRel);
      if (re == p.retessellationRe)
        lbmAtStudyRe = lbm;
      reDone.push_back(re);
      hel.push_back(cmp.hellinger);
      ks.push_back(cmp.ks);
      w1.push_back(cmp.w1);
      fRel.push_back(cmp.forceRel);
      kRel.push_back(cmp.permRel);
      costPnm.push_back(pnm.wall_s / pnm.simulatedTime);
      costLbm.push_back(lbm.wall_s / lbm.simulatedTime);
      reMeasPnm.push_back(pnm.measuredReynolds);
      reMeasLbm.push_back(lbm.measuredReynolds);

      PlotSpec pdf;
      pdf.name = "periodic-cell-pdf-re" + reLabel(re);
      std::replace(pdf.name.begin(), pdf.name.end(), '.', 'p');
      pdf.title = fmt::format("PDF of v' at Re = {:g}", re);
      pdf.xLabel = "v' = (v - <v>)/<v> (z, fluid frame)";
      pdf.yLabel = "probability density";
      pdf.series = {{"DEM-PNM", centres(cmp.a), cmp.a.density, {}, "step"},
                    {"DEM-LBM", centres(cmp.b), cmp.b.density, {}, "step"}};
      pdf.caption = fmt::format("Re = {:g}: v' of all particles and window samples, {} common bins; "
                                "Hellinger {:.3f}, KS {:.3f}, W1 {:.3g}.",
                                re, p.pdfBins, cmp.hellinger, cmp.ks, cmp.w1);
      out.plots.push_back(makePlot(pdf, context.outDir));
    }
    md << stops.str() << metricsTable.str();
    md << fmt::format(
        "\nReading the table: `steady = no` means the quasi-steady criterion (block-mean slip within "
        "5 %, block r.m.s. of v_z within 15 % or within 1 % of the slip between consecutive blocks) was "
        "not met in {} settle "
        "blocks; such a run is sampled anyway and its PDF describes the transient after the release "
        "of the particles, not the quasi-steady state.{} The std v' of the middle 60 % of the cell "
        "height tells a boundary layer at the pore network's fixed-pressure faces from a whole-bed "
        "effect. force_rel_error is near zero by construction (both drives hold the buoyant weight); "
        "permeability_rel_error is the informative mean-flow measure.\n",
        p.maxSettleBlocks,
        context.quick ? " Quick mode allows few blocks and short windows so the suite finishes in minutes."
                      : "");

    if (!reDone.empty()) {
      PlotSpec dist;
      dist.name = "periodic-cell-distances-vs-re";
      dist.title = "PNM vs LBM: distribution distances of v'";
      dist.xLabel = "Re (nominal)";
      dist.yLabel = "distance";
      dist.logX = true;
      dist.series = {{"hellinger", reDone, hel, {}, "linepoints"},
                     {"ks", reDone, ks, {}, "linepoints"},
                     {"wasserstein1", reDone, w1, {}, "linepoints"}};
      dist.caption =
          "Hellinger (binned), KS and Wasserstein-1 (exact) between the v' samples of DEM-PNM and DEM-LBM.";
      out.plots.push_back(makePlot(dist, context.outDir));
      PlotSpec rel;
      rel.name = "periodic-cell-errors-vs-re";
      rel.title = "PNM vs LBM: relative errors";
      rel.xLabel = "Re (nominal)";
      rel.yLabel = "relative error";
      rel.logX = true;
      rel.series = {{"force_rel_error", reDone, fRel, {}, "linepoints"},
                    {"permeability_rel_error", reDone, kRel, {}, "linepoints"}};
      rel.caption = "Window-mean particle-fluid force and apparent permeability mu U_s / G, DEM-PNM relative "
                    "to DEM-LBM.";
      out.plots.push_back(makePlot(rel, context.outDir));
      PlotSpec cost;
      cost.name = "periodic-cell-cost-vs-re";
      cost.title = "Cost per simulated second";
      cost.xLabel = "Re (nominal)";
      cost.yLabel = "wall s per simulated s";
      cost.logX = true;
      cost.logY = true;
      cost.series = {{"DEM-PNM", reDone, costPnm, {}, "linepoints"},
                     {"DEM-LBM", reDone, costLbm, {}, "linepoints"}};
      cost.caption =
          "Wall time per simulated second, whole coupled run (the split by component is in summary.json).";
      out.plots.push_back(makePlot(cost, context.outDir));
      PlotSpec rem;
      rem.name = "periodic-cell-measured-re";
      rem.title = "Reynolds number reached";
      rem.xLabel = "Re (nominal, BVK balance)";
      rem.yLabel = "Re measured (window)";
      rem.logX = true;
      rem.logY = true;
      rem.series = {{"DEM-PNM", reDone, reMeasPnm, {}, "linepoints"},
                    {"DEM-LBM", reDone, reMeasLbm, {}, "linepoints"},
                    {"nominal", reDone, reDone, {}, "dashed"}};
      rem.caption = "Re = rho_f U_s d/mu from the measured superficial slip of each method.";
      out.plots.push_back(makePlot(rem, context.outDir));
    }

    if (partEnabled("retess"))
      retessellationStudy(context, p, cell, scene, out, md);
    if (partEnabled("resolution") && !p.dynamicResolutions.empty())
      resolutionStudy(context, p, cell, scene, lbmAtStudyRe, out, md);
    out.markdown = md.str();
    return out;
  }

private:
  static RunControl controlFor(const SuiteParameters& p, const FlowPoint& flow, int threads) {
    RunControl c;
    // Blocks and window long enough for the particles (tau_p) and for the pore flow (fluidTime).
    c.blockDuration =
        std::max(p.blockRelaxationTimes * flow.relaxationTime, p.blockFluidTimes * flow.fluidTime);
    c.windowDuration =
        std::max(p.windowRelaxationTimes * flow.relaxationTime, p.windowFluidTimes * flow.fluidTime);
    c.sampleInterval = c.windowDuration / p.windowSamples;
    c.maxSettleBlocks = p.maxSettleBlocks;
    c.threads = threads;
    return c;
  }

  static void staticPermeability(const SuiteContext& context, const SuiteParameters& p,
                                 const CellParameters& cell, const dem::Packing& packing, SuiteResult& out,
                                 std::ostringstream& md) {
    md << "### Fixed-bed permeability of the initial packing (Stokes limit)\n\n"
       << "PNM: periodic in x, y, inlet/outlet in z (as in the coupled runs); LBM: fully periodic, body "
          "force "
          "(TRT, Bouzidi). k/d^2 with k = mu U_s / |grad p|.\n\n| method | cells/d | k/d^2 | wall (s) "
          "|\n|---|---|---|---|\n";
    dem::PermeabilityProblem prob;
    prob.packing = packing;
    prob.axis = 2;
    prob.viscosity = 1.0e-3;
    prob.density = cell.fluidDensity;
    dem::PermeabilityProblem pnmProb = prob;
    pnmProb.packing.periodic = {true, true, false};
    std::vector<double> res, kl;
    double kPnm = 0.0;
    try {
      const dem::PermeabilityResult r = fluidPermeability("pnm", pnmProb, dempnm::PnmOptions{});
      kPnm = r.k_over_d2;
      CaseResult c;
      c.name = "static k pnm";
      c.method = "pnm";
      c.metrics["k_over_d2"] = r.k_over_d2;
      c.metrics["porosity"] = r.porosity;
      c.wall_s = r.wall_s;
      out.cases.push_back(c);
      md << fmt::format("| pnm | - | {:.5g} | {:.3g} |\n", r.k_over_d2, r.wall_s);
    } catch (const std::exception& e) {
      md << "| pnm | - | error: `" << e.what() << "` | |\n";
    }
    for (double n : p.staticResolutions) {
      try {
        lbm::LbmOptions o;
        o.resolution = n;
        o.threads = context.threads;
        o.tolerance = 1e-5;
        const dem::PermeabilityResult r = fluidPermeability("lbm", prob, o);
        CaseResult c;
        c.name = fmt::format("static k lbm N={:g}", n);
        c.method = "lbm";
        c.params["cells_per_diameter"] = n;
        c.metrics["k_over_d2"] = r.k_over_d2;
        c.wall_s = r.wall_s;
        if (kPnm > 0.0)
          c.metrics["pnm_rel_error"] = metrics::relativeError(kPnm, r.k_over_d2);
        out.cases.push_back(c);
        res.push_back(n);
        kl.push_back(r.k_over_d2);
        md << fmt::format("| lbm | {:g} | {:.5g} | {:.3g} |\n", n, r.k_over_d2, r.wall_s);
        out.datasets.push_back(
            {fmt::format("/periodic_cell/static/lbm_N{:g}_k_over_d2", n), {r.k_over_d2}, {}, "1"});
      } catch (const std::exception& e) {
        md << fmt::format("| lbm | {:g} | error: `{}` | |\n", n, e.what());
      }
    }
    if (res.size() >= 2) {
      const double last = kl.back();
      std::vector<double> change;
      for (double k : kl)
        change.push_back(std::fabs(k - last) / last);
      md << fmt::format("\nLBM change from N = {:g} to N = {:g}: {:.2f} %.", res[res.size() - 2], res.back(),
                        100.0 * change[change.size() - 2]);
      if (kPnm > 0.0)
        md << fmt::format(" PNM vs finest LBM: {:.1f} %.", 100.0 * std::fabs(kPnm - last) / last);
      md << "\n";
      const std::optional<metrics::Extrapolation> ex =
          res.size() >= 3 ? metrics::richardson(res, kl) : std::nullopt;
      if (ex) {
        CaseResult c;
        c.name = "static k lbm extrapolated";
        c.method = "lbm";
        c.metrics["k_over_d2"] = ex->value;
        c.metrics["observed_order"] = ex->order;
        const auto at = std::find(res.begin(), res.end(), p.resolution);
        if (at != res.end()) {
          const double kCoupled = kl[static_cast<std::size_t>(at - res.begin())];
          c.metrics["lbm_error_at_coupled_resolution"] = kCoupled / ex->value - 1.0;
        }
        if (kPnm > 0.0)
          c.metrics["pnm_rel_error"] = kPnm / ex->value - 1.0;
        out.cases.push_back(c);
        md << fmt::format(
            "Richardson extrapolation of the three finest (k = k_inf + C N^-p): observed order p = "
            "{:.2f}, k_inf/d^2 = {:.5g}",
            ex->order, ex->value);
        if (c.metrics.count("lbm_error_at_coupled_resolution"))
          md << fmt::format("; the LBM at the coupled runs' {:g} cells/d is {:+.1f} % off it", p.resolution,
                            100.0 * c.metrics["lbm_error_at_coupled_resolution"]);
        if (kPnm > 0.0)
          md << fmt::format(", the PNM {:+.1f} %", 100.0 * c.metrics["pnm_rel_error"]);
        md << ". This is how much of a PNM-LBM permeability difference in the coupled runs may be LBM "
              "discretisation error.\n";
      } else if (res.size() >= 3) {
        md << "The three finest LBM values are not in the asymptotic range (their differences change sign or "
              "the order is outside [0.3, 4]): no extrapolation.\n";
      }
      PlotSpec conv;
      conv.name = "periodic-cell-lbm-convergence";
      conv.title = "Fixed-bed permeability vs LBM resolution";
      conv.xLabel = "cells per diameter";
      conv.yLabel = "k / d^2";
      conv.series = {{"DEM-LBM (TRT, Bouzidi)", res, kl, {}, "linepoints"}};
      if (kPnm > 0.0)
        conv.lines.push_back({kPnm, false, "PNM (Thompson-Fogler)"});
      if (ex)
        conv.lines.push_back({ex->value, false, fmt::format("LBM extrapolated (order {:.2f})", ex->order)});
      conv.lines.push_back(
          {reference::kozeny_carman::permeabilityOverD2(dem::porosity(packing)), false, "Kozeny-Carman"});
      conv.caption = "Stokes permeability of the initial packing against LBM resolution, with the PNM, the "
                     "Richardson extrapolation of the LBM series (when in the asymptotic range) and "
                     "Kozeny-Carman at the packing's porosity (reference/kozeny_carman).";
      out.plots.push_back(makePlot(conv, context.outDir));
    }
  }

  // Coupled DEM-LBM at retessellationRe on coarser lattices against the main resolution: how the
  // LBM reference itself moves with resolution (measured Re, apparent permeability, v' spread and the
  // distances to the finest run).
  static void resolutionStudy(const SuiteContext& context, const SuiteParameters& p,
                              const CellParameters& cell, const dem::Scene& scene,
                              std::optional<RunResult> finest, SuiteResult& out, std::ostringstream& md) {
    const FlowPoint flow = flowPointFor(cell, p.retessellationRe);
    const RunControl control = controlFor(p, flow, context.threads);
    md << "\n### DEM-LBM convergence with resolution (coupled, Re = " << p.retessellationRe << ")\n\n";
    try {
      if (!finest) {
        LbmSettings ls;
        ls.resolution = p.resolution;
        ls.developFlowMaxSteps = p.lbmDevelopMaxSteps;
        finest = runCoupled(scene, cell, flow, lbmMethod(cell, flow, ls), control);
      }
      md << "| cells/d | measured Re | k_app (m^2) | std v' | hellinger vs finest | ks vs finest | wall (s) "
            "|\n"
            "|---|---|---|---|---|---|---|\n";
      std::vector<double> ns, ks;
      for (double n : p.dynamicResolutions) {
        LbmSettings ls;
        ls.resolution = n;
        ls.developFlowMaxSteps = p.lbmDevelopMaxSteps;
        const RunResult r = runCoupled(scene, cell, flow, lbmMethod(cell, flow, ls), control);
        const Comparison cmp = compare(r, *finest, p.pdfBins);
        CaseResult c = costCase(r, fmt::format("lbm resolution N={:g} Re={:g}", n, p.retessellationRe));
        c.params = {{"re", p.retessellationRe}, {"cells_per_diameter", n}};
        c.metrics["hellinger"] = cmp.hellinger;
        c.metrics["ks"] = cmp.ks;
        c.metrics["wasserstein1"] = cmp.w1;
        c.metrics["permeability_rel_error"] = cmp.permRel;
        c.reference = ReferenceValue{finest->apparentPermeability,
                                     fmt::format("DEM-LBM at {:g} cells/d_p", p.resolution)};
        out.cases.push_back(c);
        md << fmt::format("| {:g} | {:.4g} | {:.4g} | {:.4g} | {:.4f} | {:.4f} | {:.1f} |\n", n,
                          r.measuredReynolds, r.apparentPermeability, stdev(fluctuation(r.vzRelative)),
                          cmp.hellinger, cmp.ks, r.wall_s);
        ns.push_back(n);
        ks.push_back(r.apparentPermeability);
      }
      md << fmt::format("| {:g} | {:.4g} | {:.4g} | {:.4g} | 0 | 0 | {:.1f} |\n", p.resolution,
                        finest->measuredReynolds, finest->apparentPermeability,
                        stdev(fluctuation(finest->vzRelative)), finest->wall_s);
      ns.push_back(p.resolution);
      ks.push_back(finest->apparentPermeability);
      PlotSpec conv;
      conv.name = "periodic-cell-lbm-dynamic-convergence";
      conv.title = "Coupled DEM-LBM: apparent permeability vs resolution";
      conv.xLabel = "cells per diameter";
      conv.yLabel = "k_app = mu U_s / G (m^2)";
      conv.series = {{"DEM-LBM", ns, ks, {}, "linepoints"}};
      conv.caption = "Apparent permeability of the quasi-steady coupled cell against LBM resolution.";
      out.plots.push_back(makePlot(conv, context.outDir));
    } catch (const std::exception& e) {
      md << "**The resolution study stopped with an error:** `" << e.what() << "`\n";
    }
  }

  static void retessellationStudy(const SuiteContext& context, const SuiteParameters& p,
                                  const CellParameters& cell, const dem::Scene& scene, SuiteResult& out,
                                  std::ostringstream& md) {
    const FlowPoint flow = flowPointFor(cell, p.retessellationRe);
    RunControl control = controlFor(p, flow, context.threads);
    PnmSettings threshold, every;
    threshold.fluidTimeStep = every.fluidTimeStep = p.pnmStepRelaxationTimes * flow.relaxationTime;
    every.retessellationFraction = 0.0;
    md << "\n### Re-tessellation policy (DEM-PNM, Re = " << p.retessellationRe << ")\n\n";
    try {
      std::cerr << "periodic-cell: re-tessellation study at Re = " << p.retessellationRe << "\n";
      const RunResult a = runCoupled(scene, cell, flow, pnmMethod(cell, flow, threshold), control);
      const RunResult b = runCoupled(scene, cell, flow, pnmMethod(cell, flow, every), control);
      const Comparison cmp = compare(a, b, p.pdfBins);
      CaseResult c = costCase(a, "retessellation threshold vs every step");
      c.method = "pnm";
      c.params = {{"re", p.retessellationRe}, {"retessellation_fraction", threshold.retessellationFraction}};
      c.metrics["hellinger"] = cmp.hellinger;
      c.metrics["ks"] = cmp.ks;
      c.metrics["wasserstein1"] = cmp.w1;
      c.metrics["force_rel_error"] = cmp.forceRel;
      c.metrics["permeability_rel_error"] = cmp.permRel;
      const double fa = a.componentWall.count("fluid") ? a.componentWall.at("fluid") : a.wall_s;
      const double fb = b.componentWall.count("fluid") ? b.componentWall.at("fluid") : b.wall_s;
      c.metrics["fluid_wall_s_threshold"] = fa;
      c.metrics["fluid_wall_s_every_step"] = fb;
      c.metrics["fluid_time_saved_fraction"] = 1.0 - fa / fb;
      c.reference = ReferenceValue{b.apparentPermeability, "DEM-PNM re-tessellating every fluid step"};
      out.cases.push_back(c);
      CaseResult d = costCase(b, "retessellation every step");
      d.params = {{"re", p.retessellationRe}, {"retessellation_fraction", 0.0}};
      out.cases.push_back(d);
      md << fmt::format(
          "Threshold {:g} R against every fluid step: Hellinger {:.4f}, KS {:.4f}, W1 {:.4g}, mean "
          "force {:.3g} %, apparent permeability {:.3g} %; fluid wall time {:.3g} s against {:.3g} s "
          "({:.0f} % saved), whole run {:.3g} s against {:.3g} s.\n",
          threshold.retessellationFraction, cmp.hellinger, cmp.ks, cmp.w1, 100.0 * cmp.forceRel,
          100.0 * cmp.permRel, fa, fb, 100.0 * (1.0 - fa / fb), a.wall_s, b.wall_s);
    } catch (const std::exception& e) {
      md << "**The re-tessellation study stopped with an error:** `" << e.what() << "`\n";
      std::cerr << "periodic-cell: re-tessellation study: " << e.what() << "\n";
    }
  }
};

} // namespace

std::unique_ptr<Suite> makePeriodicCellSuite() {
  return std::make_unique<PeriodicCellSuite>();
}

} // namespace harness
