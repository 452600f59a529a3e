// Brenner 1961 (Chem. Eng. Sci. 16:242), the exact Stokes resistance of a sphere moving normal to a
// plane (bipolar coordinates), and the near-contact asymptotes it tends to (Cox and Brenner 1967,
// Chem. Eng. Sci. 22:1753; Jeffrey and Onishi 1984, J. Fluid Mech. 139:261). Dimensionless:
// lambda = F / (6 pi mu a U), a the sphere radius, U its speed towards the plane, h the gap between
// the surface and the plane. See SOURCE.md for provenance and validity.
//
// Two equal spheres closing along their line of centres at +-U (gap 2 h between them) are, by
// symmetry, one sphere approaching a free (shear-free) plane at gap h: lambdaFreeSurface.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::brenner {

namespace detail {
inline void checkGap(double gapOverRadius, const char* what) {
  if (!(gapOverRadius > 0.0))
    throw std::invalid_argument(std::string("brenner::") + what + ": gap / radius must be > 0, got " +
                                std::to_string(gapOverRadius));
}
// Terms fall like exp(-(2n+1) alpha); 1e-14 relative or 20000 terms (h/a ~ 1e-6).
template <class Term_T> double series(double alpha, Term_T term) {
  double sum = 0.0;
  for (int n = 1; n < 20000; ++n) {
    const double t = term(n);
    sum += t;
    if (std::fabs(t) < 1e-14 * std::fabs(sum) && n * alpha > 20.0)
      break;
  }
  return 4.0 / 3.0 * std::sinh(alpha) * sum;
}
} // namespace detail

// A rigid no-slip plane (Brenner 1961, Eq. 2.19); cosh alpha = (a + h) / a.
inline double lambdaRigidWall(double gapOverRadius) {
  detail::checkGap(gapOverRadius, "lambdaRigidWall");
  const double alpha = std::acosh(1.0 + gapOverRadius);
  return detail::series(alpha, [alpha](int n) {
    const double k = 2.0 * n + 1.0;
    const double num = 2.0 * std::sinh(k * alpha) + k * std::sinh(2.0 * alpha);
    const double sh = std::sinh((n + 0.5) * alpha);
    const double den = 4.0 * sh * sh - k * k * std::sinh(alpha) * std::sinh(alpha);
    return n * (n + 1.0) / ((2.0 * n - 1.0) * (2.0 * n + 3.0)) * (num / den - 1.0);
  });
}

// A free plane surface (Brenner 1961, Eq. 3.13): two equal spheres closing at +-U, gap 2h.
inline double lambdaFreeSurface(double gapOverRadius) {
  detail::checkGap(gapOverRadius, "lambdaFreeSurface");
  const double alpha = std::acosh(1.0 + gapOverRadius);
  return detail::series(alpha, [alpha](int n) {
    const double k = 2.0 * n + 1.0;
    const double ch = std::cosh((n + 0.5) * alpha);
    const double num = 4.0 * ch * ch + k * k * std::sinh(alpha) * std::sinh(alpha);
    const double den = 2.0 * std::sinh(k * alpha) - k * std::sinh(2.0 * alpha);
    return n * (n + 1.0) / ((2.0 * n - 1.0) * (2.0 * n + 3.0)) * (num / den - 1.0);
  });
}

// Cox and Brenner 1967 near-wall asymptote: a/h + (1/5) ln(a/h) + 0.971 (h/a -> 0).
inline double coxBrennerWall(double gapOverRadius) {
  detail::checkGap(gapOverRadius, "coxBrennerWall");
  return 1.0 / gapOverRadius + 0.2 * std::log(1.0 / gapOverRadius) + 0.971;
}

// Leading squeeze term of two spheres a1, a2 at gap h closing at relative speed V, the force on
// either: 6 pi mu (a1 a2 / (a1 + a2))^2 V / h (Jeffrey and Onishi 1984, X^A; a sphere at a wall:
// a2 -> infinity). Returns F / (mu V) (m).
inline double squeezeForcePerMuV(double a1, double a2, double h) {
  const double as = a1 * a2 / (a1 + a2);
  return 6.0 * M_PI * as * as / h;
}

} // namespace reference::brenner
