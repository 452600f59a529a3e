// Hertz normal contact between elastic spheres: effective properties, the elastic contact duration,
// and the restitution <-> damping relations of the nonlinear (Hertz) dashpot. See SOURCE.md.
//
// Contact law: F = -k delta^(3/2) - eta(delta) d(delta)/dt with k = (4/3) E* sqrt(R*), and the
// dashpot eta(delta) = -2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 E* sqrt(R* delta) (Tsuji-type form),
// or equivalently the Yu-group form eta = c_n sqrt(6 m* E* sqrt(R* delta)) with c_n = -(sqrt(10)/3) beta
// [DERIVED: equating the two prefactors]. Both make the restitution independent of impact velocity.
// simulateCollision() integrates the single contact (RK4), the reference the closed forms are
// checked against in tests/reference.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace reference::hertz {

inline double effectiveRadius(double ri, double rj) {
  return ri * rj / (ri + rj);
}
inline double effectiveMass(double mi, double mj) {
  return mi * mj / (mi + mj);
}
// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j.
inline double effectiveModulus(double ei, double nui, double ej, double nuj) {
  return 1.0 / ((1.0 - nui * nui) / ei + (1.0 - nuj * nuj) / ej);
}
inline double stiffness(double eStar, double rStar) {
  return 4.0 / 3.0 * eStar * std::sqrt(rStar);
}

// Elastic Hertz contact duration for normal impact speed v (m/s):
// t_c = 2 I delta_max / v, delta_max = (5 m* v^2 / (4 k))^(2/5), I = int_0^1 (1 - x^(5/2))^(-1/2) dx
// = sqrt(pi) Gamma(7/5) / Gamma(9/10) [DERIVED]; equals 2.868 (m*^2 / (R* E*^2 v))^(1/5).
inline double contactDuration(double mStar, double rStar, double eStar, double v) {
  if (!(mStar > 0.0 && rStar > 0.0 && eStar > 0.0 && v > 0.0))
    throw std::invalid_argument("hertz::contactDuration: all arguments must be > 0");
  const double k = stiffness(eStar, rStar);
  const double deltaMax = std::pow(5.0 * mStar * v * v / (4.0 * k), 0.4);
  const double integral = std::sqrt(M_PI) * std::tgamma(1.4) / std::tgamma(0.9);
  return 2.0 * integral * deltaMax / v;
}

inline double maxOverlap(double mStar, double rStar, double eStar, double v) {
  return std::pow(5.0 * mStar * v * v / (4.0 * stiffness(eStar, rStar)), 0.4);
}

// beta(e) = ln e / sqrt(ln^2 e + pi^2), in (-1, 0] for e in (0, 1].
inline double betaFromRestitution(double e) {
  if (!(e > 0.0 && e <= 1.0))
    throw std::invalid_argument("hertz::betaFromRestitution: e = " + std::to_string(e) + " outside (0, 1]");
  const double l = std::log(e);
  return l / std::sqrt(l * l + M_PI * M_PI);
}

// Inverse: e = exp(beta pi / sqrt(1 - beta^2)).
inline double restitutionFromBeta(double beta) {
  if (!(beta > -1.0 && beta <= 0.0))
    throw std::invalid_argument("hertz::restitutionFromBeta: beta = " + std::to_string(beta) +
                                " outside (-1, 0]");
  return std::exp(beta * M_PI / std::sqrt(1.0 - beta * beta));
}

// Yu-group dimensionless damping constant c_n for restitution e (F_dn = -c_n (6 m* E* sqrt(R* delta))^(1/2)
// v_n).
inline double yuDampingFromRestitution(double e) {
  return -std::sqrt(10.0) / 3.0 * betaFromRestitution(e);
}
inline double restitutionFromYuDamping(double cn) {
  return restitutionFromBeta(-3.0 * cn / std::sqrt(10.0));
}

struct CollisionResult {
  double restitution; // -v_out / v_in
  double duration;    // s, from first touch to separation
  double maxOverlap;  // m
};

// Integrates m* x'' = -k x^(3/2) - eta0 x^(1/4) x' from x = 0, x' = v until x returns to 0, with
// eta0 = -2 sqrt(5/6) beta sqrt(2 E* sqrt(R*) m*). `steps` per elastic contact duration (RK4).
inline CollisionResult simulateCollision(double mStar, double rStar, double eStar, double beta, double v,
                                         int steps = 20000) {
  const double k = stiffness(eStar, rStar);
  const double eta0 = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(2.0 * eStar * std::sqrt(rStar) * mStar);
  const double dt = contactDuration(mStar, rStar, eStar, v) / steps;
  auto acc = [&](double x, double xd) {
    const double xp = x > 0.0 ? x : 0.0;
    return (-k * xp * std::sqrt(xp) - eta0 * std::sqrt(std::sqrt(xp)) * xd) / mStar;
  };
  double x = 0.0, xd = v, t = 0.0, xMax = 0.0;
  for (long n = 0; n < 100L * steps; ++n) {
    const double k1x = xd, k1v = acc(x, xd);
    const double k2x = xd + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, xd + 0.5 * dt * k1v);
    const double k3x = xd + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, xd + 0.5 * dt * k2v);
    const double k4x = xd + dt * k3v, k4v = acc(x + dt * k3x, xd + dt * k3v);
    const double xNew = x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double xdNew = xd + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (xNew <= 0.0 && n > 0) {
      const double f = x / (x - xNew); // linear interpolation of the separation instant
      return {-(xd + f * (xdNew - xd)) / v, t + f * dt, xMax};
    }
    x = xNew;
    xd = xdNew;
    t += dt;
    xMax = std::max(xMax, x);
  }
  throw std::runtime_error("hertz::simulateCollision: contact did not end within 100 contact durations");
}

} // namespace reference::hertz
