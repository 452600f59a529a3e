// Conductance.cpp: the registered throat laws (see Conductance.hpp for the equations and sources).
#include "dempnm/Conductance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace dempnm {
namespace {

// Paper Eq. 5 viscous term with D* = sqrt(4 A_f / pi): g = A_f D*^2 / (32 mu L) = A_f^2 / (8 pi mu L).
ThroatLaw thompsonFogler(const ThroatGeometry& t, double mu) {
  const double d = std::sqrt(4.0 * t.fluidArea / std::numbers::pi);
  return {t.fluidArea * d * d / (32.0 * mu * t.length), d};
}

// Chareyre et al. 2012: g = A_f (2 R_h)^2 / (8 mu L).
ThroatLaw chareyreHydraulicRadius(const ThroatGeometry& t, double mu) {
  return {0.5 * t.fluidArea * t.hydraulicRadius * t.hydraulicRadius / (mu * t.length),
          4.0 * t.hydraulicRadius};
}

} // namespace

const std::vector<ConductanceLaw>& conductanceLaws() {
  static const std::vector<ConductanceLaw> laws{
      {"thompson_fogler", &thompsonFogler, false,
       "paper Eq. 5; Thompson & Fogler 1997, AIChE J. 43:1377 (D* area-equivalent)"},
      {"chareyre_hydraulic_radius", &chareyreHydraulicRadius, true,
       "Chareyre, Cortis, Catalano, Barthelemy 2012, Transp. Porous Media 94:595"},
  };
  return laws;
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

std::vector<ThroatLaw> throatLaws(const NetworkGeometry& geometry, const ConductanceLaw& law,
                                  double viscosity) {
  std::vector<ThroatLaw> out(geometry.throats.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = law.function(geometry.throats[i], viscosity);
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
        if (t.conductance > 0.0 || geometry.throats[&t - out.data()].fluidArea > 0.0)
          t.conductance = std::clamp(t.conductance, 1e-4 * median, 1e2 * median);
    }
  }
  return out;
}

} // namespace dempnm
