// SceneChecks: see SceneChecks.hpp.
#include "harness/SceneChecks.hpp"

#include "harness/SceneError.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace harness {

namespace {

const std::array<const char*, 3> kAxes = {"x", "y", "z"};

[[noreturn]] void failParticle(const PlacementContext& c, std::size_t i, const std::string& problem) {
  const ParticleOrigin& o = c.origins[i];
  throw SceneError(c.file, o.line, o.table, o.key,
                   fmt::format("particle {} (entry {} of this source): {}", i, o.indexInSource, problem));
}

// Linked cells of edge >= the largest diameter; minimum image along periodic axes.
void checkOverlaps(const dem::Scene& scene, const PlacementContext& context, double cellEdge) {
  const auto& box = scene.domain.box;
  const auto& periodic = scene.domain.periodic;
  std::array<int, 3> n{};
  const dem::Vec3 size = box.size();
  for (int k = 0; k < 3; ++k)
    n[k] = std::clamp(static_cast<int>(size[k] / cellEdge), 1, 256);
  auto cellOf = [&](const dem::Vec3& x, int k) {
    return std::clamp(static_cast<int>((x[k] - box.lo[k]) / size[k] * n[k]), 0, n[k] - 1);
  };
  std::unordered_map<long long, std::vector<std::size_t>> cells;
  auto keyOf = [&](int a, int b, int c) { return (static_cast<long long>(a) * n[1] + b) * n[2] + c; };
  const auto& ps = scene.particles;
  for (std::size_t i = 0; i < ps.size(); ++i)
    cells[keyOf(cellOf(ps[i].position, 0), cellOf(ps[i].position, 1), cellOf(ps[i].position, 2))].push_back(
        i);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const int c[3] = {cellOf(ps[i].position, 0), cellOf(ps[i].position, 1), cellOf(ps[i].position, 2)};
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          int m[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          bool outside = false;
          for (int k = 0; k < 3; ++k) {
            if (m[k] >= 0 && m[k] < n[k])
              continue;
            if (periodic[k])
              m[k] = (m[k] + n[k]) % n[k]; // small n: a cell may be visited twice, which is harmless
            else
              outside = true;
          }
          if (outside)
            continue;
          const auto it = cells.find(keyOf(m[0], m[1], m[2]));
          if (it == cells.end())
            continue;
          for (std::size_t j : it->second) {
            if (j <= i)
              continue;
            dem::Vec3 d = ps[j].position - ps[i].position;
            for (int k = 0; k < 3; ++k)
              if (periodic[k])
                d[k] -= size[k] * std::round(d[k] / size[k]);
            const double overlap = ps[i].radius + ps[j].radius - dem::norm(d);
            const double fraction = overlap / std::min(ps[i].radius, ps[j].radius);
            if (fraction > context.overlapTolerance) {
              const ParticleOrigin& oj = context.origins[j];
              failParticle(context, i,
                           fmt::format("overlaps particle {} ({} line {}, entry {}) by {:.3g} of the smaller "
                                       "radius; allowed: up to overlap_tolerance = {:g} ([domain])",
                                       j, oj.table, oj.line, oj.indexInSource, fraction,
                                       context.overlapTolerance));
            }
          }
        }
  }
}

} // namespace

void checkPlacement(const dem::Scene& scene, const PlacementContext& c) {
  const auto& box = scene.domain.box;
  const auto& periodic = scene.domain.periodic;
  const double tol = c.overlapTolerance;
  double maxRadius = 0.0;
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const auto& p = scene.particles[i];
    maxRadius = std::max(maxRadius, p.radius);
    for (int k = 0; k < 3; ++k) {
      const double x = p.position[k];
      const bool inside = periodic[k] ? (x >= box.lo[k] && x <= box.hi[k])
                                      : (x - p.radius >= box.lo[k] - tol * p.radius &&
                                         x + p.radius <= box.hi[k] + tol * p.radius);
      if (!inside)
        failParticle(c, i,
                     fmt::format("centre {0} = {1:g} m, radius {2:g} m lies outside the domain along {0} "
                                 "(allowed: {3} from {4:g} to {5:g} m{6})",
                                 kAxes[k], x, p.radius, periodic[k] ? "centre" : "the whole sphere",
                                 box.lo[k], box.hi[k], periodic[k] ? ", periodic" : ""));
    }
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
      const auto& wall = scene.walls[w];
      const double distance = dem::dot(p.position - wall.point, wall.normal);
      if (distance < p.radius * (1.0 - tol))
        failParticle(
            c, i,
            fmt::format("lies {:g} m from wall \"{}\" ({} line {}) with radius {:g} m: it must be on "
                        "the side the normal points to, no closer than its radius",
                        distance, wall.name, c.wallTables[w], c.wallLines[w], p.radius));
    }
  }
  checkOverlaps(scene, c, 2.0 * maxRadius);
}

} // namespace harness
