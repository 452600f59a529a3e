// Conductance.cpp: the registered throat laws (see Conductance.hpp for the equations and sources).
#include "dempnm/Conductance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dempnm {
namespace {

// Paper Eq. 5 viscous term with D* = sqrt(4 A_f / pi): g = A_f D*^2 / (32 C_s mu L).
ThroatLaw thompsonFogler(const ThroatGeometry& t, const LawParameters& p) {
  const double d = std::sqrt(4.0 * t.fluidArea / std::numbers::pi);
  return {t.fluidArea * d * d / (32.0 * p.shapeFactor * p.viscosity * t.length), d};
}

// Lubrication (Hagen-Poiseuille per slice, area-equivalent diameter) along the two halves of the
// throat in series (Conductance.hpp): 1/g = 8 pi C_s mu 2 I(L / 2), I(h) = int_0^h dx / A(x)^2 with
// A(x) = A_f + S_theta x^2 below rho and A_t beyond, rho^2 = (A_t - A_f) / S_theta.
ThroatLaw thompsonFoglerSeries(const ThroatGeometry& t, const LawParameters& p) {
  const double d = std::sqrt(4.0 * t.fluidArea / std::numbers::pi);
  const double a = t.fluidArea, b = t.sectorAngle, solid = t.totalArea - t.fluidArea;
  if (!(a > 0.0) || !(b > 0.0) || !(solid > 0.0))
    return thompsonFogler(t, p);
  const double rho = std::sqrt(solid / b), h = 0.5 * t.length, x = std::min(h, rho);
  const double i = x / (2.0 * a * (a + b * x * x)) +
                   std::atan(x * std::sqrt(b / a)) / (2.0 * a * std::sqrt(a * b)) +
                   std::max(h - rho, 0.0) / (t.totalArea * t.totalArea);
  return {1.0 / (8.0 * std::numbers::pi * p.shapeFactor * p.viscosity * 2.0 * i), d};
}

// Chareyre et al. 2012: g = A_f (2 R_h)^2 / (8 mu L).
ThroatLaw chareyreHydraulicRadius(const ThroatGeometry& t, const LawParameters& p) {
  return {0.5 * t.fluidArea * t.hydraulicRadius * t.hydraulicRadius / (p.viscosity * t.length),
          4.0 * t.hydraulicRadius};
}

// Paper Eq. 5 inertial term rho L U^2 / (2 D*), U = q / A_f.
double paperEq5(const ThroatGeometry& w, const ThroatLaw& law, double, double, double rho) {
  if (!(law.inertialDiameter > 0.0) || !(w.fluidArea > 0.0))
    return 0.0;
  return rho * w.length / (2.0 * law.inertialDiameter * w.fluidArea * w.fluidArea);
}

// Sudden contraction + Borda-Carnot expansion at a window narrower than its smaller pore (White,
// Fluid Mechanics, section 6.9): K = 0.42 (1 - sigma) + (1 - sigma)^2.
double constriction(const ThroatGeometry& w, const ThroatLaw&, double voidA, double voidB, double rho) {
  const double v = std::min(voidA, voidB);
  if (!(w.fluidArea > 0.0) || !(v > 0.0))
    return 0.0;
  const double dp = std::cbrt(6.0 * v / std::numbers::pi);
  const double sigma = w.fluidArea / (0.25 * std::numbers::pi * dp * dp);
  if (sigma >= 1.0)
    return 0.0;
  const double k = 0.42 * (1.0 - sigma) + (1.0 - sigma) * (1.0 - sigma);
  return k * rho / (2.0 * w.fluidArea * w.fluidArea);
}

} // namespace

const std::vector<ConductanceLaw>& conductanceLaws() {
  static const std::vector<ConductanceLaw> laws{
      // calibratedShapeFactor: the fit on the calibration rows of reference/lbm_shape_factor
      // (geometric mean of k_pnm(C_s = 1) / k_LBM; tools/calibrate-shape-factor.sh; the test
      // PnmValidation.ShapeFactorFittedOnTheLbmCalibrationSet keeps it equal to the stored fit).
      {"thompson_fogler", &thompsonFogler, false, false, 0.7007,
       "paper Eq. 5; Thompson & Fogler 1997, AIChE J. 43:1377 (D* area-equivalent, shape factor C_s)"},
      {"thompson_fogler_series", &thompsonFoglerSeries, false, false, 1.1769,
       "Thompson & Fogler 1997 Poiseuille form integrated along the throat's two halves in series "
       "(lubrication; Valvatne & Blunt 2004, Water Resour. Res. 40:W07406, pore-throat-pore in series)"},
      {"chareyre_hydraulic_radius", &chareyreHydraulicRadius, true, true, 1.0,
       "Chareyre, Cortis, Catalano, Barthelemy 2012, Transp. Porous Media 94:595"},
  };
  return laws;
}

double shapeFactorOf(const ConductanceLaw& law, const std::optional<double>& set) {
  return set ? *set : law.calibratedShapeFactor;
}

const ConductanceLaw& conductanceLaw(const std::string& name) {
  for (const ConductanceLaw& law : conductanceLaws())
    if (name == law.name)
      return law;
  std::string known;
  for (const ConductanceLaw& law : conductanceLaws())
    known += std::string(known.empty() ? "" : ", ") + law.name;
  throw std::invalid_argument("pnm: unknown conductance law '" + name + "'; known laws: " + known);
}

std::vector<ThroatLaw> throatLaws(const std::vector<ThroatGeometry>& throats, const ConductanceLaw& law,
                                  const LawParameters& parameters) {
  std::vector<ThroatLaw> out(throats.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = law.function(throats[i], parameters);
  if (law.clampToMedian && !out.empty()) {
    std::vector<double> g;
    g.reserve(out.size());
    for (const ThroatLaw& t : out)
      if (t.conductance > 0.0)
        g.push_back(t.conductance);
    if (!g.empty()) {
      std::nth_element(g.begin(), g.begin() + g.size() / 2, g.end());
      const double median = g[g.size() / 2];
      for (ThroatLaw& t : out)
        if (t.conductance > 0.0 || throats[&t - out.data()].fluidArea > 0.0)
          t.conductance = std::clamp(t.conductance, 1e-4 * median, 1e2 * median);
    }
  }
  return out;
}

const std::vector<InertialLaw>& inertialLaws() {
  static const std::vector<InertialLaw> laws{
      {"paper_eq5", &paperEq5, "paper Eq. 5, rho L U^2 / (2 D*) at every window"},
      {"constriction", &constriction,
       "sudden contraction + Borda-Carnot expansion at windows narrower than the pore; White, Fluid "
       "Mechanics, section 6.9"},
  };
  return laws;
}

const InertialLaw& inertialLaw(const std::string& name) {
  for (const InertialLaw& law : inertialLaws())
    if (name == law.name)
      return law;
  throw std::invalid_argument("pnm: unknown inertial law '" + name +
                              "'; known laws: " + "paper_eq5, constriction");
}

std::vector<std::string> inertialLawNames() {
  std::vector<std::string> names;
  for (const InertialLaw& law : inertialLaws())
    names.emplace_back(law.name);
  return names;
}

} // namespace dempnm
