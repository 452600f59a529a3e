// PeriodicCellFixedBed: part `fixed_bed` of the periodic-cell suite (issue 16 item 6). The pore
// network's drag on the drag suite's fixed random arrays (harness/comparison/FixedBed.hpp,
// dragArray) against the converged lattice Boltzmann drag stored in reference/lbm_drag (our runs at
// 8-24 cells/d, Richardson-extrapolated) and against Beetstra, van der Hoef & Kuipers 2007
// (reference/beetstra), as a function of Re and phi: the method's error where neither method has
// dynamics, beside the coupled cell's metrics. Only the PNM runs here (about a second per case); the
// LBM figures are the stored ones, so no 24 cells/d run is repeated.
//
// Laws: the PNM as the drag suite runs it (thompson_fogler at its calibrated shape factor, paper_eq5
// inertial term, C_I = 1), and the calibrated series law of issue 11 (thompson_fogler_series at its
// calibrated shape factor, C_I from harness/suites/BedCalibrated.hpp). C_I was fitted on three other packings
// (500 spheres, radii +-20 %) at Re_p 100 and 300 against BVK; these 20-sphere arrays are not in that set,
// and at Re <= 10 the inertial term is a small part of the drag, so this is a held-out judgement of the
// viscous law. Noise floor: the LBM's convergence error |F_24 / F_inf - 1| and the PNM's seed spread (the
// same law on a second packing of the same phi, seed 1), the larger; a PNM-LBM difference within it is marked
// not distinguishable.
#include "harness/Drag.hpp"
#include "harness/comparison/FixedBed.hpp"
#include "harness/suites/BedCalibrated.hpp"
#include "harness/suites/PeriodicCellParts.hpp"
#include "reference/beetstra/beetstra.hpp"
#include "reference/lbm_drag/lbm_drag.hpp"

#include <map>

namespace harness::periodic_cell {

namespace {

struct PnmLaw {
  std::string label, conductance;
  double inertialFactor;
};

std::vector<PnmLaw> fixedBedLaws() {
  std::vector<PnmLaw> laws{{"pnm", "thompson_fogler", 1.0}};
  for (const bed::CalibratedLaw& l : bed::calibratedLaws())
    if (l.viscous == "thompson_fogler_series")
      laws.push_back({fmt::format("pnm-series-ci{:g}", l.inertialFactor), l.viscous, l.inertialFactor});
  return laws;
}

// The PNM's normalised drag F_d / (3 pi mu d U_s) on dragArray(phi, spheres, seed) at Re.
double pnmDrag(const PnmLaw& law, double phi, double re, int spheres, int seed, int threads) {
  dem::PermeabilityProblem problem;
  problem.packing = dragArray(phi, spheres, seed);
  problem.axis = 2;
  problem.viscosity = 1.8e-5; // the drag suite's fluid (air); the normalised drag does not depend on it
  problem.density = 1.2;
  const FluidModelRow& row = fluidModel("pnm");
  std::any options = row.permeabilityDefaults();
  auto& o = std::any_cast<dempnm::PnmOptions&>(options);
  o.conductance = law.conductance;
  o.inertialFactor = law.inertialFactor;
  return fixedBedDrag(row, problem, options, re, {}, threads).normalizedDrag;
}

} // namespace

void fixedBedComparison(const SuiteContext& context, SuiteResult& out, std::ostringstream& md) {
  const std::vector<PnmLaw> laws = fixedBedLaws();
  std::map<std::pair<double, double>, ConvergedValue> lbm;
  for (const reference::lbm_drag::Series& s : reference::lbm_drag::series())
    lbm[{s.phi, s.reynolds}] = convergedValue(s.cellsPerDiameter, s.drag);
  const std::vector<double> phis{0.3, 0.5}, reynolds{0.1, 1.0, 10.0, 100.0};
  const int spheres = reference::lbm_drag::series().front().spheres;
  md << "\n### Fixed beds: the PNM's drag error against the converged LBM\n\n"
     << fmt::format("The drag suite's random fixed arrays ({} spheres, periodic, flow along z; the LBM's "
                    "packing is seed 0, the PNM also runs seed 1 for its seed spread). Converged LBM: "
                    "Richardson value of the stored 8-24 cells/d series (reference/lbm_drag), floor = "
                    "max(LBM convergence error |F_finest/F_inf - 1|, PNM seed spread); interval = the PNM "
                    "against the finest LBM run and against its extrapolation; `~` = not "
                    "distinguishable from the floor. Normalised drag F_d / (3 pi mu d U_s).\n\n",
                    spheres)
     << "| phi | Re | law | PNM | BVK | PNM / BVK - 1 | seed spread | LBM converged (order, floor) | "
        "PNM / LBM - 1 [interval] (floor) |\n|---|---|---|---|---|---|---|---|---|\n";
  std::map<std::string, PlotSeries> errLbm, errBvk;
  for (double phi : phis)
    for (double re : reynolds)
      for (const PnmLaw& law : laws) {
        CaseResult c;
        c.name = fmt::format("fixed_bed phi={:g} Re={:g} {}", phi, re, law.label);
        c.method = "pnm";
        c.params = {{"solid_fraction", phi},
                    {"reynolds", re},
                    {"spheres", double(spheres)},
                    {"inertial_factor", law.inertialFactor}};
        dem::Stopwatch clock;
        try {
          const double f0 = pnmDrag(law, phi, re, spheres, 0, context.threads);
          const double f1 = pnmDrag(law, phi, re, spheres, 1, context.threads);
          const double bvk = reference::beetstra::dragF(phi, re);
          const auto it = lbm.find({phi, re});
          const ConvergedValue none{std::nan(""), 0.0, std::nan(""), 0.0, false};
          const FixedBedError e = fixedBedError(f0, bvk, it == lbm.end() ? none : it->second, f1, bvk);
          c.metrics = {{"normalized_drag", f0},
                       {"normalized_drag_seed1", f1},
                       {"bvk", bvk},
                       {"rel_error_bvk", e.relBvk},
                       {"seed_spread", e.seedSpread}};
          c.reference = ReferenceValue{bvk, "reference/beetstra (Beetstra, van der Hoef & Kuipers 2007)"};
          std::string lbmText = "-", relText = "-";
          if (it != lbm.end()) {
            const ConvergedValue& x = it->second;
            c.metrics["lbm_converged"] = x.value;
            c.metrics["lbm_finest"] = x.finest;
            c.metrics["lbm_order"] = x.order;
            c.metrics["rel_error_lbm"] = e.relLbm;
            c.metrics["rel_error_lbm_ci_lo"] = e.relLbmLo;
            c.metrics["rel_error_lbm_ci_hi"] = e.relLbmHi;
            c.metrics["rel_error_lbm_noise_floor"] = e.floor;
            c.metrics["lbm_convergence_error"] = e.lbmFloor;
            c.metrics["rel_error_lbm_distinguishable"] = e.distinguishable ? 1.0 : 0.0;
            c.reference = ReferenceValue{x.value, "reference/lbm_drag (our LBM, Richardson value)"};
            lbmText =
                fmt::format("{:.4g} ({}, {:.2g})", x.value,
                            x.monotone ? fmt::format("{:.2g}", x.order) : "no order in [0.3, 4]", x.floor);
            relText = fmt::format("{:+.3f} [{:+.3f}, {:+.3f}] ({}{:.2g})", e.relLbm, e.relLbmLo, e.relLbmHi,
                                  e.distinguishable ? "" : "~ ", e.floor);
            PlotSeries& s = errLbm[law.label + fmt::format(" phi {:g}", phi)];
            s.x.push_back(re);
            s.y.push_back(e.relLbm);
            s.yError.push_back(e.floor);
          }
          PlotSeries& b = errBvk[law.label + fmt::format(" phi {:g}", phi)];
          b.x.push_back(re);
          b.y.push_back(e.relBvk);
          md << fmt::format("| {:g} | {:g} | {} | {:.4g} | {:.4g} | {:+.3f} | {:.3f} | {} | {} |\n", phi, re,
                            law.label, f0, bvk, e.relBvk, e.seedSpread, lbmText, relText);
        } catch (const std::exception& ex) {
          c.pass = false;
          c.effects.push_back(std::string("error: ") + ex.what());
          c.metrics["failed"] = 1.0;
          md << fmt::format("| {:g} | {:g} | {} | failed: {} | | | | | |\n", phi, re, law.label, ex.what());
        }
        recordCost(c, clock);
        out.cases.push_back(c);
      }
  PlotSpec spec;
  spec.name = "periodic-cell-fixed-bed-error";
  spec.title = "Fixed beds: PNM drag error";
  spec.xLabel = "Re = rho U_s d / mu (-)";
  spec.yLabel = "F_PNM / F_ref - 1 (-)";
  spec.logX = true;
  for (auto* m : {&errLbm, &errBvk})
    for (auto& [label, s] : *m) {
      s.label = label + (m == &errLbm ? " vs converged LBM (bar: floor)" : " vs BVK");
      s.style = m == &errLbm ? "linepoints" : "dashed";
      spec.series.push_back(s);
    }
  spec.lines = {{0.0, false, "reference", 0.0}};
  spec.caption =
      "The PNM's drag on the drag suite's fixed arrays against the converged LBM (reference/lbm_drag; "
      "error bar = the noise floor: LBM convergence error or PNM seed spread) and against BVK.";
  out.plots.push_back(makePlot(spec, context.outDir));
}

} // namespace harness::periodic_cell
