// RollingResistance: the rolling friction effect, a constant-torque ("CDT") rolling resistance.
// A pure function; the pair and the wall kernel of dem::ContactKernel call it alike.
// Conventions: dem/contact/HertzNormal.hpp.
#pragma once

#include "dem/Vec3.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

struct RollingResistanceParams {
  double rollingFriction = 0.0; // mu_r, dimensionless (torque = mu_r R* |F_n|)
};

// The torque per unit |w| that stops the relative rolling within one step:
// 1 / (dt (1/I_i + 1/I_j)) for a pair, 1 / (dt / I_i) against a wall (inverseInertiaSum = 1/I_i).
inline double rollingTorqueCap(double timeStep, double inverseInertiaSum) {
  return 1.0 / (timeStep * inverseInertiaSum);
}

// Constant-torque rolling resistance [MEM, Zhou et al. 1999, Physica A 269:536, with a
// dimensionless mu_r]: M_r,i = -mu_r R* |F_n| w_hat, where w is the relative rolling angular velocity
// w_i - w_j minus its component along n (twist is not rolling). Why relative and not w_i (Yang 2000,
// Zhu 2007 use w_i): the relative form is objective (a rigid rotation of a touching pair produces no
// torque) and M_r,j = -M_r,i conserves angular momentum; against a wall (w_j = 0) the two coincide.
// To stop the constant torque from reversing w within one step (chatter at rest) its magnitude is
// capped at |w| * torqueCap (rollingTorqueCap).
// Returns M: the torque on particle i is -M, on particle j +M. Reads: w_i - w_j, n, R*, |F_n| =
// max(0, hertzNormalForce), the inertia through torqueCap. Writes nothing.
inline Vec3 rollingResistanceTorque(const RollingResistanceParams& p, double effectiveRadius,
                                    double normalForce, Vec3 relativeAngularVelocity, const Vec3& normal,
                                    double torqueCap) {
  relativeAngularVelocity -= normal * dot(relativeAngularVelocity, normal);
  const double wMag = std::sqrt(norm2(relativeAngularVelocity));
  const double c =
      std::min(p.rollingFriction * effectiveRadius * normalForce / std::max(wMag, 1e-300), torqueCap);
  return relativeAngularVelocity * c;
}

} // namespace dem
