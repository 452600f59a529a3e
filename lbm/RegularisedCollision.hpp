// RegularisedCollision: the recursive regularised collision of Malaspinas 2015 (arXiv:1505.06900,
// "Increasing stability and accuracy of the lattice Boltzmann scheme: recursivity and
// regularization"), for D3Q19, as a compile-time policy beside TrtCollision and BgkCollision
// (lbm/StreamCollide.hpp): an overload of collide() for RegularisedCollision<Real_T>, so the same
// sweep kernels (and any other kernel calling collide(f, coll, force) on 19 values of a scalar or a
// SIMD pack) run it.
//
// Per cell: rho and u (with half the Guo force), the non-equilibrium second moment
//   a2 = sum c c f - rho (u u + cs2 I) + (u F + F u) / 2     (Guo forcing correction)
// its recursive third-order continuation (Malaspinas 2015, Eq. for a3^(1))
//   a3_abc = u_a a2_bc + u_b a2_ac + u_c a2_ab,
// projected on the six third-order Hermite combinations D3Q19 supports (H_xxy +- H_yzz,
// H_xzz +- H_xyy, H_yyz +- H_xxz; Coreixas et al. 2017, Phys. Rev. E 96:033306), each by its own
// weighted norm N_k = sum_i w_i P_k(c_i)^2 (computed, not quoted), and the post-collision state is
//   f_i = f_eq_i + (1 - omega) w_i [H2_i : a2 / (2 cs2^2) + sum_k P_k,i m_k / N_k]
//         + (1 - omega / 2) F_i                              (Guo, Zheng and Shi 2002 term)
// with the second-order equilibrium of the other operators; with a force the first moment of
// f - f_eq, -F/2, is kept in the non-equilibrium part (w_i c_i . (-F/2) / cs2), so the momentum
// gains exactly F per step as with BGK. Only the hydrodynamic moments survive
// the collision, which removes the ghost modes that make BGK/TRT diverge at tau -> 1/2 (the issue's
// Re = 100 cell). nu = cs2 (tau - 1/2), as for BGK.
#pragma once

#include "lbm/StreamCollide.hpp"

#include <array>

namespace lbm {

template <class Real_T> struct RegularisedCollision {
  Real_T omega;
  static RegularisedCollision fromTau(double tau, double) { return {Real_T(1.0 / tau)}; }
};

namespace regularised {

using namespace d3q19;

// P_k(c) of the six supported third-order Hermite combinations, and 1 / N_k.
constexpr double thirdOrder(int k, int i) {
  const double x = cx[i], y = cy[i], z = cz[i];
  switch (k) {
  case 0:
    return y * (x * x + z * z - 2.0 * cs2);
  case 1:
    return y * (x * x - z * z);
  case 2:
    return x * (z * z + y * y - 2.0 * cs2);
  case 3:
    return x * (z * z - y * y);
  case 4:
    return z * (y * y + x * x - 2.0 * cs2);
  default:
    return z * (y * y - x * x);
  }
}
constexpr std::array<double, 6> inverseNorms() {
  std::array<double, 6> n{};
  for (int k = 0; k < 6; ++k) {
    double s = 0.0;
    for (int i = 0; i < Q; ++i)
      s += w[i] * thirdOrder(k, i) * thirdOrder(k, i);
    n[k] = 1.0 / s;
  }
  return n;
}
inline constexpr std::array<double, 6> invNorm = inverseNorms();

} // namespace regularised

template <class Real_T, class V, class Force_T>
inline void collide(V* f, const RegularisedCollision<Real_T>& coll, const Force_T& force) {
  using namespace d3q19;
  using S = Real_T;
  V rho = f[0], jx = f[0] * S(0), jy = jx, jz = jx;
  V pxx = jx, pyy = jx, pzz = jx, pxy = jx, pxz = jx, pyz = jx;
#pragma GCC unroll 18
  for (int i = 1; i < Q; ++i) {
    rho += f[i];
    if (cx[i] != 0)
      jx += S(cx[i]) * f[i];
    if (cy[i] != 0)
      jy += S(cy[i]) * f[i];
    if (cz[i] != 0)
      jz += S(cz[i]) * f[i];
    if (cx[i] != 0)
      pxx += f[i];
    if (cy[i] != 0)
      pyy += f[i];
    if (cz[i] != 0)
      pzz += f[i];
    if (cx[i] * cy[i] != 0)
      pxy += S(cx[i] * cy[i]) * f[i];
    if (cx[i] * cz[i] != 0)
      pxz += S(cx[i] * cz[i]) * f[i];
    if (cy[i] * cz[i] != 0)
      pyz += S(cy[i] * cz[i]) * f[i];
  }
  constexpr bool forced = !std::is_same_v<Force_T, NoForce>;
  if constexpr (forced) {
    jx += S(0.5) * force.gx;
    jy += S(0.5) * force.gy;
    jz += S(0.5) * force.gz;
  }
  const V inv = S(1) / rho;
  const V ux = jx * inv, uy = jy * inv, uz = jz * inv;
  // Non-equilibrium second moment (the equilibrium's is rho (u u + cs2 I) on D3Q19).
  V axx = pxx - rho * (ux * ux + S(cs2)), ayy = pyy - rho * (uy * uy + S(cs2)),
    azz = pzz - rho * (uz * uz + S(cs2));
  V axy = pxy - rho * ux * uy, axz = pxz - rho * ux * uz, ayz = pyz - rho * uy * uz;
  V ug = ux * S(0);
  if constexpr (forced) {
    axx += ux * force.gx;
    ayy += uy * force.gy;
    azz += uz * force.gz;
    axy += S(0.5) * (ux * force.gy + uy * force.gx);
    axz += S(0.5) * (ux * force.gz + uz * force.gx);
    ayz += S(0.5) * (uy * force.gz + uz * force.gy);
    ug = ux * force.gx + uy * force.gy + uz * force.gz;
  }
  // Recursive third order (Malaspinas 2015), as the six supported combinations m_k.
  const V xxy = S(2) * ux * axy + uy * axx, yzz = S(2) * uz * ayz + uy * azz;
  const V xzz = S(2) * uz * axz + ux * azz, xyy = S(2) * uy * axy + ux * ayy;
  const V yyz = S(2) * uy * ayz + uz * ayy, xxz = S(2) * ux * axz + uz * axx;
  const V m[6] = {xxy + yzz, xxy - yzz, xzz + xyy, xzz - xyy, yyz + xxz, yyz - xxz};
  const S keep = S(1) - coll.omega, forceShare = S(1) - S(0.5) * coll.omega;
  const V usq = S(1.5) * (ux * ux + uy * uy + uz * uz);
  const S h2 = S(1.0 / (2.0 * cs2 * cs2));
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    const S x = S(cx[i]), y = S(cy[i]), z = S(cz[i]);
    const V cu = x * ux + y * uy + z * uz;
    const V feq = S(w[i]) * rho * (S(1) + S(3) * cu + S(4.5) * cu * cu - usq);
    V neq = h2 * ((x * x - S(cs2)) * axx + (y * y - S(cs2)) * ayy + (z * z - S(cs2)) * azz +
                  S(2) * (x * y * axy + x * z * axz + y * z * ayz));
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k)
      if (regularised::thirdOrder(k, i) != 0.0)
        neq += S(regularised::thirdOrder(k, i) * regularised::invNorm[k]) * m[k];
    if constexpr (forced) { // first moment of f - f_eq: j - rho u = -F/2 (it must survive as in BGK)
      const S cg = x * force.gx + y * force.gy + z * force.gz;
      neq += S(-1.5) * cg;
    }
    V out = feq + keep * S(w[i]) * neq;
    if constexpr (forced) {
      const S cg = x * force.gx + y * force.gy + z * force.gz;
      out += forceShare * S(w[i]) * (S(3) * cg - S(3) * ug + S(9) * cg * cu);
    }
    f[i] = out;
  }
}

} // namespace lbm
