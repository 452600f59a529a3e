// PoreGeometry.cpp: the geometric definitions listed in PoreGeometry.hpp.
#include "dempnm/PoreGeometry.hpp"

#include "dempnm/GeometryKernels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_set>

namespace dempnm {
namespace {

using dem::Vec3;
using kernels::HalfSpace;

constexpr double kPi = std::numbers::pi;

// Positions (relative to `origin`) and wall half-spaces of a list of sites.
template <std::size_t N>
int wallPlanes(const Tessellation& t, const std::array<int, N>& sites, const Vec3& origin,
               std::array<HalfSpace, 3>& planes) {
  int np = 0;
  for (int s : sites) {
    const Site& site = t.sites[s];
    if (site.face < 0 || np == 3)
      continue;
    planes[np++] = {t.facePoint[site.face] - origin, t.faceNormal[site.face], site.face};
  }
  return np;
}

Vec3 periodShift(const std::array<int, 3>& shift, const Vec3& size) {
  return {shift[0] * size.x, shift[1] * size.y, shift[2] * size.z};
}

} // namespace

NetworkGeometry computeGeometry(const Tessellation& t, const dem::Box& box, double meanRadius,
                                double minThroatLengthFactor, bool slipWalls, bool hydraulicRadius) {
  NetworkGeometry g;
  g.meanRadius = meanRadius;
  const Vec3 size = box.size();
  g.pores.resize(t.pores.size());
  std::vector<std::array<PoreCap, 3>> poreCaps(t.pores.size());
  int degenerate = 0, clampedPores = 0, clampedThroats = 0;
  const long nPores = static_cast<long>(t.pores.size());
#pragma omp parallel for schedule(static) reduction(+ : degenerate, clampedPores)
  for (long i = 0; i < nPores; ++i) {
    const Pore& pore = t.pores[i];
    PoreGeometry& pg = g.pores[i];
    int origin = 0;
    while (t.sites[pore.site[origin]].particle < 0)
      ++origin;
    const Vec3 o = t.sites[pore.site[origin]].position;
    std::array<Vec3, 4> x;
    for (int k = 0; k < 4; ++k)
      x[k] = t.sites[pore.site[k]].position - o;
    double rho2 = 0.0;
    if (!powerCentre(t, pore, pg.centre, rho2)) {
      ++degenerate;
      Vec3 c;
      int np = 0;
      for (int k = 0; k < 4; ++k)
        if (t.sites[pore.site[k]].particle >= 0) {
          c += x[k];
          ++np;
        }
      pg.centre = o + c / np;
    }
    std::array<HalfSpace, 3> planes;
    const int np = wallPlanes(t, pore.site, o, planes);
    const kernels::ClippedTet ct = kernels::clipTetrahedron(x, planes.data(), np);
    pg.volume = ct.volume;
    for (int m = 0; m < 3; ++m)
      poreCaps[i][m] = {static_cast<int>(i), m < np ? planes[m].id : -1, m < np ? ct.capArea[m] : 0.0};
    double solid = 0.0;
    for (int k = 0; k < 4; ++k) {
      const Site& s = t.sites[pore.site[k]];
      if (s.particle < 0)
        continue;
      const double omega =
          kernels::solidAngle(x[(k + 1) % 4] - x[k], x[(k + 2) % 4] - x[k], x[(k + 3) % 4] - x[k]);
      solid += s.radius * s.radius * s.radius * omega / 3.0;
      for (int l = k + 1; l < 4; ++l) {
        const Site& sl = t.sites[pore.site[l]];
        if (sl.particle < 0)
          continue;
        const double d = norm(x[l] - x[k]);
        if (d >= s.radius + sl.radius)
          continue;
        int m = -1, n = -1;
        for (int j = 0; j < 4; ++j)
          if (j != k && j != l)
            (m < 0 ? m : n) = j;
        solid -= kernels::lensVolume(s.radius, sl.radius, d) *
                 kernels::dihedralAngle(x[k], x[l], x[m], x[n]) / (2.0 * kPi);
      }
    }
    pg.voidVolume = pg.volume - solid;
    if (pg.voidVolume < 0.0) {
      pg.voidVolume = 0.0;
      ++clampedPores;
    }
  }
  for (const auto& caps : poreCaps)
    for (const PoreCap& c : caps)
      if (c.face >= 0 && c.area > 0.0)
        g.caps.push_back(c);

  const double minLength = minThroatLengthFactor * meanRadius;
  g.throats.resize(t.throats.size());
  const long nThroats = static_cast<long>(t.throats.size());
#pragma omp parallel for schedule(static) reduction(+ : clampedThroats)
  for (long i = 0; i < nThroats; ++i) {
    const Throat& th = t.throats[i];
    ThroatGeometry& tg = g.throats[i];
    const Pore& p0 = t.pores[th.pore[0]];
    int origin = 0;
    while (t.sites[th.site[origin]].particle < 0)
      ++origin;
    const Vec3 o = t.sites[th.site[origin]].position;
    std::array<Vec3, 3> x;
    std::array<const Site*, 3> s;
    for (int k = 0; k < 3; ++k) {
      s[k] = &t.sites[th.site[k]];
      x[k] = s[k]->position - o;
    }
    const Vec3 opposite = t.sites[p0.site[th.localFacet]].position - o;
    std::array<HalfSpace, 3> planes;
    const int np = wallPlanes(t, th.site, o, planes);
    kernels::Polygon poly = kernels::triangle(x[0], x[1], x[2]);
    for (int m = 0; m < np && poly.n > 0; ++m)
      poly = kernels::clipPolygon(poly, planes[m]);
    Vec3 va = kernels::vectorArea(poly);
    Vec3 nrm = cross(x[1] - x[0], x[2] - x[0]);
    if (dot(nrm, opposite - x[0]) > 0.0)
      nrm = -nrm;
    nrm = nrm / norm(nrm);
    tg.normal = nrm;
    tg.totalArea = std::abs(dot(va, nrm));

    // Solid cross-sections and wetted perimeter.
    std::array<double, 3> solidA{0.0, 0.0, 0.0}, perim{0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) {
      if (s[k]->particle < 0) {
        perim[k] = kernels::edgeLengthOnPlane(poly, s[k]->face);
        continue;
      }
      const double theta = kernels::angleBetween(x[(k + 1) % 3] - x[k], x[(k + 2) % 3] - x[k]);
      solidA[k] = 0.5 * s[k]->radius * s[k]->radius * theta;
      perim[k] = s[k]->radius * theta;
      tg.sectorAngle += 0.5 * theta;
    }
    for (int k = 0; k < 3; ++k)
      for (int l = k + 1; l < 3; ++l) {
        if (s[k]->particle < 0 || s[l]->particle < 0)
          continue;
        const double d = norm(x[l] - x[k]);
        if (d >= s[k]->radius + s[l]->radius)
          continue;
        const double lens = kernels::lensArea(s[k]->radius, s[l]->radius, d);
        solidA[k] -= 0.25 * lens;
        solidA[l] -= 0.25 * lens;
        perim[k] -= s[k]->radius * kernels::lensHalfAngle(s[k]->radius, s[l]->radius, d);
        perim[l] -= s[l]->radius * kernels::lensHalfAngle(s[l]->radius, s[k]->radius, d);
      }
    double solidSum = 0.0, perimSum = 0.0;
    for (int k = 0; k < 3; ++k) {
      solidA[k] = std::max(solidA[k], 0.0);
      perim[k] = std::max(perim[k], 0.0);
      solidSum += solidA[k];
      perimSum += perim[k];
    }
    tg.fluidArea = tg.totalArea - solidSum;
    if (s[0]->particle >= 0 && s[1]->particle >= 0 && s[2]->particle >= 0) {
      // Closed throat: the in-plane radical centre of the three discs lies inside all of them, so
      // their union covers the facet (the sector-lens formula above only holds for small overlaps).
      const Vec3 e1 = x[1] - x[0], e2 = x[2] - x[0];
      const std::array<Vec3, 3> rows{e1 * 2.0, e2 * 2.0, cross(e1, e2)};
      const double w0 = s[0]->radius * s[0]->radius;
      const std::array<double, 3> rhs{norm2(e1) - s[1]->radius * s[1]->radius + w0,
                                      norm2(e2) - s[2]->radius * s[2]->radius + w0, 0.0};
      Vec3 y;
      if (kernels::solve3(rows, rhs, y) && norm2(y) - w0 <= 0.0)
        tg.fluidArea = 0.0;
    }
    if (tg.fluidArea <= 0.0) {
      tg.fluidArea = 0.0;
      ++clampedThroats;
    }
    tg.wettedPerimeter = perimSum;
    for (int k = 0; k < 3; ++k) {
      tg.solidShare[k] = solidSum > 0.0 ? solidA[k] / solidSum : 0.0;
      tg.perimeterShare[k] = perimSum > 0.0 ? perim[k] / perimSum : 0.0;
    }

    // Length between the two power centres (pore[1] seen through the period shift).
    const Vec3 c0 = g.pores[th.pore[0]].centre - o;
    const Vec3 c1 = g.pores[th.pore[1]].centre + periodShift(th.shift, size) - o;
    tg.length = std::max(norm(c1 - c0), minLength);

    // Chareyre's hydraulic radius: the two pyramids (centre, facet).
    if (!hydraulicRadius)
      continue;
    double vVoid = 0.0, sSolid = 0.0;
    for (const Vec3& c : {c0, c1}) {
      const std::array<Vec3, 4> pyr{c, x[0], x[1], x[2]};
      const kernels::ClippedTet ct = kernels::clipTetrahedron(pyr, planes.data(), np);
      double v = ct.volume;
      for (int m = 0; m < np; ++m)
        if (!slipWalls || t.faceKind[planes[m].id] != FaceKind::Wall)
          sSolid += ct.capArea[m];
      for (int k = 0; k < 3; ++k) {
        if (s[k]->particle < 0)
          continue;
        const double omega = kernels::solidAngle(c - x[k], x[(k + 1) % 3] - x[k], x[(k + 2) % 3] - x[k]);
        const double r = s[k]->radius;
        v -= r * r * r * omega / 3.0;
        sSolid += r * r * omega;
      }
      vVoid += std::max(v, 0.0);
    }
    tg.pyramidVoid = vVoid;
    tg.pyramidSolid = sSolid;
    if (slipWalls && np > 0)
      tg.radiusFactor = np == 1 ? std::pow(2.0, -0.25) : std::pow(4.0, -0.25);
    tg.hydraulicRadius = sSolid > 0.0 ? tg.radiusFactor * vVoid / sSolid : 0.0;
  }
  g.degenerateCentres = degenerate;
  g.clampedPores = clampedPores;
  g.clampedThroats = clampedThroats;
  return g;
}

double solidVolume(const dem::Packing& packing, const Tessellation& t) {
  double v = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const double r = packing.radius[i];
    double vi = 4.0 / 3.0 * kPi * r * r * r;
    for (int a = 0; a < 3; ++a) {
      if (packing.periodic[a])
        continue;
      for (double gap :
           {packing.centre[i][a] - packing.box.lo[a], packing.box.hi[a] - packing.centre[i][a]}) {
        const double h = r - gap;
        if (h > 0.0)
          vi -= kPi * h * h * (3.0 * r - h) / 3.0;
      }
    }
    v += std::max(vi, 0.0);
  }
  // Overlapping pairs: each tessellation edge once, keyed by (particle a, particle b, shift b - a).
  std::unordered_set<std::uint64_t> seen;
  for (const Pore& pore : t.pores)
    for (int k = 0; k < 4; ++k)
      for (int l = k + 1; l < 4; ++l) {
        const Site& a = t.sites[pore.site[k]];
        const Site& b = t.sites[pore.site[l]];
        if (a.particle < 0 || b.particle < 0)
          continue;
        const double d = norm(b.position - a.position);
        if (d >= a.radius + b.radius)
          continue;
        const Site& lo = a.particle <= b.particle ? a : b;
        const Site& hi = a.particle <= b.particle ? b : a;
        std::uint64_t key =
            (static_cast<std::uint64_t>(lo.particle) << 40) ^ (static_cast<std::uint64_t>(hi.particle) << 16);
        for (int ax = 0; ax < 3; ++ax)
          key ^= static_cast<std::uint64_t>((hi.shift[ax] - lo.shift[ax] + 8) & 15) << (4 * ax);
        if (seen.insert(key).second)
          v -= kernels::lensVolume(a.radius, b.radius, d);
      }
  return v;
}

} // namespace dempnm
