// Mapping: see Mapping.hpp.
#include "lbm/Mapping.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lbm {

using d3q19::cx;
using d3q19::cy;
using d3q19::cz;
using d3q19::Q;

Geometry::Geometry(const GridShape& shape, std::array<bool, 3> periodic)
    : shape_(shape), periodic_(periodic), owner_(shape.cells, Fluid), staticOwner_(shape.cells, Fluid) {
  if (shape.cells >= Link::noSecond)
    throw std::invalid_argument("lbm: lattice too large (" + std::to_string(shape.cells) +
                                " cells); reduce --resolution or the box");
  for (int z = 0; z < shape.nz; ++z)
    for (int y = 0; y < shape.ny; ++y)
      for (int x = shape.nx; x < shape.sx; ++x) // row padding is never fluid
        owner_[shape.index(x, y, z)] = staticOwner_[shape.index(x, y, z)] = Wall;
}

void Geometry::setStatic(int x, int y, int z, std::int32_t code) {
  const std::size_t c = shape_.index(x, y, z);
  owner_[c] = staticOwner_[c] = code;
}

bool Geometry::neighbour(int x, int y, int z, int i, std::uint32_t& cell) const {
  int p[3] = {x + cx[i], y + cy[i], z + cz[i]};
  const int n[3] = {shape_.nx, shape_.ny, shape_.nz};
  for (int a = 0; a < 3; ++a) {
    if (p[a] < 0 || p[a] >= n[a]) {
      if (!periodic_[a])
        return false;
      p[a] = (p[a] + n[a]) % n[a];
    }
  }
  cell = static_cast<std::uint32_t>(shape_.index(p[0], p[1], p[2]));
  return true;
}

void Geometry::buildWallLinks() {
  wallLinks_.clear();
  for (int z = 0; z < shape_.nz; ++z)
    for (int y = 0; y < shape_.ny; ++y)
      for (int x = 0; x < shape_.nx; ++x) {
        const std::size_t c = shape_.index(x, y, z);
        if (staticOwner_[c] != Fluid)
          continue;
        for (int i = 1; i < Q; ++i) {
          std::uint32_t s;
          if (neighbour(x, y, z, i, s) && staticOwner_[s] == Wall) {
            Link l;
            l.fluid = static_cast<std::uint32_t>(c);
            l.solid = s;
            l.dir = static_cast<std::uint8_t>(i);
            l.owner = Wall;
            l.q = 0.5f;
            wallLinks_.push_back(l);
          }
        }
      }
}

std::size_t Geometry::fluidCellCount() const {
  std::size_t n = 0;
  for (std::int32_t o : owner_)
    n += (o == Fluid);
  return n;
}

namespace {

// Smallest q in [0, 1] with |p + q c| = r, for p outside (or on) and p + c inside the sphere.
double crossingFraction(const dem::Vec3& p, const dem::Vec3& c, double r) {
  const double a = dem::dot(c, c);
  const double b = 2.0 * dem::dot(p, c);
  const double k = dem::dot(p, p) - r * r;
  const double disc = std::max(0.0, b * b - 4.0 * a * k);
  const double q = (-b - std::sqrt(disc)) / (2.0 * a);
  return std::clamp(q, 1e-6, 1.0);
}

} // namespace

void Geometry::mapParticles(std::span<const LatticeSphere> spheres, BoundaryLaw law) {
  const int n[3] = {shape_.nx, shape_.ny, shape_.nz};
  // Release the previous particle cells, remembering who held them.
  std::vector<std::uint32_t> oldCells;
  oldCells.swap(particleCells_);
  std::vector<std::int32_t> oldOwner(oldCells.size());
  for (std::size_t k = 0; k < oldCells.size(); ++k) {
    oldOwner[k] = owner_[oldCells[k]];
    owner_[oldCells[k]] = Fluid;
  }
  particleArms_.clear();
  covered_.clear();
  uncovered_.clear();

  for (std::size_t p = 0; p < spheres.size(); ++p) {
    const LatticeSphere& s = spheres[p];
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
          int w[3] = {ux, uy, uz};
          bool inside = true;
          for (int a = 0; a < 3; ++a) {
            if (w[a] < 0 || w[a] >= n[a]) {
              if (!periodic_[a]) {
                inside = false;
                break;
              }
              w[a] = ((w[a] % n[a]) + n[a]) % n[a];
            }
          }
          if (!inside)
            continue;
          const std::size_t c = shape_.index(w[0], w[1], w[2]);
          if (owner_[c] != Fluid)
            continue; // static cell, or already covered by another sphere
          owner_[c] = static_cast<std::int32_t>(p);
          particleCells_.push_back(static_cast<std::uint32_t>(c));
          particleArms_.push_back(arm);
        }
  }

  // Covered and uncovered cells. A cell in both lists (held before and after) is neither.
  {
    // Mark old cells in a temporary sorted list; particle counts are small compared to the
    // lattice, so a sort is cheaper than a lattice-sized marker array.
    std::vector<std::uint32_t> sortedOld = oldCells;
    std::sort(sortedOld.begin(), sortedOld.end());
    for (std::size_t k = 0; k < particleCells_.size(); ++k)
      if (!std::binary_search(sortedOld.begin(), sortedOld.end(), particleCells_[k]))
        covered_.push_back({particleCells_[k], owner_[particleCells_[k]], particleArms_[k]});
    for (std::size_t k = 0; k < oldCells.size(); ++k) {
      const std::uint32_t c = oldCells[k];
      if (owner_[c] != Fluid)
        continue;
      const std::int32_t p = oldOwner[k];
      dem::Vec3 arm;
      if (p >= 0 && static_cast<std::size_t>(p) < spheres.size()) {
        const int x = static_cast<int>(c % shape_.sx);
        const int y = static_cast<int>((c / shape_.sx) % shape_.ny);
        const int z = static_cast<int>(c / (static_cast<std::size_t>(shape_.sx) * shape_.ny));
        const int v[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          double d = v[a] - spheres[p].centre[a];
          if (periodic_[a])
            d -= n[a] * std::round(d / n[a]);
          arm[a] = d;
        }
      }
      uncovered_.push_back({c, p, arm});
    }
  }

  // Particle links, from the solid side: x_f = x_s - c_i.
  particleLinks_.clear();
  for (std::size_t k = 0; k < particleCells_.size(); ++k) {
    const std::uint32_t sc = particleCells_[k];
    const int x = static_cast<int>(sc % shape_.sx);
    const int y = static_cast<int>((sc / shape_.sx) % shape_.ny);
    const int z = static_cast<int>(sc / (static_cast<std::size_t>(shape_.sx) * shape_.ny));
    const std::int32_t p = owner_[sc];
    const double r = spheres[p].radius;
    for (int i = 1; i < Q; ++i) {
      const int o = d3q19::opposite(i);
      std::uint32_t f;
      if (!neighbour(x, y, z, o, f) || owner_[f] != Fluid)
        continue;
      const dem::Vec3 c{double(cx[i]), double(cy[i]), double(cz[i])};
      const dem::Vec3 pf = particleArms_[k] - c; // fluid node relative to the centre
      Link l;
      l.fluid = f;
      l.solid = sc;
      l.dir = static_cast<std::uint8_t>(i);
      l.owner = p;
      if (law == BoundaryLaw::Ladd) {
        l.q = 0.5f;
      } else {
        l.q = static_cast<float>(crossingFraction(pf, c, r));
        if (l.q < 0.5f) {
          const int fx = static_cast<int>(f % shape_.sx);
          const int fy = static_cast<int>((f / shape_.sx) % shape_.ny);
          const int fz = static_cast<int>(f / (static_cast<std::size_t>(shape_.sx) * shape_.ny));
          std::uint32_t s2;
          if (neighbour(fx, fy, fz, o, s2) && (owner_[s2] == Fluid || owner_[s2] == Open))
            l.second = s2;
        }
      }
      l.arm = pf + double(l.q) * c;
      particleLinks_.push_back(l);
    }
  }
}

} // namespace lbm
