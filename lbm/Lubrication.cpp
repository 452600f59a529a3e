// Lubrication: see Lubrication.hpp for the model, its sources and its time integration.
#include "lbm/Lubrication.hpp"

#include <algorithm>
#include <cmath>

namespace lbm {

namespace {

constexpr double pi = 3.14159265358979323846;

double reducedRadius(double a1, double a2) {
  return a2 > 0.0 ? a1 * a2 / (a1 + a2) : a1;
}

// Jeffrey and Onishi 1984, the ln(1/xi) coefficient of Y^A_11 (beta = a2 / a1; a wall: beta -> inf).
double tangentialFactor(double a1, double a2) {
  if (!(a2 > 0.0))
    return 8.0 / 15.0;
  const double b = a2 / a1;
  return 4.0 * b * (2.0 + b + 2.0 * b * b) / (15.0 * (1.0 + b) * (1.0 + b) * (1.0 + b));
}

double flooredGap(double a1, double a2, double h, const LubricationConfig& c) {
  return std::max(h, c.minGapFraction * reducedRadius(a1, a2));
}

} // namespace

double normalLubricationCoefficient(double a1, double a2, double h, const LubricationConfig& c) {
  if (!(h < c.normalCutoff))
    return 0.0;
  const double as = reducedRadius(a1, a2);
  const double g = flooredGap(a1, a2, h, c);
  return 6.0 * pi * c.viscosity * as * as * std::max(0.0, 1.0 / g - 1.0 / c.normalCutoff);
}

double tangentialLubricationCoefficient(double a1, double a2, double h, const LubricationConfig& c) {
  if (!(h < c.tangentialCutoff))
    return 0.0;
  const double g = flooredGap(a1, a2, h, c);
  return 6.0 * pi * c.viscosity * a1 * tangentialFactor(a1, a2) *
         std::max(0.0, std::log(c.tangentialCutoff / g));
}

PairLubrication pairLubrication(const LubricationSphere& s1, const LubricationSphere& s2, const dem::Vec3& n,
                                double h, double dt, const LubricationConfig& c) {
  PairLubrication out;
  const bool wall = !(s2.radius > 0.0);
  const double a1 = s1.radius, a2 = s2.radius;
  const dem::Vec3 surface1 = s1.velocity + dem::cross(s1.angularVelocity, n * a1);
  const dem::Vec3 surface2 = wall ? dem::Vec3{} : s2.velocity + dem::cross(s2.angularVelocity, n * (-a2));
  const dem::Vec3 v = surface2 - surface1;
  const double vn = dem::dot(v, n);
  const dem::Vec3 vt = v - n * vn;
  const double inverseMass =
      (s1.mass > 0.0 ? 1.0 / s1.mass : 0.0) + (!wall && s2.mass > 0.0 ? 1.0 / s2.mass : 0.0);
  const double cn = normalLubricationCoefficient(a1, a2, h, c);
  const double ct = tangentialLubricationCoefficient(a1, a2, h, c);
  // Backward Euler over dt for each direction (Lubrication.hpp, 'Time integration'); the
  // tangential one ignores the rotational inertia (a stronger damping than the translation alone).
  const dem::Vec3 fn = n * (cn * vn / (1.0 + cn * dt * inverseMass));
  const dem::Vec3 ft = vt * (ct / (1.0 + ct * dt * inverseMass));
  out.force1 = fn + ft;
  out.torque1 = dem::cross(n * a1, ft);
  out.torque2 = wall ? dem::Vec3{} : dem::cross(n * (-a2), -ft);
  return out;
}

LubricationStats addLubrication(std::span<const LubricationSphere> spheres, const LubricationConfig& c,
                                std::span<dem::Vec3> force, std::span<dem::Vec3> torque) {
  LubricationStats stats;
  if (!c.enabled || spheres.empty())
    return stats;
  const double cutoff = std::max(c.normalCutoff, c.tangentialCutoff);
  const double dt = 1.0;
  const std::size_t np = spheres.size();
  double rMax = 0.0;
  for (const LubricationSphere& s : spheres)
    rMax = std::max(rMax, s.radius);

  // Sphere-wall pairs: the half-way planes of non-periodic axes at 0.5 and cells - 1.5.
  for (std::size_t p = 0; p < np; ++p)
    for (int a = 0; a < 3; ++a) {
      if (c.periodic[a])
        continue;
      const LubricationSphere wall{};
      for (int side = 0; side < 2; ++side) {
        const double plane = side == 0 ? 0.5 : c.cells[a] - 1.5;
        const double h = side == 0 ? spheres[p].centre[a] - plane - spheres[p].radius
                                   : plane - spheres[p].centre[a] - spheres[p].radius;
        if (!(h < cutoff) || !(h > 0.0))
          continue;
        dem::Vec3 n;
        n[a] = side == 0 ? -1.0 : 1.0;
        const PairLubrication f = pairLubrication(spheres[p], wall, n, h, dt, c);
        force[p] += f.force1;
        torque[p] += f.torque1;
        ++stats.pairs;
        stats.minGap = std::min(stats.minGap, h);
      }
    }

  // Sphere pairs, through a cell list of bins at least 2 rMax + cutoff wide (all pairs when an
  // axis has fewer than three bins).
  const double bin = 2.0 * rMax + cutoff;
  std::array<int, 3> m{};
  bool brute = false;
  for (int a = 0; a < 3; ++a) {
    m[a] = std::max(1, static_cast<int>(std::floor(c.cells[a] / bin)));
    brute = brute || m[a] < 3;
  }
  const auto pair = [&](std::size_t p, std::size_t q) {
    dem::Vec3 d = spheres[q].centre - spheres[p].centre;
    for (int a = 0; a < 3; ++a)
      if (c.periodic[a])
        d[a] -= c.cells[a] * std::round(d[a] / c.cells[a]);
    const double r = dem::norm(d);
    const double h = r - spheres[p].radius - spheres[q].radius;
    if (!(h < cutoff) || !(h > 0.0))
      return; // overlapping pairs are the DEM contact law's (Lubrication.hpp)
    const dem::Vec3 n = d * (1.0 / r);
    const PairLubrication f = pairLubrication(spheres[p], spheres[q], n, h, dt, c);
    force[p] += f.force1;
    force[q] -= f.force1;
    torque[p] += f.torque1;
    torque[q] += f.torque2;
    ++stats.pairs;
    stats.minGap = std::min(stats.minGap, h);
  };
  if (brute) {
    for (std::size_t p = 0; p < np; ++p)
      for (std::size_t q = p + 1; q < np; ++q)
        pair(p, q);
    return stats;
  }
  const auto binOf = [&](const dem::Vec3& x, int a) {
    const double w = c.cells[a] / static_cast<double>(m[a]);
    int k = static_cast<int>(std::floor(x[a] / w));
    return c.periodic[a] ? ((k % m[a]) + m[a]) % m[a] : std::clamp(k, 0, m[a] - 1);
  };
  const std::size_t nb = static_cast<std::size_t>(m[0]) * m[1] * m[2];
  std::vector<std::size_t> start(nb + 1, 0), order(np), binIndex(np);
  for (std::size_t p = 0; p < np; ++p) {
    const std::size_t b =
        binOf(spheres[p].centre, 0) +
        static_cast<std::size_t>(m[0]) *
            (binOf(spheres[p].centre, 1) + static_cast<std::size_t>(m[1]) * binOf(spheres[p].centre, 2));
    binIndex[p] = b;
    ++start[b + 1];
  }
  for (std::size_t b = 0; b < nb; ++b)
    start[b + 1] += start[b];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t p = 0; p < np; ++p)
    order[fill[binIndex[p]]++] = p;
  for (std::size_t p = 0; p < np; ++p) {
    const int b[3] = {static_cast<int>(binIndex[p] % m[0]), static_cast<int>((binIndex[p] / m[0]) % m[1]),
                      static_cast<int>(binIndex[p] / (static_cast<std::size_t>(m[0]) * m[1]))};
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int k[3] = {b[0] + dx, b[1] + dy, b[2] + dz};
          bool inside = true;
          for (int a = 0; a < 3; ++a) {
            if (k[a] >= 0 && k[a] < m[a])
              continue;
            if (!c.periodic[a])
              inside = false;
            k[a] = (k[a] + m[a]) % m[a];
          }
          if (!inside)
            continue;
          const std::size_t nbIndex =
              k[0] + static_cast<std::size_t>(m[0]) * (k[1] + static_cast<std::size_t>(m[1]) * k[2]);
          for (std::size_t s = start[nbIndex]; s < start[nbIndex + 1]; ++s)
            if (order[s] > p)
              pair(p, order[s]);
        }
  }
  return stats;
}

} // namespace lbm
