// SphereCells: the lattice nodes a sphere covers (node centres strictly inside it, Ladd 1994's
// staircase), periodic images wrapped, nodes beyond a non-periodic face skipped. The one loop that
// Geometry::mapParticles (Mapping.cpp) and the incremental re-map (MappingIncremental.cpp) share,
// so both cover exactly the same nodes.
#pragma once

#include "lbm/Mapping.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

namespace lbm {

// visit(cell index, arm = node - centre in lattice units, wrapped node coordinates) for each node.
// With an active slab window (Mapping.hpp, ZWindow) the z axis is the window's: an unwrapped global
// plane is visited at every local plane that holds it (twice when the slab with its halos spans the
// whole periodic axis), and off the slab it is skipped.
template <class Visit_T>
void forEachCoveredNode(const LatticeSphere& s, const GridShape& shape, const std::array<bool, 3>& periodic,
                        const ZWindow& zw, Visit_T&& visit) {
  const int n[3] = {shape.nx, shape.ny, shape.nz};
  const double r2 = s.radius * s.radius;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<int>(std::ceil(s.centre[a] - s.radius));
    hi[a] = static_cast<int>(std::floor(s.centre[a] + s.radius));
  }
  const int axes = zw.active() ? 2 : 3; // the axes wrapped below; z by the window otherwise
  for (int uz = lo[2]; uz <= hi[2]; ++uz)
    for (int uy = lo[1]; uy <= hi[1]; ++uy)
      for (int ux = lo[0]; ux <= hi[0]; ++ux) {
        const dem::Vec3 arm{ux - s.centre.x, uy - s.centre.y, uz - s.centre.z};
        if (dem::norm2(arm) >= r2)
          continue;
        std::array<int, 3> w = {ux, uy, uz};
        bool inside = true;
        for (int a = 0; a < axes && inside; ++a)
          if (w[a] < 0 || w[a] >= n[a]) {
            inside = periodic[a];
            w[a] = ((w[a] % n[a]) + n[a]) % n[a];
          }
        if (!inside)
          continue;
        if (axes == 3) {
          visit(shape.index(w[0], w[1], w[2]), arm, w);
          continue;
        }
        int k = uz - zw.offset;
        if (zw.period == 0) {
          if (k >= 0 && k < n[2]) {
            w[2] = k;
            visit(shape.index(w[0], w[1], w[2]), arm, w);
          }
          continue;
        }
        for (k = ((k % zw.period) + zw.period) % zw.period; k < n[2]; k += zw.period) {
          w[2] = k;
          visit(shape.index(w[0], w[1], w[2]), arm, w);
        }
      }
}

template <class Visit_T>
void forEachCoveredNode(const LatticeSphere& s, const GridShape& shape, const std::array<bool, 3>& periodic,
                        Visit_T&& visit) {
  forEachCoveredNode(s, shape, periodic, ZWindow{}, std::forward<Visit_T>(visit));
}

} // namespace lbm
