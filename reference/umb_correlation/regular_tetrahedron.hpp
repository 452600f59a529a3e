// The regular-tetrahedron pore unit behind the paper's Eqs. 12-14 (section 3.3, Fig. 14),
// regenerated in closed form [DERIVED], and the fit of a power law with an offset that the paper
// used ("fitting from MATLAB") to turn the computed curves into Eqs. 12-14.
//
// Four equal spheres of diameter d (radius R = d/2) sit at the vertices of a regular tetrahedron
// of side l >= d (the paper's pore unit, its Fig. 1(c)). For l >= d the spheres do not overlap and
// none reaches the opposite face (vertex height l sqrt(2/3) > R), so the solid inside the
// tetrahedron is four spherical sectors ("spherical pyramids") of the vertex solid angle
//   Omega = arccos(23/27) = 0.5513 sr,   V_solid = 4 (Omega / 4 pi) (4/3) pi R^3 = (4/3) Omega R^3,
//   V_tet = l^3 / (6 sqrt 2),           eps = 1 - V_solid / V_tet.
// Throat (one face, an equilateral triangle of side l with three 60-degree circle sectors of
// radius R): A_f = (sqrt 3 / 4) l^2 - pi R^2 / 2, D_throat = sqrt(4 A_f / pi) (the area-equivalent
// diameter, the convention of dempnm's thompson_fogler law, docs/pnm.md). Throat length: the
// distance between the centres of the two regular tetrahedra sharing the face, twice the
// inradius, L_throat = l / sqrt 6.
// The paper does not state its D and L definitions; these are the ones that reproduce Eqs. 12-14
// (checked in tests/reference/reference_test.cpp and `porebench umb --tetrahedron`).
#pragma once

#include <cmath>
#include <span>
#include <stdexcept>
#include <vector>

namespace reference::umb_correlation {

struct TetrahedronUnit {
  double sideOverD = 1.0;           // l / d
  double porosity = 0.0;            // eps of the pore unit
  double throatDiameterOverD = 0.0; // D_throat / d
  double throatLengthOverD = 0.0;   // L_throat / d
};

inline double regularTetrahedronVertexSolidAngle() {
  return std::acos(23.0 / 27.0);
}

// The pore unit of side l = sideOverD x d (sideOverD >= 1: touching or separated spheres).
inline TetrahedronUnit regularTetrahedronUnit(double sideOverD) {
  if (!(sideOverD >= 1.0))
    throw std::invalid_argument("regular tetrahedron: side l/d must be >= 1 (the spheres overlap below)");
  const double l = sideOverD, r = 0.5; // in units of d
  const double solid = 4.0 / 3.0 * regularTetrahedronVertexSolidAngle() * r * r * r;
  const double tet = l * l * l / (6.0 * std::sqrt(2.0));
  const double fluidArea = std::sqrt(3.0) / 4.0 * l * l - M_PI * r * r / 2.0;
  return {l, 1.0 - solid / tet, std::sqrt(4.0 * fluidArea / M_PI), l / std::sqrt(6.0)};
}

// y = a x^b + c fitted by least squares: for each b on a grid (step 0.001 over [bLo, bHi]) a and c
// are linear least squares, the b of the smallest residual is kept. rSquared = 1 - SS_res / SS_tot.
struct PowerFit {
  double a = 0.0, b = 0.0, c = 0.0, rSquared = 0.0;
};

// Coefficient of determination of the model values `model` against the data `y`.
inline double rSquared(std::span<const double> y, std::span<const double> model) {
  double mean = 0.0;
  for (double v : y)
    mean += v / static_cast<double>(y.size());
  double res = 0.0, tot = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    res += (y[i] - model[i]) * (y[i] - model[i]);
    tot += (y[i] - mean) * (y[i] - mean);
  }
  return tot > 0.0 ? 1.0 - res / tot : 0.0;
}

inline PowerFit fitPowerLawWithOffset(std::span<const double> x, std::span<const double> y, double bLo = 0.5,
                                      double bHi = 5.0) {
  if (x.size() != y.size() || x.size() < 3)
    throw std::invalid_argument("fitPowerLawWithOffset: needs >= 3 points of equal-length x and y");
  PowerFit best;
  double bestRes = INFINITY;
  const double n = static_cast<double>(x.size());
  for (double b = bLo; b <= bHi + 1e-12; b += 0.001) {
    double sp = 0.0, spp = 0.0, sy = 0.0, spy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double p = std::pow(x[i], b);
      sp += p;
      spp += p * p;
      sy += y[i];
      spy += p * y[i];
    }
    const double det = n * spp - sp * sp;
    if (!(std::abs(det) > 0.0))
      continue;
    const double a = (n * spy - sp * sy) / det, c = (sy - a * sp) / n;
    double res = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double e = y[i] - (a * std::pow(x[i], b) + c);
      res += e * e;
    }
    if (res < bestRes) {
      bestRes = res;
      best = {a, b, c, 0.0};
    }
  }
  std::vector<double> model(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    model[i] = best.a * std::pow(x[i], best.b) + best.c;
  best.rSquared = rSquared(y, model);
  return best;
}

// The curve of Fig. 14: l/d from 1 in steps of `step` (the paper's "small addition each step"),
// keeping the units with lo < eps < hi.
inline std::vector<TetrahedronUnit> regularTetrahedronCurve(double lo = 0.3, double hi = 0.7,
                                                            double step = 1e-3) {
  std::vector<TetrahedronUnit> out;
  for (double l = 1.0;; l += step) {
    const TetrahedronUnit u = regularTetrahedronUnit(l);
    if (u.porosity >= hi)
      break;
    if (u.porosity > lo)
      out.push_back(u);
  }
  return out;
}

} // namespace reference::umb_correlation
