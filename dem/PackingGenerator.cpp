// PackingGenerator: lattices and random packings (algorithms and sources in PackingGenerator.hpp).
//
// Random packings are relaxed in units of the mean radius: positions x / R_mean, unit masses,
// a harmonic repulsion F = delta (delta the overlap of radii inflated by half the overlap
// tolerance plus half the requested gap), so that an energy-free state of the inflated spheres
// satisfies the tolerance for the real ones with margin. A half neighbour list built from a linked
// cell list (skin 0.3) is rebuilt when a sphere has moved more than half the skin.
#include "dem/PackingGenerator.hpp"

#include "dem/Stopwatch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem {

int spheresPerCell(Lattice lattice) {
  switch (lattice) {
  case Lattice::SimpleCubic:
    return 1;
  case Lattice::BodyCentredCubic:
    return 2;
  case Lattice::FaceCentredCubic:
    return 4;
  }
  return 0;
}

// Touching distance / cell edge: SC a, BCC sqrt(3) a / 2, FCC a / sqrt(2).
static double touchingDistanceOverCell(Lattice lattice) {
  switch (lattice) {
  case Lattice::SimpleCubic:
    return 1.0;
  case Lattice::BodyCentredCubic:
    return std::sqrt(3.0) / 2.0;
  case Lattice::FaceCentredCubic:
    return 1.0 / std::sqrt(2.0);
  }
  return 0.0;
}

double maxSolidFraction(Lattice lattice) {
  const double a = 2.0 / touchingDistanceOverCell(lattice); // cell edge for unit radius, touching
  return spheresPerCell(lattice) * (4.0 / 3.0) * std::numbers::pi / (a * a * a);
}

double latticeCellSize(Lattice lattice, double radius, double solidFraction) {
  if (!(radius > 0.0))
    throw std::invalid_argument("latticeCellSize: radius must be positive");
  const double maxPhi = maxSolidFraction(lattice);
  if (!(solidFraction > 0.0) || solidFraction > maxPhi * (1.0 + 1e-12)) {
    std::ostringstream msg;
    msg << "latticeCellSize: solid fraction " << solidFraction << " is outside (0, " << maxPhi
        << "], the range of this lattice";
    throw std::invalid_argument(msg.str());
  }
  const double cellVolume = spheresPerCell(lattice) * (4.0 / 3.0) * std::numbers::pi * radius * radius *
                            radius / std::min(solidFraction, maxPhi);
  return std::cbrt(cellVolume);
}

Packing latticePacking(Lattice lattice, std::array<int, 3> cells, double radius, double cellSize,
                       Vec3 origin) {
  if (cells[0] <= 0 || cells[1] <= 0 || cells[2] <= 0)
    throw std::invalid_argument("latticePacking: the number of cells per axis must be positive");
  if (!(radius > 0.0) || !(cellSize > 0.0))
    throw std::invalid_argument("latticePacking: radius and cell size must be positive");
  if (2.0 * radius > touchingDistanceOverCell(lattice) * cellSize * (1.0 + 1e-12))
    throw std::invalid_argument("latticePacking: spheres overlap; the cell size must be at least " +
                                std::to_string(2.0 * radius / touchingDistanceOverCell(lattice)) + " m");
  std::vector<Vec3> basis{{0.0, 0.0, 0.0}};
  if (lattice == Lattice::BodyCentredCubic)
    basis.push_back({0.5, 0.5, 0.5});
  if (lattice == Lattice::FaceCentredCubic) {
    basis.push_back({0.5, 0.5, 0.0});
    basis.push_back({0.5, 0.0, 0.5});
    basis.push_back({0.0, 0.5, 0.5});
  }
  Packing p;
  p.box.lo = origin;
  p.box.hi = origin + Vec3{cells[0] * cellSize, cells[1] * cellSize, cells[2] * cellSize};
  p.periodic = {true, true, true};
  // Offset by a quarter cell so no centre sits exactly on a box face.
  const Vec3 shift{0.25, 0.25, 0.25};
  for (int i = 0; i < cells[0]; ++i)
    for (int j = 0; j < cells[1]; ++j)
      for (int k = 0; k < cells[2]; ++k)
        for (const Vec3& b : basis) {
          const Vec3 f = Vec3{double(i), double(j), double(k)} + b + shift;
          p.centre.push_back(origin + f * cellSize);
          p.radius.push_back(radius);
        }
  return p;
}

double porosity(const Packing& packing) {
  double solid = 0.0;
  for (double r : packing.radius)
    solid += (4.0 / 3.0) * std::numbers::pi * r * r * r;
  return 1.0 - solid / packing.box.volume();
}

namespace {

// Minimum-image separation vector from a to b on the periodic axes.
struct Periodicity {
  Vec3 length;
  std::array<bool, 3> periodic;
  Vec3 delta(const Vec3& a, const Vec3& b) const {
    Vec3 d = b - a;
    for (int k = 0; k < 3; ++k)
      if (periodic[k])
        d[k] -= length[k] * std::nearbyint(d[k] / length[k]);
    return d;
  }
};

// Half neighbour list (i < j) of all pairs closer than `cutoff`, from a linked cell list.
void buildPairs(const std::vector<Vec3>& x, const Vec3& lo, const Periodicity& per, double cutoff,
                std::vector<std::pair<int, int>>& pairs) {
  pairs.clear();
  std::array<int, 3> n{};
  for (int k = 0; k < 3; ++k)
    n[k] = std::max(1, static_cast<int>(per.length[k] / cutoff));
  const auto cellOf = [&](const Vec3& p, int k) {
    const int c = static_cast<int>(std::floor((p[k] - lo[k]) / per.length[k] * n[k]));
    if (per.periodic[k])
      return ((c % n[k]) + n[k]) % n[k];
    return std::clamp(c, 0, n[k] - 1);
  };
  const std::size_t ncells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  std::vector<int> head(ncells, -1), next(x.size(), -1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t c =
        (static_cast<std::size_t>(cellOf(x[i], 0)) * n[1] + cellOf(x[i], 1)) * n[2] + cellOf(x[i], 2);
    next[i] = head[c];
    head[c] = static_cast<int>(i);
  }
  const double cut2 = cutoff * cutoff;
  std::vector<std::size_t> neighbourCells;
  for (int a = 0; a < n[0]; ++a)
    for (int b = 0; b < n[1]; ++b)
      for (int c = 0; c < n[2]; ++c) {
        neighbourCells.clear();
        for (int da = -1; da <= 1; ++da)
          for (int db = -1; db <= 1; ++db)
            for (int dc = -1; dc <= 1; ++dc) {
              int q[3] = {a + da, b + db, c + dc};
              bool inside = true;
              for (int k = 0; k < 3; ++k) {
                if (per.periodic[k])
                  q[k] = ((q[k] % n[k]) + n[k]) % n[k];
                else if (q[k] < 0 || q[k] >= n[k])
                  inside = false;
              }
              if (inside)
                neighbourCells.push_back((static_cast<std::size_t>(q[0]) * n[1] + q[1]) * n[2] + q[2]);
            }
        std::sort(neighbourCells.begin(), neighbourCells.end());
        neighbourCells.erase(std::unique(neighbourCells.begin(), neighbourCells.end()), neighbourCells.end());
        const std::size_t self = (static_cast<std::size_t>(a) * n[1] + b) * n[2] + c;
        for (int i = head[self]; i >= 0; i = next[i])
          for (std::size_t nc : neighbourCells)
            for (int j = head[nc]; j >= 0; j = next[j])
              if (j > i && norm2(per.delta(x[i], x[j])) < cut2)
                pairs.emplace_back(i, j);
      }
}

} // namespace

double maxOverlapFraction(const Packing& packing) {
  if (packing.size() < 2)
    return -std::numeric_limits<double>::infinity();
  const Periodicity per{packing.box.size(), packing.periodic};
  const double rmax = *std::max_element(packing.radius.begin(), packing.radius.end());
  std::vector<std::pair<int, int>> pairs;
  // The cut-off covers every touching pair; with no pair inside it the packing is reported as
  // separated by at least the cut-off margin.
  buildPairs(packing.centre, packing.box.lo, per, 2.5 * rmax, pairs);
  double worst = -std::numeric_limits<double>::infinity();
  for (auto [i, j] : pairs) {
    const double d = norm(per.delta(packing.centre[i], packing.centre[j]));
    const double ri = packing.radius[i], rj = packing.radius[j];
    worst = std::max(worst, (ri + rj - d) / std::min(ri, rj));
  }
  if (pairs.empty())
    worst = -0.5 * rmax / rmax;
  return worst;
}

namespace {

void checkBox(const Box& box, const char* who) {
  const Vec3 s = box.size();
  if (!(s.x > 0.0 && s.y > 0.0 && s.z > 0.0))
    throw std::invalid_argument(std::string(who) + ": the box must have positive extent on every axis");
}

// Relaxes overlaps of spheres with radii `r` + inflate (normalised by R_mean) in a box of size
// `len` (normalised) until no inflated pair overlaps or the largest real overlap / min radius is
// below realTolerance (converged), or maxIterations; x is updated in place.
struct Relaxation {
  int iterations = 0;
  bool converged = false;
};

Relaxation relaxOverlaps(std::vector<Vec3>& x, const std::vector<double>& r, const Vec3& len,
                         std::array<bool, 3> periodic, double inflate, double realTolerance,
                         int maxIterations) {
  const std::size_t n = x.size();
  const Periodicity per{len, periodic};
  const Vec3 lo{0.0, 0.0, 0.0};
  const double rmax = *std::max_element(r.begin(), r.end()) + inflate;
  const double skin = 0.3;
  const double cutoff = 2.0 * rmax + skin;
  std::vector<Vec3> v(n), f(n), xAtBuild;
  std::vector<std::pair<int, int>> pairs;
  // Periodic axes wrap; wall axes keep the centre inside the box (the walls themselves are soft,
  // see the force loop) so that a sphere can never leave it.
  const auto project = [&](Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      if (periodic[k])
        p[k] -= len[k] * std::floor(p[k] / len[k]);
      else
        p[k] = std::clamp(p[k], 0.0, len[k]);
    }
  };
  const auto rebuild = [&]() {
    buildPairs(x, lo, per, cutoff, pairs);
    xAtBuild = x;
  };
  for (std::size_t i = 0; i < n; ++i)
    project(x[i]);
  rebuild();
  // FIRE parameters, Bitzek et al. 2006 (Table/text): N_min 5, f_inc 1.1, f_dec 0.5, alpha_0 0.1,
  // f_alpha 0.99; dt_max 10 dt_0 would be 1.0 here, capped at 0.2 for the contact stiffness 1.
  const double dtMax = 0.2, maxStep = 0.05;
  double dt = 0.05, alpha = 0.1;
  int sinceNegative = 0;
  Relaxation out;
  for (int it = 0; it < maxIterations; ++it) {
    out.iterations = it + 1;
    std::fill(f.begin(), f.end(), Vec3{});
    bool anyOverlap = false;
    double worstReal = -1.0;
    for (auto [i, j] : pairs) {
      const Vec3 d = per.delta(x[i], x[j]);
      const double dist2 = norm2(d);
      const double sum = r[i] + r[j] + 2.0 * inflate;
      if (dist2 >= sum * sum)
        continue;
      const double dist = std::sqrt(dist2);
      const double overlap = sum - dist;
      anyOverlap = true;
      worstReal = std::max(worstReal, (r[i] + r[j] - dist) / std::min(r[i], r[j]));
      const Vec3 nrm = dist > 1e-12 ? d / dist : Vec3{1.0, 0.0, 0.0};
      f[i] -= nrm * overlap;
      f[j] += nrm * overlap;
    }
    // Walls on non-periodic axes: the same harmonic repulsion against the box faces.
    for (int k = 0; k < 3; ++k) {
      if (periodic[k])
        continue;
      for (std::size_t i = 0; i < n; ++i) {
        const double reach = r[i] + inflate;
        const double below = reach - x[i][k], above = x[i][k] + reach - len[k];
        if (below > 0.0) {
          f[i][k] += below;
          anyOverlap = true;
          worstReal = std::max(worstReal, (r[i] - x[i][k]) / r[i]);
        }
        if (above > 0.0) {
          f[i][k] -= above;
          anyOverlap = true;
          worstReal = std::max(worstReal, (x[i][k] + r[i] - len[k]) / r[i]);
        }
      }
    }
    if (!anyOverlap || worstReal < realTolerance) {
      out.converged = true;
      return out;
    }
    // FIRE step.
    double power = 0.0, vv = 0.0, ff = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      power += dot(f[i], v[i]);
      vv += norm2(v[i]);
      ff += norm2(f[i]);
    }
    if (power > 0.0) {
      const double scale = ff > 0.0 ? alpha * std::sqrt(vv / ff) : 0.0;
      for (std::size_t i = 0; i < n; ++i)
        v[i] = v[i] * (1.0 - alpha) + f[i] * scale;
      if (++sinceNegative > 5) {
        dt = std::min(dt * 1.1, dtMax);
        alpha *= 0.99;
      }
    } else {
      sinceNegative = 0;
      dt *= 0.5;
      alpha = 0.1;
      std::fill(v.begin(), v.end(), Vec3{});
    }
    double maxMove2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      v[i] += f[i] * dt;
      Vec3 step = v[i] * dt;
      const double s2 = norm2(step);
      if (s2 > maxStep * maxStep)
        step = step * (maxStep / std::sqrt(s2));
      x[i] += step;
      project(x[i]);
      maxMove2 = std::max(maxMove2, norm2(per.delta(xAtBuild[i], x[i])));
    }
    if (maxMove2 > 0.25 * skin * skin)
      rebuild();
  }
  return out;
}

} // namespace

Packing randomPacking(const Box& box, std::array<bool, 3> periodic, double targetPorosity, double meanRadius,
                      double relativeRadiusSpread, std::uint64_t seed, const RandomPackingOptions& options,
                      RandomPackingReport* report) {
  const Stopwatch stopwatch(Stopwatch::Clocks::Wall);
  checkBox(box, "randomPacking");
  if (!(targetPorosity > 0.0 && targetPorosity < 1.0))
    throw std::invalid_argument("randomPacking: target porosity must be in (0, 1), got " +
                                std::to_string(targetPorosity));
  if (!(meanRadius > 0.0))
    throw std::invalid_argument("randomPacking: mean radius must be positive");
  if (!(relativeRadiusSpread >= 0.0 && relativeRadiusSpread < 0.9))
    throw std::invalid_argument("randomPacking: relative radius spread must be in [0, 0.9), got " +
                                std::to_string(relativeRadiusSpread));
  if (!(options.maxOverlapFraction > 0.0) || options.minGapFraction < 0.0)
    throw std::invalid_argument("randomPacking: overlap tolerance must be positive and the gap non-negative");
  const Vec3 len = box.size() / meanRadius;
  const double rmaxN = 1.0 + relativeRadiusSpread;
  for (int k = 0; k < 3; ++k) {
    if (periodic[k] && len[k] < 2.0 * (2.0 * rmaxN + 0.3))
      throw std::invalid_argument("randomPacking: the box along periodic axis " + std::to_string(k) +
                                  " must be longer than 4.6 times the largest radius");
    if (!periodic[k] && len[k] < 2.0 * rmaxN)
      throw std::invalid_argument("randomPacking: the box along wall axis " + std::to_string(k) +
                                  " is thinner than the largest sphere");
  }
  // <(1 + s u)^3> for u uniform in [-1, 1] is 1 + s^2.
  const double solidN = (1.0 - targetPorosity) * len.x * len.y * len.z;
  const double meanVolume =
      (4.0 / 3.0) * std::numbers::pi * (1.0 + relativeRadiusSpread * relativeRadiusSpread);
  const std::size_t count =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(solidN / meanVolume)));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> r(count);
  double volume = 0.0;
  for (double& ri : r) {
    ri = 1.0 + relativeRadiusSpread * (2.0 * unit(rng) - 1.0);
    volume += (4.0 / 3.0) * std::numbers::pi * ri * ri * ri;
  }
  const double scale = std::cbrt(solidN / volume);
  for (double& ri : r)
    ri *= scale;
  std::vector<Vec3> x(count);
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k) {
      const double lo = periodic[k] ? 0.0 : r[i];
      x[i][k] = lo + (len[k] - 2.0 * lo) * unit(rng);
    }
  const double inflate =
      0.5 * options.minGapFraction + 0.25 * options.maxOverlapFraction * (1.0 - relativeRadiusSpread);
  const Relaxation relax = relaxOverlaps(
      x, r, len, periodic, inflate, options.minGapFraction > 0.0 ? -1.0 : 0.5 * options.maxOverlapFraction,
      options.maxIterations);
  // A converged state leaves wall overlaps below the tolerance; put the centres exactly inside.
  for (std::size_t i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k)
      if (!periodic[k])
        x[i][k] = std::clamp(x[i][k], r[i], len[k] - r[i]);
  Packing p;
  p.box = box;
  p.periodic = periodic;
  p.centre.resize(count);
  p.radius.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    p.centre[i] = box.lo + x[i] * meanRadius;
    p.radius[i] = r[i] * meanRadius;
  }
  const double reached = maxOverlapFraction(p);
  RandomPackingReport rep;
  rep.spheres = count;
  rep.porosity = porosity(p);
  rep.maxOverlapFraction = reached;
  rep.iterations = relax.iterations;
  // Without a required gap the tolerance on the real radii decides; with one, only a fully relaxed
  // state (every inflated gap open) guarantees it.
  rep.converged = options.minGapFraction > 0.0 ? relax.converged : reached < options.maxOverlapFraction;
  rep.wallSeconds = stopwatch.wallSeconds();
  if (report)
    *report = rep;
  if (!rep.converged) {
    std::ostringstream msg;
    msg << "randomPacking: porosity " << targetPorosity << " with " << count << " spheres: ";
    if (options.minGapFraction > 0.0)
      msg << "a pair still " << (reached > 0.0 ? "overlaps by " : "apart by only ") << std::abs(reached)
          << " of the radius after " << relax.iterations << " iterations, short of the required gap of "
          << options.minGapFraction
          << " mean radii (the spheres inflated by half the gap are at or beyond jamming, walls count): "
             "lower the gap, raise the porosity or raise maxIterations";
    else
      msg << "max overlap " << reached << " of the radius after " << relax.iterations
          << " iterations exceeds " << options.maxOverlapFraction
          << " (the target is at or beyond jamming for this size spread): raise the porosity, widen the "
             "radius "
             "spread or raise maxIterations";
    throw std::runtime_error(msg.str());
  }
  return p;
}

Packing loosePacking(const Box& box, std::array<bool, 3> periodic, double meanRadius,
                     double relativeRadiusSpread, std::uint64_t seed, double solidFraction,
                     double minGapFraction, RandomPackingReport* report) {
  if (!(solidFraction > 0.0 && solidFraction <= 0.5))
    throw std::invalid_argument("loosePacking: solid fraction must be in (0, 0.5], got " +
                                std::to_string(solidFraction));
  RandomPackingOptions options;
  options.minGapFraction = minGapFraction;
  return randomPacking(box, periodic, 1.0 - solidFraction, meanRadius, relativeRadiusSpread, seed, options,
                       report);
}

} // namespace dem
