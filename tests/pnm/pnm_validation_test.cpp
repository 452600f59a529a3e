// Validation of the pore network against literature permeabilities, with stated bands.
//
// 1. Simple-cubic arrays vs Zick & Homsy 1982 Table 2 (reference/zick_homsy; K = F/(6 pi mu a U_s),
//    F = |grad p| s^3 per sphere, so K = s^3 / (6 pi a k)). A Delaunay pore network is not exact
//    for SC: each square face throat is split into two triangular throats and, with g ~ A_f^2
//    (Thompson-Fogler, D* area-equivalent), that alone halves the face conductance; the cube's
//    co-spherical cells all share one power centre. The bands below are therefore wide physics
//    bands (the sign and size of the deviation: docs/pnm.md, 'Validation bands'), and each law is
//    also pinned to the deviation measured when the test was written (+-3 %), so a change of the
//    model shows up as a failure to be explained, not as silent drift.
// 2. Random packings, porosity 0.36-0.48, vs Kozeny-Carman k = d^2 eps^3 / (180 (1 - eps)^2)
//    (reference/kozeny_carman; d the mean diameter). Band: +-40 % for the default law
//    (thompson_fogler). Why: the Carman constant 180 and Ergun's 150 differ by 20 % for the same
//    beds, KC ignores the size spread (+-20 % here) and the small periodic samples (~400 spheres)
//    scatter by several %. chareyre_hydraulic_radius MISSES this band at eps >= 0.44 (k/k_KC = 1.41
//    and 1.59 when written; reported in docs/pnm.md, not hidden): for it the test asserts the
//    measured bias (k/k_KC rising with eps, within a factor 2), which is what the comparison of the
//    two laws relies on.
#include "dem/PackingIo.hpp"
#include "dempnm/Conductance.hpp"
#include "dempnm/Permeability.hpp"
#include "reference/beetstra/beetstra.hpp"
#include "reference/kozeny_carman/kozeny_carman.hpp"
#include "reference/lbm_shape_factor/lbm_shape_factor.hpp"
#include "reference/zick_homsy/zick_homsy.hpp"
#include "tests/pnm/PnmTestPackings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>

namespace {

struct ScCase {
  double phi;
  double kZickHomsy;
  double ratioThompsonFogler; // K_PNM / K_ZH measured when written (Release, 2x2x2 cells)
  double ratioChareyre;
};

// K_PNM / K_ZH; shapeFactor absent: the law's default (calibrated) C_s.
double scRatio(double phi, double kZh, const char* law, const char* merge = "none",
               std::optional<double> shapeFactor = {}) {
  const auto p = pnmtest::simpleCubic(std::min(phi, dem::maxSolidFraction(dem::Lattice::SimpleCubic)), 2);
  dempnm::PnmOptions o;
  o.conductance = law;
  o.poreMerge = merge;
  o.shapeFactor = shapeFactor;
  const auto r = dempnm::computePermeability(p, o);
  const double s = p.packing.box.size().x / 2.0;
  const double a = p.packing.radius[0];
  const double k = s * s * s / (6.0 * std::numbers::pi * a * r.permeability_m2);
  EXPECT_LT(r.force_balance_rel_error, 1e-8);
  return k / kZh;
}

TEST(PnmValidation, SimpleCubicVsZickHomsy) {
  const auto& t = reference::zick_homsy::kSimpleCubic;
  // TF pins at the default C_s = 0.7007 (K ~ C_s: 0.7007 x the 4.122 / 3.024 / 2.404 / 2.376 / 2.753
  // measured at C_s = 1 before issue 11's fourth session).
  const ScCase cases[] = {{t[2].phi, t[2].k, 2.889, 0.2183},
                          {t[3].phi, t[3].k, 2.119, 0.3349},
                          {t[4].phi, t[4].k, 1.685, 0.5067},
                          {t[5].phi, t[5].k, 1.665, 0.7443},
                          {t[6].phi, t[6].k, 1.929, 1.0314}};
  for (const ScCase& c : cases) {
    const double tf = scRatio(c.phi, c.kZickHomsy, "thompson_fogler");
    const double ch = scRatio(c.phi, c.kZickHomsy, "chareyre_hydraulic_radius");
    std::printf("SC phi=%.4f  K_ZH=%.3f  TF K/K_ZH=%.4f  Chareyre K/K_ZH=%.4f\n", c.phi, c.kZickHomsy, tf,
                ch);
    // Physics bands: unmerged, TF over-predicts the drag (split face throats, see header) by
    // 1.5x-3.5x at its calibrated C_s; Chareyre's hydraulic radius under-predicts it at low phi,
    // where the cubic pore is large.
    EXPECT_GT(tf, 1.5) << c.phi;
    EXPECT_LT(tf, 3.5) << c.phi;
    EXPECT_GT(ch, 0.15) << c.phi;
    EXPECT_LT(ch, 1.3) << c.phi;
    if (c.phi > 0.44) {
      EXPECT_NEAR(ch, 1.0, 0.3) << "Chareyre at dense SC, phi " << c.phi;
    }
    // Regression pins (+-3 %).
    EXPECT_NEAR(tf / c.ratioThompsonFogler, 1.0, 0.03) << c.phi;
    EXPECT_NEAR(ch / c.ratioChareyre, 1.0, 0.03) << c.phi;
  }
}

// Merged pores (dempnm/PoreMerge.hpp, pore_merge = "coincident", the default): each cube is one
// pore and each square face one window. In SC that changes exactly one thing, the window of two
// triangles (area a each, g ~ 2 a^2) becomes one of area 2a (g ~ 4 a^2), so K_PNM must halve: checked
// to 1 % (the pore volumes do not enter a steady permeability). Against Zick & Homsy the issue's
// target is 20 % for phi 0.216-0.45; at C_s = 1 it was K/K_ZH = 1.509 / 1.200 / 1.187 (missed); with
// the default C_s = 0.7007 fitted on random packings against the LBM (no SC array in the fit) it is
// 1.0575 / 0.8409 / 0.8314 (phi 0.216 / 0.343 / 0.45), within the target (asserted in
// ShapeFactorFittedOnTheLbmCalibrationSet). Pinned (+-3 %) to catch change, not error.
TEST(PnmValidation, SimpleCubicMergedHalvesTheDragAndIsPinned) {
  const auto& t = reference::zick_homsy::kSimpleCubic;
  const double pins[] = {1.0575, 0.8409, 0.8314};
  for (int i : {3, 4, 5}) {
    const double tf = scRatio(t[i].phi, t[i].k, "thompson_fogler", "coincident");
    const double unmerged = scRatio(t[i].phi, t[i].k, "thompson_fogler", "none");
    const double ch = scRatio(t[i].phi, t[i].k, "chareyre_hydraulic_radius", "coincident");
    std::printf("SC merged phi=%.4f  TF K/K_ZH=%.4f (unmerged %.4f)  Chareyre K/K_ZH=%.4f\n", t[i].phi, tf,
                unmerged, ch);
    EXPECT_NEAR(tf / unmerged, 0.5, 0.005) << "phi " << t[i].phi;
    EXPECT_NEAR(tf / pins[i - 3], 1.0, 0.03) << "phi " << t[i].phi;
  }
}

TEST(PnmValidation, RandomPackingsVsKozenyCarman) {
  double previousChareyre = 0.0;
  for (double eps : {0.36, 0.40, 0.44, 0.48}) {
    const auto p = pnmtest::randomBed(eps, 400, {true, true, true}, 7);
    double d = 0.0;
    for (double r : p.packing.radius)
      d += 2.0 * r;
    d /= static_cast<double>(p.packing.size());
    for (const char* law : {"thompson_fogler", "chareyre_hydraulic_radius"}) {
      dempnm::PnmOptions o;
      o.conductance = law;
      const auto r = dempnm::computePermeability(p, o);
      const double kc = reference::kozeny_carman::permeability(d, r.porosity);
      std::printf("random eps=%.4f N=%zu %s k/k_KC=%.4f\n", r.porosity, p.packing.size(), law,
                  r.permeability_m2 / kc);
      const double ratio = r.permeability_m2 / kc;
      if (std::string(law) == "thompson_fogler") {
        EXPECT_NEAR(ratio, 1.0, 0.4) << law << " eps " << eps;
      } else {
        EXPECT_GT(ratio, previousChareyre) << "Chareyre bias not monotonic at eps " << eps;
        EXPECT_GT(ratio, 0.5);
        EXPECT_LT(ratio, 2.0);
        previousChareyre = ratio;
      }
      EXPECT_LT(r.force_balance_rel_error, 1e-8);
      EXPECT_LT(pnmtest::diagnostic(r, "mass_residual_rel"), 1e-10);
    }
  }
}

// thompson_fogler_series (Conductance.hpp): the Poiseuille slices integrated along the throat in
// series instead of the window's area over the whole length (issue 11, item 3). Printed beside
// thompson_fogler on SC (merged, against Zick & Homsy; the target: within 20 % at phi
// 0.216-0.45) and on random packings (against Kozeny-Carman). Asserted: the series law conducts
// more than thompson_fogler everywhere (the section widens away from every window); on SC, where the
// section is known exactly (the cube's square a^2 less the slices of the four spheres at the
// window's corners, pi (R^2 - x^2), the other four not reaching the mid-plane for R < a/2), the
// ratio series / thompson_fogler equals (2/a) int_0^{a/2} A_f^2 / A(x)^2 dx by quadrature to 0.1 %;
// and SC is pinned (+-3 %) to the values measured when written (docs/pnm.md, 'Series law'). Both
// laws at C_s = 1 (set), so the comparison is of the laws' geometry, not of their fitted C_s.
TEST(PnmValidation, SeriesLawAgainstZickHomsyAndKozenyCarman) {
  const auto& t = reference::zick_homsy::kSimpleCubic;
  const double pins[] = {0.9013, 0.6183, 0.5298};
  for (int i : {3, 4, 5}) {
    const double tf = scRatio(t[i].phi, t[i].k, "thompson_fogler", "coincident", 1.0);
    const double series = scRatio(t[i].phi, t[i].k, "thompson_fogler_series", "coincident", 1.0);
    const double r = std::cbrt(3.0 * t[i].phi / (4.0 * std::numbers::pi)); // sphere radius / spacing
    const double af = 1.0 - std::numbers::pi * r * r;
    double quad = 0.0;
    const int n = 20000;
    for (int q = 0; q < n; ++q) {
      const double x = (q + 0.5) * 0.5 / n;
      const double a = 1.0 - std::numbers::pi * std::max(r * r - x * x, 0.0) -
                       std::numbers::pi * std::max(r * r - (1.0 - x) * (1.0 - x), 0.0);
      quad += af * af / (a * a) / n;
    }
    std::printf("SC merged phi=%.4f  TF K/K_ZH=%.4f  series K/K_ZH=%.4f  ratio %.4f (quadrature %.4f)\n",
                t[i].phi, tf, series, series / tf, quad);
    EXPECT_LT(series, tf) << "phi " << t[i].phi;
    EXPECT_NEAR(series / tf / quad, 1.0, 1e-3) << "phi " << t[i].phi;
    EXPECT_NEAR(series / pins[i - 3], 1.0, 0.03) << "phi " << t[i].phi;
  }
  // FCC and BCC (2 x 2 x 2 cells): no exact reference here (Zick & Homsy's BCC/FCC columns are not
  // in reference/), printed for how the law moves them.
  for (const auto lattice : {dem::Lattice::BodyCentredCubic, dem::Lattice::FaceCentredCubic})
    for (double phi : {0.4, 0.5}) {
      const double a = 0.5e-3, cell = dem::latticeCellSize(lattice, a, phi);
      dem::PermeabilityProblem p;
      p.packing = dem::latticePacking(lattice, {2, 2, 2}, a, cell);
      p.viscosity = 1e-3;
      double k[2];
      int j = 0;
      for (const char* law : {"thompson_fogler", "thompson_fogler_series"}) {
        dempnm::PnmOptions o;
        o.conductance = law;
        o.shapeFactor = 1.0;
        k[j++] = dempnm::computePermeability(p, o).permeability_m2 / (4.0 * a * a);
      }
      std::printf("%s phi=%.2f k/d^2 TF %.6f series %.6f (x%.3f)\n",
                  lattice == dem::Lattice::FaceCentredCubic ? "FCC" : "BCC", phi, k[0], k[1], k[1] / k[0]);
      EXPECT_GT(k[1], k[0]) << "phi " << phi;
    }
  for (double eps : {0.36, 0.40, 0.44, 0.48}) {
    const auto p = pnmtest::randomBed(eps, 400, {true, true, true}, 7);
    double d = 0.0;
    for (double r : p.packing.radius)
      d += 2.0 * r;
    d /= static_cast<double>(p.packing.size());
    double k[2];
    int j = 0;
    for (const char* law : {"thompson_fogler", "thompson_fogler_series"}) {
      dempnm::PnmOptions o;
      o.conductance = law;
      o.shapeFactor = 1.0;
      const auto r = dempnm::computePermeability(p, o);
      k[j++] = r.permeability_m2 / reference::kozeny_carman::permeability(d, r.porosity);
    }
    std::printf("random eps=%.2f k/k_KC TF %.4f series %.4f (x%.3f)\n", eps, k[0], k[1], k[1] / k[0]);
    EXPECT_GT(k[1], k[0]) << "eps " << eps;
  }
}

// One row of the inertial-factor calibration (tools/calibrate-inertial-factor.sh; docs/pnm.md
// 'Inertial factor'): the random periodic packing eps 0.45 seed 11 (500 spheres, the script's
// `porebench_packing random 500 0.45 11 periodic`) at Re_p 100 in air with thompson_fogler_series.
// The normalised drag is proportional to dP / U at a fixed U, so C_I = (F_BVK - F_0) / (F_1 - F_0)
// with F_0 the viscous and F_1 the paper_eq5 network. Pinned (+-1 %) to the 0.508 the calibration
// measured at the law's default C_s (1.1769; it was 0.561 at C_s = 1): the bed suite's C_I
// (harness/suites/BedCalibrated.cpp) is the mean of six such rows, and goes stale if this moves.
TEST(PnmValidation, InertialFactorCalibrationRowReproduces) {
  const double r = 0.5e-3, spread = 0.2, eps = 0.45;
  const double side =
      std::cbrt(500 * 4.0 / 3.0 * std::numbers::pi * r * r * r * (1.0 + spread * spread) / (1.0 - eps));
  dem::PermeabilityProblem p;
  p.packing = dem::randomPacking(dem::Box{{0, 0, 0}, {side, side, side}}, {true, true, true}, eps, r, spread,
                                 11, dem::RandomPackingOptions{0.02, 0.0, 400000});
  p.viscosity = 1.8e-5;
  p.density = 1.2;
  p.axis = 2;
  double d = 0.0, solid = 0.0;
  for (double a : p.packing.radius) {
    d += 2.0 * a / static_cast<double>(p.packing.size());
    solid += 4.0 / 3.0 * std::numbers::pi * a * a * a;
  }
  const double phi = solid / p.packing.box.volume();
  const double re = 100.0, u = re * p.viscosity / (p.density * d);
  // F = eps dP V / (L N 3 pi mu d U) (harness/Drag.cpp).
  const double scale =
      (1.0 - phi) * side * side / (p.packing.size() * 3.0 * std::numbers::pi * p.viscosity * d * u);
  dempnm::PnmOptions o;
  o.conductance = "thompson_fogler_series";
  const double k = dempnm::computePermeability(p, o).permeability_m2;
  const double f0 = scale * p.viscosity * u * side / k;
  o.inertial = true;
  o.pressureDrop = p.viscosity * u * side / k;
  const auto fc = dempnm::solveForSuperficialVelocity(p, u, o);
  ASSERT_TRUE(fc.converged);
  const double f1 = scale * fc.pressureDrop;
  const double bvk = reference::beetstra::dragF(phi, re);
  const double ci = (bvk - f0) / (f1 - f0);
  std::printf("eps 0.45 seed 11, Re_p 100, series: F_0 %.3f F_1 %.3f BVK %.3f C_I %.4f\n", f0, f1, bvk, ci);
  EXPECT_NEAR(ci / 0.508, 1.0, 0.01);
}

// The throat shape factor C_s fitted against the converged LBM (reference/lbm_shape_factor: 30-sphere
// periodic packings at eps 0.38-0.48, LBM at 16 and 24 cells/d extrapolated). k_pnm ~ 1 / C_s
// exactly, so C_s = the geometric mean of k_pnm(C_s = 1) / k_LBM over the calibration rows; the test
// recomputes it from the stored packings (so the stored constants cannot go stale, to 1e-3) and
// reports the held-out rows before and after. Then the held-out check of issue 11's target 3:
// simple-cubic arrays (never in the calibration) against Zick & Homsy with the fitted C_s, within
// the 20 % for thompson_fogler (K ~ C_s; measured +5.8 / -15.9 / -16.9 % at phi 0.216 /
// 0.343 / 0.45); the series law is printed (it misses: -27 / -38 % at the two denser arrays).
TEST(PnmValidation, ShapeFactorFittedOnTheLbmCalibrationSet) {
  namespace ref = reference::lbm_shape_factor;
  struct Law {
    const char* name;
    double stored;
  };
  for (const Law law : {Law{"thompson_fogler", ref::kShapeFactorThompsonFogler},
                        Law{"thompson_fogler_series", ref::kShapeFactorThompsonFoglerSeries}}) {
    double logSum = 0.0;
    int nCal = 0;
    std::vector<double> heldOut;
    for (const auto& f : ref::figures) {
      const dem::Box box{{0, 0, 0}, {f.side, f.side, f.side}};
      dem::PermeabilityProblem p;
      p.packing = dem::readPackingCsv(std::string(POREBENCH_SOURCE_DIR) +
                                          "/reference/lbm_shape_factor/packings/" + f.packing,
                                      box, {true, true, true});
      p.axis = 2;
      p.viscosity = 1e-3;
      dempnm::PnmOptions o;
      o.conductance = law.name;
      o.shapeFactor = 1.0; // the fit is of k_pnm(C_s = 1) / k_LBM
      const double ratio = dempnm::computePermeability(p, o).permeability_m2 / ref::extrapolated(f);
      if (f.calibration) {
        logSum += std::log(ratio);
        ++nCal;
      } else {
        heldOut.push_back(ratio);
      }
    }
    ASSERT_GT(nCal, 0);
    ASSERT_FALSE(heldOut.empty());
    const double cs = std::exp(logSum / nCal);
    double before = 0.0, after = 0.0;
    for (double r : heldOut) {
      before += std::abs(r - 1.0) / static_cast<double>(heldOut.size());
      after += std::abs(r / cs - 1.0) / static_cast<double>(heldOut.size());
    }
    std::printf("%s: C_s = %.4f (stored %.4f) from %d calibration rows; held-out mean |k/k_LBM - 1| "
                "%.1f %% at C_s = 1, %.1f %% at the fitted C_s\n",
                law.name, cs, law.stored, nCal, 100.0 * before, 100.0 * after);
    EXPECT_NEAR(cs / law.stored, 1.0, 1e-3) << law.name << ": rerun tools/calibrate-shape-factor.sh";
    EXPECT_EQ(dempnm::conductanceLaw(law.name).calibratedShapeFactor, law.stored)
        << law.name << ": the law's default C_s (dempnm/Conductance.cpp) is not the stored fit";
  }
  const auto& t = reference::zick_homsy::kSimpleCubic;
  for (double phi : {0.216, 0.343, 0.45}) {
    const auto* row =
        std::find_if(t.begin(), t.end(), [&](const auto& r) { return std::abs(r.phi - phi) < 1e-3; });
    ASSERT_NE(row, t.end()) << phi;
    // The default options: each law's fitted C_s (the calibrated default).
    const double tf = scRatio(phi, row->k, "thompson_fogler", "coincident");
    const double series = scRatio(phi, row->k, "thompson_fogler_series", "coincident");
    std::printf("SC phi=%.3f with the fitted (default) C_s: TF K/K_ZH %.4f, series %.4f\n", phi, tf, series);
    EXPECT_LT(std::abs(tf - 1.0), 0.20) << "phi " << phi;
  }
}

} // namespace
