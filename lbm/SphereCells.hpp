// SphereCells: the lattice nodes a sphere covers (node centres strictly inside it, Ladd 1994's
// staircase), periodic images wrapped, nodes beyond a non-periodic face skipped. The one loop that
// Geometry::mapParticles (Mapping.cpp) and the incremental re-map (MappingIncremental.cpp) share,
// so both cover exactly the same nodes.
#pragma once

#include "lbm/Mapping.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace lbm {

// visit(cell index, arm = node - centre in lattice units, wrapped node coordinates) for each node.
template <class Visit_T>
void forEachCoveredNode(const LatticeSphere& s, const GridShape& shape, const std::array<bool, 3>& periodic,
                        Visit_T&& visit) {
  const int n[3] = {shape.nx, shape.ny, shape.nz};
  const double r2 = s.radius * s.radius;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<int>(std::ceil(s.centre[a] - s.radius));
    hi[a] = static_cast<int>(std::floor(s.centre[a] + s.radius));
  }
  for (int uz = lo[2]; uz <= hi[2]; ++uz)
    for (int uy = lo[1]; uy <= hi[1]; ++uy)
      for (int ux = lo[0]; ux <= hi[0]; ++ux) {
        const dem::Vec3 arm{ux - s.centre.x, uy - s.centre.y, uz - s.centre.z};
        if (dem::norm2(arm) >= r2)
          continue;
        std::array<int, 3> w = {ux, uy, uz};
        bool inside = true;
        for (int a = 0; a < 3 && inside; ++a)
          if (w[a] < 0 || w[a] >= n[a]) {
            inside = periodic[a];
            w[a] = ((w[a] % n[a]) + n[a]) % n[a];
          }
        if (inside)
          visit(shape.index(w[0], w[1], w[2]), arm, w);
      }
}

} // namespace lbm
