// PermeabilityReport: the cases, tables, plots and datasets of the permeability suite from its
// runs (design in harness/suites/PermeabilitySuite.cpp; types in PermeabilityResults.hpp).
#include "harness/Plot.hpp"
#include "harness/Report.hpp"
#include "harness/suites/PermeabilityCases.hpp"
#include "harness/suites/PermeabilityResults.hpp"
#include "harness/suites/Suites.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>

namespace harness::permeability_suite {

CaseResult baseCase(const PackingResult& p, const Entry& e) {
  CaseResult c;
  c.name = p.packing.name + " " + e.method.label();
  c.method = e.method.fluid;
  c.params["solid_fraction"] = p.packing.solidFraction;
  c.params["porosity"] = p.packing.porosity;
  c.params["spheres"] = static_cast<double>(p.packing.packing.size());
  c.params["diameter_m"] = kDiameter;
  if (p.packing.family == Family::Random)
    c.params["seed"] = static_cast<double>(p.packing.seed);
  if (e.method.fluid == "lbm") {
    c.params["cells_per_diameter_requested"] = e.method.resolution;
    c.params["cells_per_diameter"] = e.run.diagnostic("cells_per_diameter", e.method.resolution);
    c.params["tau"] = e.run.diagnostic("tau");
  }
  c.metrics["k_over_d2"] = e.run.k_over_d2;
  c.metrics["solver_porosity"] = e.run.solverPorosity;
  c.metrics["force_balance_rel_error"] = e.run.forceBalanceRelError;
  c.metrics["kozeny_carman_rel_error"] = relErr(e.run.k_over_d2, kozenyCarmanKOverD2(p.packing.porosity));
  for (const auto& [k, v] : e.run.diagnostics)
    c.metrics["diag:" + k] = v;
  c.wall_s = e.run.wallSeconds;
  c.cpu_s = e.run.cpuSeconds;
  c.peak_rss_mb = e.run.peakRssMb;
  c.effects = {e.method.fluid == "pnm" ? "fluid:pnm:" + e.method.conductance
                                       : "fluid:lbm:" + e.method.collision + ":" + e.method.boundary};
  for (const auto& [k, v] : e.run.components)
    c.effect_wall_s[k] = v;
  return c;
}

void describe(std::ostringstream& md, const Plan& plan, bool quick) {
  md << "Stokes permeability k = mu U_s / |grad p| of fixed sphere packings, d = " << kDiameter * 1e3
     << " mm, periodic in x, y and z, mean pressure gradient along z (PNM: pressure jump across the "
        "periodic boundary; LBM: Guo body force, TRT, Lambda = 3/16, tau = 1). Every (packing, method) is "
        "a separate `porebench permeability` process, so its wall time and peak memory are its own.\n\n"
     << "- **SC** unit cells (one sphere) at phi = " << fmt::format("{}", fmt::join(plan.scPhi, ", "))
     << ". Reference: Zick & Homsy 1982 Table 2 (exact Stokes solution), k/d^2 = 1/(18 phi K). "
     << fmt::format("Pass: LBM (Bouzidi) at >= {:g} cells/d within {:g} % of Z&H. ", kPassResolution,
                    100 * kLbmTolerance)
     << fmt::format(
            "Pass: PNM `thompson_fogler` (merged pores, its default C_s fitted against the LBM on "
            "random packings, no SC array in the fit) within {:g} % of Z&H's drag coefficient K ~ 1/k "
            "(`drag_rel_error`; the k error is `rel_error`) at phi {:g}-{:g} (issue 11's target). ",
            100 * kPnmScTolerance, kPnmScPhiMin, kPnmScPhiMax)
     << "Coarser LBM, Ladd bounce-back and the other PNM laws are informational.\n"
     << "- **FCC** unit cells (four spheres) at phi = " << fmt::format("{}", fmt::join(plan.fccPhi, ", "))
     << ". The Z&H FCC column is not available (physics.md 3.2): the reference is the finest LBM of the "
        "same cell; "
     << fmt::format("pass: it changes by at most {:g} % from the second-finest resolution. ",
                    100 * kConvergenceTolerance)
     << "Kozeny-Carman is listed beside it, informational (a random-pack correlation).\n"
     << "- **Random** packings of " << plan.spheres
     << " equal spheres (dem::randomPacking; where FIRE jams near random close packing the packing is "
        "accepted with overlaps up to 0.15 R, the overlap reached is in the table and the porosity is "
        "corrected for the overlap lenses) at porosity "
     << fmt::format("{}", fmt::join(plan.randomEps, ", ")) << ", seeds "
     << fmt::format("{}", fmt::join(plan.seeds, ", "))
     << fmt::format(
            ". Pass: the finest LBM within {:g} % of Kozeny-Carman (KC's constant 180 is an empirical "
            "fit with a spread of order 20 % for random sphere packs [MEM, unverified], plus the "
            "seed scatter of a small periodic box), and LBM self-convergence within {:g} %. ",
            100 * kKozenyCarmanTolerance, 100 * kConvergenceTolerance)
     << "PNM against the finest LBM, informational. **The LBM of random packings uses Ladd bounce-back**, "
        "chosen when the Bouzidi runs did not reach the steady state (Bouzidi's interpolated bounce-back "
        "leaks mass; lbm::computePermeability now uses the density-weighted flux and converges, test "
        "LbmPermeability.BouzidiReachesSteadyStateOnARandomPacking, but this plan was not switched).\n"
     << "- LBM resolutions (cells per diameter): SC "
     << fmt::format("{}", fmt::join(plan.latticeResolutions, ", ")) << "; FCC "
     << fmt::format("{}", fmt::join(plan.fccResolutions, ", ")) << "; random "
     << fmt::format("{}", fmt::join(plan.randomResolutions, ", "))
     << ". The solver rounds the cell size so each periodic side holds whole cells; the resolution used is "
        "in each case's params.\n"
     << "- PNM conductance laws: `thompson_fogler` (default) and `chareyre_hydraulic_radius`, on merged "
        "pores "
        "(`pore_merge = coincident`: cells with one power centre are one pore, their shared facets one "
        "window, dempnm/PoreMerge.hpp); `thompson_fogler unmerged` is the network before issue 11 (every "
        "cell a pore). PNM is not exact: its deviation is reported against porosity; only the SC target "
        "above passes or fails.\n\n";
  if (quick)
    md << "Quick mode: few packings, coarse lattices, small random boxes; the full mode runs the whole "
          "sweep.\n\n";
}

void addCases(const PackingResult& pr, SuiteResult& out) {
  const Entry* finest = pr.finestLbm();
  const Entry* second = pr.secondFinestLbm();
  const bool sc = pr.packing.family == Family::SimpleCubic;
  for (const Entry& e : pr.entries) {
    CaseResult c = baseCase(pr, e);
    if (!e.run.ok) {
      c.pass = false;
      c.metrics["failed"] = 1.0;
      out.cases.push_back(c);
      continue;
    }
    const double kc = kozenyCarmanKOverD2(pr.packing.porosity);
    if (sc) {
      const double zh = zickHomsyKOverD2(pr.packing.solidFraction);
      c.reference = ReferenceValue{zh, zickHomsySource(pr.packing.solidFraction)};
      c.metrics["rel_error"] = relErr(e.run.k_over_d2, zh);
      const bool passCase = e.method.fluid == "lbm" && e.method.boundary == "bouzidi" &&
                            e.method.collision == "trt" && e.method.resolution >= kPassResolution;
      if (passCase) {
        c.tolerance = kLbmTolerance;
        c.pass = std::abs(c.metrics["rel_error"]) <= kLbmTolerance;
      }
      const double phi = pr.packing.solidFraction;
      // Z&H tabulate the drag coefficient K ~ 1 / k, and issue 11 states the SC error as K_PNM / K_ZH,
      // so the PNM target is judged on K (drag_rel_error); the k error is beside it.
      c.metrics["drag_rel_error"] = zh / e.run.k_over_d2 - 1.0;
      if (e.method.fluid == "pnm" && e.method.conductance == "thompson_fogler" &&
          e.method.poreMerge == "coincident" && phi >= kPnmScPhiMin - 1e-9 && phi <= kPnmScPhiMax + 1e-9) {
        c.tolerance = kPnmScTolerance;
        c.pass = std::abs(c.metrics["drag_rel_error"]) <= kPnmScTolerance;
      }
    } else if (finest && &e == finest) {
      c.reference = ReferenceValue{kc, kozenyCarmanSource()};
      c.metrics["rel_error"] = relErr(e.run.k_over_d2, kc);
      if (pr.packing.family == Family::Random) {
        c.tolerance = kKozenyCarmanTolerance;
        c.pass = std::abs(c.metrics["rel_error"]) <= kKozenyCarmanTolerance;
      }
    } else if (finest) {
      c.reference = ReferenceValue{
          finest->run.k_over_d2, fmt::format("finest LBM of the same packing ({})", finest->method.label())};
      c.metrics["rel_error"] = relErr(e.run.k_over_d2, finest->run.k_over_d2);
    }
    out.cases.push_back(c);
  }
  if (!sc) {
    CaseResult conv;
    conv.name = pr.packing.name + " lbm convergence";
    conv.method = "lbm";
    conv.params["porosity"] = pr.packing.porosity;
    conv.params["solid_fraction"] = pr.packing.solidFraction;
    conv.tolerance = kConvergenceTolerance;
    if (finest && second) {
      conv.params["cells_per_diameter_finest"] = finest->method.resolution;
      conv.params["cells_per_diameter_second"] = second->method.resolution;
      conv.metrics["rel_change"] = relErr(second->run.k_over_d2, finest->run.k_over_d2);
      conv.reference =
          ReferenceValue{finest->run.k_over_d2, fmt::format("finest LBM ({}); value compared: {}",
                                                            finest->method.label(), second->method.label())};
      conv.pass = std::abs(conv.metrics["rel_change"]) <= kConvergenceTolerance;
    } else {
      conv.pass = false;
      conv.metrics["failed"] = 1.0;
    }
    out.cases.push_back(conv);
  }
}

void tables(std::ostringstream& md, const std::vector<PackingResult>& results) {
  // Column labels: every method that ran, in first-seen order.
  std::vector<MethodSpec> specs;
  for (const PackingResult& pr : results)
    for (const Entry& e : pr.entries)
      if (std::none_of(specs.begin(), specs.end(),
                       [&](const MethodSpec& m) { return m.label() == e.method.label(); }))
        specs.push_back(e.method);
  // PNM first, then LBM by boundary law and resolution.
  std::stable_sort(specs.begin(), specs.end(), [](const MethodSpec& a, const MethodSpec& b) {
    if (a.fluid != b.fluid)
      return a.fluid == "pnm";
    if (a.fluid == "pnm")
      return false;
    return std::tie(a.boundary, a.resolution) < std::tie(b.boundary, b.resolution);
  });
  std::vector<std::string> labels;
  for (const MethodSpec& m : specs)
    labels.push_back(m.label());

  auto cell = [](const PackingResult& pr, const std::string& label, double reference) -> std::string {
    const Entry* e = pr.find(label);
    if (!e)
      return "";
    if (!e->run.ok)
      return "failed";
    return reference > 0.0
               ? fmt::format("{:.4g} ({})", e->run.k_over_d2, pct(relErr(e->run.k_over_d2, reference)))
               : fmt::format("{:.4g}", e->run.k_over_d2);
  };

  for (Family fam : {Family::SimpleCubic, Family::FaceCentredCubic, Family::Random}) {
    std::vector<const PackingResult*> rows;
    for (const PackingResult& pr : results)
      if (pr.packing.family == fam)
        rows.push_back(&pr);
    if (rows.empty())
      continue;
    std::vector<std::string> cols;
    for (const std::string& l : labels)
      for (const PackingResult* pr : rows)
        if (pr->find(l)) {
          cols.push_back(l);
          break;
        }
    if (fam == Family::SimpleCubic)
      md << "### Simple cubic: k/d^2 and deviation from Zick & Homsy\n\n| phi | eps | Z&H k/d^2 | KC k/d^2 "
            "|";
    else if (fam == Family::FaceCentredCubic)
      md << "### FCC: k/d^2 and deviation from the finest LBM of the same cell\n\n| phi | eps | finest LBM "
            "| "
            "KC k/d^2 (finest LBM vs KC) |";
    else
      md << "### Random packings: k/d^2 and deviation from the finest LBM of the same packing\n\n| eps | "
            "seed | "
            "spheres | max overlap | finest LBM | KC k/d^2 (finest LBM vs KC) |";
    for (const std::string& l : cols)
      md << " " << l << " |";
    md << "\n|";
    const std::size_t fixed = fam == Family::Random ? 6 : 4;
    for (std::size_t i = 0; i < fixed + cols.size(); ++i)
      md << "---|";
    md << "\n";
    for (const PackingResult* pr : rows) {
      const double kc = kozenyCarmanKOverD2(pr->packing.porosity);
      const Entry* f = pr->finestLbm();
      double ref = 0.0;
      if (fam == Family::SimpleCubic) {
        ref = zickHomsyKOverD2(pr->packing.solidFraction);
        md << fmt::format("| {:g} | {:.4f} | {:.4g} | {:.4g} |", pr->packing.solidFraction,
                          pr->packing.porosity, ref, kc);
      } else {
        ref = f ? f->run.k_over_d2 : 0.0;
        const std::string fin = f ? fmt::format("{:.4g} ({})", ref, f->method.label()) : "failed";
        const std::string kcs =
            f ? fmt::format("{:.4g} ({})", kc, pct(relErr(ref, kc))) : fmt::format("{:.4g}", kc);
        if (fam == Family::Random)
          md << fmt::format("| {:.4f} | {} | {} | {:.1e} | {} | {} |", pr->packing.porosity, pr->packing.seed,
                            pr->packing.packing.size(), pr->packing.maxOverlapFraction, fin, kcs);
        else
          md << fmt::format("| {:g} | {:.4f} | {} | {} |", pr->packing.solidFraction, pr->packing.porosity,
                            fin, kcs);
      }
      for (const std::string& l : cols)
        md << " " << cell(*pr, l, ref) << " |";
      md << "\n";
    }
    md << "\n";
  }

  // PNM deviation as a function of porosity (mean over seeds for random packs).
  md << "### PNM deviation against porosity\n\nk_PNM / k_ref - 1, with k_ref = Z&H (SC) or the finest LBM "
        "(FCC, random; mean and range over seeds). Merged pores (pore_merge = coincident) unless marked "
        "unmerged.\n\n| family | eps | thompson_fogler | thompson_fogler unmerged | "
        "chareyre_hydraulic_radius |\n|---|---|---|---|---|\n";
  std::map<std::pair<int, long>, std::map<std::string, std::vector<double>>> byPorosity;
  for (const PackingResult& pr : results) {
    const double ref = pr.packing.family == Family::SimpleCubic
                           ? zickHomsyKOverD2(pr.packing.solidFraction)
                           : (pr.finestLbm() ? pr.finestLbm()->run.k_over_d2 : 0.0);
    if (!(ref > 0.0))
      continue;
    const auto key =
        std::make_pair(static_cast<int>(pr.packing.family), std::lround(pr.packing.porosity * 1000.0));
    for (const Entry& e : pr.entries)
      if (e.method.fluid == "pnm" && e.run.ok)
        byPorosity[key][e.method.pnmLaw()].push_back(relErr(e.run.k_over_d2, ref));
  }
  for (const auto& [key, laws] : byPorosity) {
    md << "| " << familyName(static_cast<Family>(key.first)) << " | "
       << fmt::format("{:.3f}", key.second / 1000.0) << " |";
    for (const char* law : {"thompson_fogler", "thompson_fogler unmerged", "chareyre_hydraulic_radius"}) {
      const auto it = laws.find(law);
      if (it == laws.end() || it->second.empty()) {
        md << " - |";
        continue;
      }
      const auto& v = it->second;
      double mean = 0.0;
      for (double x : v)
        mean += x;
      mean /= static_cast<double>(v.size());
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      md << " " << pct(mean);
      if (v.size() > 1)
        md << fmt::format(" ({} to {})", pct(*lo), pct(*hi));
      md << " |";
    }
    md << "\n";
  }
  md << "\n";

  // Failures, with the reason.
  bool header = false;
  for (const PackingResult& pr : results)
    for (const Entry& e : pr.entries)
      if (!e.run.ok) {
        if (!header)
          md << "### Runs that failed\n\n";
        header = true;
        md << "- " << pr.packing.name << " " << e.method.label() << ": `" << e.run.error << "`\n";
      }
  if (header)
    md << "\n";
}

void plots(const SuiteContext& context, const std::vector<PackingResult>& results, SuiteResult& out) {
  PlotSpec k;
  k.name = "permeability-k-vs-porosity";
  k.title = "Stokes permeability of sphere packings";
  k.xLabel = "porosity eps (-)";
  k.yLabel = "k / d^2 (-)";
  k.logY = true;
  double epsMin = 1.0, epsMax = 0.0;
  for (const PackingResult& pr : results) {
    epsMin = std::min(epsMin, pr.packing.porosity);
    epsMax = std::max(epsMax, pr.packing.porosity);
  }
  PlotSeries kc{"Kozeny-Carman", {}, {}, {}, "dashed"};
  for (int i = 0; i <= 40; ++i) {
    const double eps = epsMin - 0.02 + (epsMax - epsMin + 0.04) * i / 40.0;
    if (eps > 0.0 && eps < 1.0) {
      kc.x.push_back(eps);
      kc.y.push_back(kozenyCarmanKOverD2(eps));
    }
  }
  k.series.push_back(kc);
  PlotSeries zh{"Zick & Homsy SC (Table 2)", {}, {}, {}, "linepoints"};
  for (const PackingResult& pr : results)
    if (pr.packing.family == Family::SimpleCubic) {
      zh.x.push_back(pr.packing.porosity);
      zh.y.push_back(zickHomsyKOverD2(pr.packing.solidFraction));
    }
  if (!zh.x.empty())
    k.series.push_back(zh);
  for (Family fam : {Family::SimpleCubic, Family::FaceCentredCubic, Family::Random}) {
    PlotSeries lbmS{familyName(fam) + " LBM " + primaryBoundary(fam) + " (finest)", {}, {}, {}, "scatter"};
    PlotSeries tf{familyName(fam) + " PNM thompson_fogler", {}, {}, {}, "scatter"};
    PlotSeries ch{familyName(fam) + " PNM chareyre_hydraulic_radius", {}, {}, {}, "scatter"};
    PlotSeries tfu{familyName(fam) + " PNM thompson_fogler unmerged", {}, {}, {}, "scatter"};
    for (const PackingResult& pr : results) {
      if (pr.packing.family != fam)
        continue;
      if (const Entry* f = pr.finestLbm()) {
        lbmS.x.push_back(pr.packing.porosity);
        lbmS.y.push_back(f->run.k_over_d2);
      }
      for (const Entry& e : pr.entries)
        if (e.method.fluid == "pnm" && e.run.ok) {
          const std::string law = e.method.pnmLaw();
          PlotSeries& s = law == "thompson_fogler" ? tf : law == "chareyre_hydraulic_radius" ? ch : tfu;
          s.x.push_back(pr.packing.porosity);
          s.y.push_back(e.run.k_over_d2);
        }
    }
    for (PlotSeries* s : {&lbmS, &tf, &tfu, &ch})
      if (!s->x.empty())
        k.series.push_back(*s);
  }
  k.caption =
      "k/d^2 against porosity: SC and FCC unit cells and random packings, by LBM (finest resolution, "
      "TRT; Bouzidi for the unit cells, Ladd for random packs) and PNM (both conductance laws), with Zick "
      "& Homsy (SC) and Kozeny-Carman.";
  out.plots.push_back(makePlot(k, context.outDir));

  PlotSpec dev;
  dev.name = "permeability-pnm-deviation";
  dev.title = "PNM deviation from the reference";
  dev.xLabel = "porosity eps (-)";
  dev.yLabel = "k_PNM / k_ref - 1 (%)";
  for (Family fam : {Family::SimpleCubic, Family::FaceCentredCubic, Family::Random})
    for (const char* law : {"thompson_fogler", "thompson_fogler unmerged", "chareyre_hydraulic_radius"}) {
      PlotSeries s{familyName(fam) + " " + law, {}, {}, {}, "scatter"};
      for (const PackingResult& pr : results) {
        if (pr.packing.family != fam)
          continue;
        const double ref = fam == Family::SimpleCubic
                               ? zickHomsyKOverD2(pr.packing.solidFraction)
                               : (pr.finestLbm() ? pr.finestLbm()->run.k_over_d2 : 0.0);
        const Entry* e = pr.find(std::string("pnm ") + law);
        if (ref > 0.0 && e && e->run.ok) {
          s.x.push_back(pr.packing.porosity);
          s.y.push_back(100.0 * relErr(e->run.k_over_d2, ref));
        }
      }
      if (!s.x.empty())
        dev.series.push_back(s);
    }
  dev.lines.push_back({0.0, false, ""});
  dev.caption = "PNM permeability relative to Zick & Homsy (SC) and to the finest LBM (FCC, random).";
  out.plots.push_back(makePlot(dev, context.outDir));

  PlotSpec conv;
  conv.name = "permeability-lbm-convergence";
  conv.title = "LBM error against resolution";
  conv.xLabel = "cells per diameter";
  conv.yLabel = "|k / k_ref - 1| (%)";
  conv.logX = true;
  conv.logY = true;
  for (const PackingResult& pr : results) {
    const bool sc = pr.packing.family == Family::SimpleCubic;
    const Entry* f = pr.finestLbm();
    const double ref = sc ? zickHomsyKOverD2(pr.packing.solidFraction) : (f ? f->run.k_over_d2 : 0.0);
    if (!(ref > 0.0) || (pr.packing.family == Family::Random && pr.packing.seed != 1))
      continue;
    PlotSeries s{pr.packing.name + (sc ? " vs Z&H" : " vs finest"), {}, {}, {}, "linepoints"};
    for (const Entry& e : pr.entries)
      if (e.method.fluid == "lbm" && e.method.boundary == primaryBoundary(pr.packing.family) && e.run.ok &&
          (sc || &e != f)) {
        s.x.push_back(e.run.diagnostic("cells_per_diameter", e.method.resolution));
        s.y.push_back(std::max(1e-3, 100.0 * std::abs(relErr(e.run.k_over_d2, ref))));
      }
    if (!s.x.empty())
      conv.series.push_back(s);
  }
  conv.lines.push_back({100.0 * kLbmTolerance, false, "3 % target (SC, >= 24 cells/d)"});
  conv.caption =
      "LBM (TRT; Bouzidi for SC and FCC, Ladd for random packings): SC against Zick & Homsy; FCC and "
      "random (seed 1) against the finest resolution of the same packing. Errors below 0.001 % are "
      "drawn at 0.001 %.";
  out.plots.push_back(makePlot(conv, context.outDir));
}

void datasets(const std::vector<PackingResult>& results, SuiteResult& out) {
  for (const PackingResult& pr : results) {
    const std::string base = "/permeability/" + pr.packing.slug;
    out.datasets.push_back({base + "/porosity", {pr.packing.porosity}, {}, "1"});
    for (const Entry& e : pr.entries)
      if (e.run.ok)
        out.datasets.push_back({base + "/" + e.method.key() + "/k_over_d2", {e.run.k_over_d2}, {}, "1"});
  }
}

} // namespace harness::permeability_suite
