// Packings shared by the pore-network tests: SC arrays and random packings (dem::PackingGenerator),
// plus the rigid transformations used by the invariance tests.
#pragma once

#include "dem/PackingGenerator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace pnmtest {

inline dem::PermeabilityProblem simpleCubic(double phi, int cells, double radius = 0.5e-3) {
  dem::PermeabilityProblem p;
  const double s = dem::latticeCellSize(dem::Lattice::SimpleCubic, radius, phi);
  p.packing = dem::latticePacking(dem::Lattice::SimpleCubic, {cells, cells, cells}, radius, s);
  p.viscosity = 1e-3;
  p.axis = 2;
  return p;
}

// Random packing of ~n spheres, mean radius 0.5 mm, radius spread +-20 %, at `porosity`; the
// generator's overlap tolerance is 2 % of the radius (overlaps are handled by the geometry).
inline dem::PermeabilityProblem randomBed(double porosity, int n, std::array<bool, 3> periodic,
                                          std::uint64_t seed = 7) {
  const double r = 0.5e-3;
  const double l = std::cbrt(n * 4.0 / 3.0 * std::numbers::pi * r * r * r / (1.0 - porosity));
  dem::PermeabilityProblem p;
  p.packing = dem::randomPacking(dem::Box{{0, 0, 0}, {l, l, l}}, periodic, porosity, r, 0.2, seed,
                                 dem::RandomPackingOptions{0.02, 0.0, 400000});
  p.viscosity = 1e-3;
  p.axis = 2;
  return p;
}

inline dem::PermeabilityProblem translated(dem::PermeabilityProblem p, dem::Vec3 d, bool moveBox) {
  for (auto& c : p.packing.centre)
    c += d;
  if (moveBox) {
    p.packing.box.lo += d;
    p.packing.box.hi += d;
  }
  return p;
}

// 90 degree rotation about z: (x, y, z) -> (-y, x, z) (box remapped accordingly).
inline dem::PermeabilityProblem rotatedZ(dem::PermeabilityProblem p) {
  for (auto& c : p.packing.centre)
    c = {-c.y, c.x, c.z};
  const dem::Box b = p.packing.box;
  p.packing.box = dem::Box{{-b.hi.y, b.lo.x, b.lo.z}, {-b.lo.y, b.hi.x, b.hi.z}};
  std::swap(p.packing.periodic[0], p.packing.periodic[1]);
  return p;
}

inline dem::PermeabilityProblem permuted(dem::PermeabilityProblem p, std::uint64_t seed) {
  std::vector<std::size_t> idx(p.packing.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    idx[i] = i;
  std::shuffle(idx.begin(), idx.end(), std::mt19937_64(seed));
  dem::Packing q = p.packing;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    q.centre[i] = p.packing.centre[idx[i]];
    q.radius[i] = p.packing.radius[idx[i]];
  }
  p.packing = q;
  return p;
}

inline double diagnostic(const dem::PermeabilityResult& r, const std::string& name) {
  for (const auto& [k, v] : r.diagnostics)
    if (k == name)
      return v;
  return NAN;
}

} // namespace pnmtest
