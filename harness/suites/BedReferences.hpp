// BedReferences: the bed suite's closed-form references evaluated layer by layer (issue 11).
//
// The bed's spheres are kept inside the inlet and outlet faces, so its end layers are looser than
// the core (global porosity 0.42, core 0.404 for the quick bed); Ergun at the global porosity
// overstates the core's permeability. Here the bed is cut into slabs one diameter thick along the
// flow axis, each slab's porosity is the exact sphere-slab void fraction, and the pressure drop is
// the sum over slabs of the correlation's gradient at that slab's porosity times its thickness
// (slabs in series carry the same superficial velocity):
// - Ergun 1952 (reference/ergun), 150 / 1.75 form;
// - Beetstra, van der Hoef & Kuipers 2007 (reference/beetstra): -dp/dz = n F_tot with
//   n = (1 - eps) / V_p and F_tot = F_d / eps (physics.md 3.1), validity phi 0.1-0.6, Re <= 1000.
// u_mf is where that sum equals the bed's buoyant weight per area (found by bisection; the sum is
// increasing in U).
#pragma once

#include "dem/Packing.hpp"
#include "reference/beetstra/beetstra.hpp"
#include "reference/ergun/ergun.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace harness::bed {

struct Slab {
  double thickness = 0.0; // m
  double porosity = 0.0;
};

// Volume of a sphere (centre z0, radius r) between the planes z = a and z = b.
inline double sphereSlabVolume(double z0, double r, double a, double b) {
  const double lo = std::max(a, z0 - r), hi = std::min(b, z0 + r);
  if (hi <= lo)
    return 0.0;
  auto primitive = [&](double z) { return r * r * (z - z0) - std::pow(z - z0, 3) / 3.0; };
  return M_PI * (primitive(hi) - primitive(lo));
}

inline double slabPorosity(const dem::Packing& packing, double a, double b) {
  double solid = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i)
    solid += sphereSlabVolume(packing.centre[i].z, packing.radius[i], a, b);
  const dem::Vec3 s = packing.box.size();
  return 1.0 - solid / (s.x * s.y * (b - a));
}

// Slabs about `thickness` thick (the box height divided into a whole number of them).
inline std::vector<Slab> slabs(const dem::Packing& packing, double thickness) {
  const double h = packing.box.size().z;
  const int n = std::max(1, static_cast<int>(std::lround(h / thickness)));
  std::vector<Slab> out(n);
  for (int k = 0; k < n; ++k) {
    const double a = packing.box.lo.z + h * k / n, b = packing.box.lo.z + h * (k + 1) / n;
    out[k] = {b - a, slabPorosity(packing, a, b)};
  }
  return out;
}

inline double ergunDp(const std::vector<Slab>& layers, double u, double d, double mu, double rho) {
  double dp = 0.0;
  for (const Slab& s : layers)
    dp += reference::ergun::pressureGradient(u, s.porosity, d, mu, rho).total() * s.thickness;
  return dp;
}

inline double beetstraDp(const std::vector<Slab>& layers, double u, double d, double mu, double rho) {
  const double vp = M_PI * d * d * d / 6.0;
  double dp = 0.0;
  for (const Slab& s : layers) {
    const double phi = 1.0 - s.porosity;
    dp += phi / vp * reference::beetstra::dragForce(phi, u, d, mu, rho) / s.porosity * s.thickness;
  }
  return dp;
}

// Smallest U in (0, uMax] with dp(U) = target, by bisection (dp increasing).
template <class Dp> double velocityAt(Dp dp, double target, double uMax) {
  double lo = 0.0, hi = uMax;
  while (dp(hi) < target)
    hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (dp(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

} // namespace harness::bed
