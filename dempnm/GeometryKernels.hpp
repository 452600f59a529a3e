// GeometryKernels: small pure functions of sphere-packing geometry used by the pore network.
// No state, no allocation except the clipped polygons; every function cites what it implements.
#pragma once

#include "dem/Vec3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace dempnm::kernels {

using dem::Vec3;

// Solid angle of the trihedral cone spanned by a, b, c at their common apex
// (Van Oosterom & Strackee 1983, IEEE Trans. Biomed. Eng. 30:125). Always in [0, 2 pi].
inline double solidAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = norm(a), lb = norm(b), lc = norm(c);
  const double num = std::abs(dot(a, cross(b, c)));
  const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return 2.0 * std::atan2(num, den);
}

// Angle between a and b, radians.
inline double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

// Volume of the lens common to two spheres r1, r2 at centre distance d (0 if apart, the smaller
// sphere if one contains the other).
inline double lensVolume(double r1, double r2, double d) {
  if (d >= r1 + r2)
    return 0.0;
  const double rmin = std::min(r1, r2);
  if (d <= std::abs(r1 - r2))
    return 4.0 / 3.0 * std::numbers::pi * rmin * rmin * rmin;
  const double h = r1 + r2 - d;
  return std::numbers::pi * h * h * (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) * (r1 - r2)) / (12.0 * d);
}

// Area common to two discs r1, r2 at centre distance d.
inline double lensArea(double r1, double r2, double d) {
  if (d >= r1 + r2)
    return 0.0;
  const double rmin = std::min(r1, r2);
  if (d <= std::abs(r1 - r2))
    return std::numbers::pi * rmin * rmin;
  const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0));
  return r1 * r1 * (a1 - std::sin(2.0 * a1) / 2.0) + r2 * r2 * (a2 - std::sin(2.0 * a2) / 2.0);
}

// Half-angle at centre 1 of the chord common to discs r1, r2 at distance d (0 if apart).
inline double lensHalfAngle(double r1, double r2, double d) {
  if (d >= r1 + r2 || d <= std::abs(r1 - r2))
    return 0.0;
  return std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
}

// Interior dihedral angle of a tetrahedron at edge (p, q); m, n the two other vertices.
inline double dihedralAngle(const Vec3& p, const Vec3& q, const Vec3& m, const Vec3& n) {
  const Vec3 e = q - p;
  const Vec3 u = (m - p) - e * (dot(m - p, e) / norm2(e));
  const Vec3 v = (n - p) - e * (dot(n - p, e) / norm2(e));
  return angleBetween(u, v);
}

// Solves the 3x3 system rows[i] . y = rhs[i] by Cramer's rule. Returns false if singular.
inline bool solve3(const std::array<Vec3, 3>& rows, const std::array<double, 3>& rhs, Vec3& y) {
  const Vec3 c12 = cross(rows[1], rows[2]);
  const double det = dot(rows[0], c12);
  const double scale = norm(rows[0]) * norm(rows[1]) * norm(rows[2]);
  if (!(std::abs(det) > 1e-14 * scale))
    return false;
  const Vec3 c20 = cross(rows[2], rows[0]);
  const Vec3 c01 = cross(rows[0], rows[1]);
  y = (c12 * rhs[0] + c20 * rhs[1] + c01 * rhs[2]) / det;
  return true;
}

// A half-space {x : normal . (x - point) >= 0} (normal pointing into the kept side).
struct HalfSpace {
  Vec3 point;
  Vec3 normal;
  int id = -1;
};

// Polygon vertex; `plane` is the HalfSpace::id of the plane it was created on, or -1.
struct PolyVertex {
  Vec3 x;
  int plane = -1;
};
// Convex polygon with fixed capacity: a triangle clipped by at most 3 planes has at most 6 vertices.
struct Polygon {
  std::array<PolyVertex, 8> v;
  int n = 0;
  void push(const PolyVertex& p) { v[n++] = p; }
};

inline Polygon triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  Polygon p;
  p.push({a, -1});
  p.push({b, -1});
  p.push({c, -1});
  return p;
}

// Sutherland-Hodgman clip of a convex polygon by one half-space.
inline Polygon clipPolygon(const Polygon& poly, const HalfSpace& h) {
  Polygon out;
  for (int i = 0; i < poly.n; ++i) {
    const PolyVertex& a = poly.v[i];
    const PolyVertex& b = poly.v[(i + 1) % poly.n];
    const double da = dot(h.normal, a.x - h.point);
    const double db = dot(h.normal, b.x - h.point);
    if (da >= 0.0 && out.n < 8)
      out.push(a);
    if ((da >= 0.0) != (db >= 0.0) && out.n < 8) {
      const double t = da / (da - db);
      out.push({a.x + (b.x - a.x) * t, h.id});
    }
  }
  return out;
}

// Vector area (area times unit normal, right-hand rule on the vertex order).
inline Vec3 vectorArea(const Polygon& poly) {
  Vec3 s;
  for (int i = 1; i + 1 < poly.n; ++i)
    s += cross(poly.v[i].x - poly.v[0].x, poly.v[i + 1].x - poly.v[0].x);
  return s * 0.5;
}

// Length of the polygon's edges that lie on clipping plane `id`.
inline double edgeLengthOnPlane(const Polygon& poly, int id) {
  double len = 0.0;
  for (int i = 0; i < poly.n; ++i) {
    const PolyVertex& a = poly.v[i];
    const PolyVertex& b = poly.v[(i + 1) % poly.n];
    if (a.plane == id && b.plane == id)
      len += norm(b.x - a.x);
  }
  return len;
}

// A tetrahedron clipped by up to 3 axis-aligned half-spaces of distinct axes (the box walls of its
// wall vertices). Coordinates relative to any origin near the box. Face k is opposite vertex k,
// oriented outward. Cap m is the part of plane m bounding the clipped body; its area follows from
// the closure of the surface (sum of outward vector areas = 0) because the plane normals are
// orthogonal: a_m = (sum_k S_k) . n_m.
struct ClippedTet {
  std::array<Polygon, 4> face;
  std::array<Vec3, 4> faceArea; // outward vector areas
  std::array<double, 3> capArea{0.0, 0.0, 0.0};
  double volume = 0.0;
};

inline ClippedTet clipTetrahedron(const std::array<Vec3, 4>& x, const HalfSpace* planes, int nPlanes) {
  ClippedTet out;
  Vec3 total;
  for (int k = 0; k < 4; ++k) {
    const Vec3& a = x[(k + 1) % 4];
    Vec3 b = x[(k + 2) % 4];
    Vec3 c = x[(k + 3) % 4];
    if (dot(cross(b - a, c - a), x[k] - a) > 0.0)
      std::swap(b, c);
    Polygon p = triangle(a, b, c);
    for (int m = 0; m < nPlanes && p.n > 0; ++m)
      p = clipPolygon(p, planes[m]);
    out.face[k] = p;
    out.faceArea[k] = vectorArea(p);
    total += out.faceArea[k];
    if (p.n > 0)
      out.volume += dot(out.faceArea[k], p.v[0].x);
  }
  for (int m = 0; m < nPlanes; ++m) {
    out.capArea[m] = std::max(0.0, dot(total, planes[m].normal));
    out.volume -= out.capArea[m] * dot(planes[m].normal, planes[m].point);
  }
  out.volume = std::abs(out.volume) / 3.0;
  return out;
}

} // namespace dempnm::kernels
