// SceneChecks: see SceneChecks.hpp.
#include "harness/SceneChecks.hpp"

#include "harness/SceneError.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace harness {

namespace {

const std::array<const char*, 3> kAxes = {"x", "y", "z"};

// "particles[0] line 22, entry 1" or "bed.csv line 7".
std::string describe(const ParticleOrigin& o) {
  if (o.table.empty())
    return fmt::format("{} line {}", o.csvFile, o.csvLine);
  if (!o.csvFile.empty())
    return fmt::format("{} line {}, {} line {}", o.table, o.line, o.csvFile, o.csvLine);
  return fmt::format("{} line {}, entry {}", o.table, o.line, o.indexInSource);
}

// `column` is the CSV column the problem is in ("x", "r"), "" when it is the whole row.
[[noreturn]] void failParticle(const PlacementContext& c, std::size_t i, const std::string& column,
                               const std::string& problem) {
  const ParticleOrigin& o = c.origins[i];
  if (o.table.empty())
    throw SceneError(o.csvFile, o.csvLine, "x,y,z,r", column, fmt::format("sphere {}: {}", i, problem));
  const std::string row = o.csvFile.empty() ? fmt::format("entry {} of this source", o.indexInSource)
                                            : fmt::format("{} line {}, column {}", o.csvFile, o.csvLine,
                                                          column.empty() ? "x,y,z,r" : column);
  throw SceneError(c.file, o.line, o.table, o.key, fmt::format("particle {} ({}): {}", i, row, problem));
}

void checkValues(const dem::Scene& scene, const PlacementContext& c) {
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const auto& p = scene.particles[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p.position[k]))
        failParticle(c, i, kAxes[k],
                     fmt::format("centre {} = {} is not finite; allowed: a finite number (m)", kAxes[k],
                                 p.position[k]));
    if (!std::isfinite(p.radius) || !(p.radius > 0.0))
      failParticle(c, i, "r", fmt::format("radius {} is not allowed; allowed: a finite r > 0 (m)", p.radius));
  }
}

void checkInside(const dem::Scene& scene, const PlacementContext& c) {
  const auto& box = scene.domain.box;
  const auto& periodic = scene.domain.periodic;
  const double tol = c.overlapTolerance;
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const auto& p = scene.particles[i];
    for (int k = 0; k < 3; ++k) {
      const double x = p.position[k];
      const bool inside = periodic[k] ? (x >= box.lo[k] && x <= box.hi[k])
                                      : (x - p.radius >= box.lo[k] - tol * p.radius &&
                                         x + p.radius <= box.hi[k] + tol * p.radius);
      if (!inside)
        failParticle(c, i, kAxes[k],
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
            c, i, "",
            fmt::format("lies {:g} m from wall \"{}\" ({} line {}) with radius {:g} m: it must be on "
                        "the side the normal points to, no closer than its radius",
                        distance, wall.name, c.wallTables[w], c.wallLines[w], p.radius));
    }
  }
}

// Linked cells of edge >= the largest diameter; minimum image along periodic axes.
void checkOverlaps(const dem::Scene& scene, const PlacementContext& context, double cellEdge) {
  const auto& box = scene.domain.box;
  const auto& periodic = scene.domain.periodic;
  std::array<int, 3> n{};
  const dem::Vec3 size = box.size();
  for (int k = 0; k < 3; ++k)
    n[k] = std::clamp(static_cast<int>(std::min(size[k] / cellEdge, 256.0)), 1, 256);
  auto cellOf = [&](const dem::Vec3& x, int k) {
    const double f = std::clamp((x[k] - box.lo[k]) / size[k], 0.0, 1.0);
    return std::min(static_cast<int>(f * n[k]), n[k] - 1);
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
            const double distance = dem::norm(d);
            const double smaller = std::min(ps[i].radius, ps[j].radius);
            if (distance <= 1e-9 * smaller)
              failParticle(context, j, "",
                           fmt::format("is a duplicate of particle {} ({}): the same centre (within 1e-9 of "
                                       "the radius); allowed: each sphere once",
                                       i, describe(context.origins[i])));
            const double fraction = (ps[i].radius + ps[j].radius - distance) / smaller;
            if (fraction > context.overlapTolerance)
              failParticle(context, i, "",
                           fmt::format("overlaps particle {} ({}) by {:.3g} of the smaller radius; allowed: "
                                       "up to {} = {:g}",
                                       j, describe(context.origins[j]), fraction, context.toleranceName,
                                       context.overlapTolerance));
          }
        }
  }
}

// Along a periodic axis the packing's period must be the box side. A box longer than the period
// leaves an empty slab at the seam (no sphere reaches across it); one wider than the largest
// diameter cannot be a gap between neighbouring spheres of the packing. A box shorter than the
// period makes spheres overlap their images, which checkOverlaps reports.
void checkTiling(const dem::Scene& scene, const PlacementContext& c, double maxRadius) {
  const auto& box = scene.domain.box;
  for (int k = 0; k < 3; ++k) {
    if (!scene.domain.periodic[k] || scene.particles.empty())
      continue;
    double low = box.hi[k], high = box.lo[k];
    for (const auto& p : scene.particles) {
      low = std::min(low, p.position[k] - p.radius);
      high = std::max(high, p.position[k] + p.radius);
    }
    const double seam = std::max(0.0, low - box.lo[k]) + std::max(0.0, box.hi[k] - high);
    if (seam > 2.0 * maxRadius)
      throw std::invalid_argument(fmt::format(
          "--periodic {0}: {7}: the packing does not tile the box along periodic axis {0}: its spheres "
          "span {1:g} to {2:g} m of the box {3:g} to {4:g} m, leaving an empty slab of {5:g} m at the "
          "periodic seam, more than the largest diameter {6:g} m; allowed: a box whose {0} side is the "
          "packing's period (for a lattice a whole number of cells), or {0} not periodic",
          kAxes[k], low, high, box.lo[k], box.hi[k], seam, 2.0 * maxRadius,
          c.origins.front().csvFile.empty() ? c.file : c.origins.front().csvFile));
  }
}

} // namespace

void checkPlacement(const dem::Scene& scene, const PlacementContext& c) {
  checkValues(scene, c);
  checkInside(scene, c);
  double maxRadius = 0.0;
  for (const auto& p : scene.particles)
    maxRadius = std::max(maxRadius, p.radius);
  checkOverlaps(scene, c, 2.0 * maxRadius);
  if (c.requireTiling)
    checkTiling(scene, c, maxRadius);
}

std::vector<ParticleOrigin> csvOrigins(const std::string& file, const std::vector<int>& lines) {
  std::vector<ParticleOrigin> origins(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    origins[i].indexInSource = i;
    origins[i].csvFile = file;
    origins[i].csvLine = lines[i];
  }
  return origins;
}

} // namespace harness
