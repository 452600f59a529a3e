// MindlinTangential: the tangential contact law (sliding friction effect), an incremental Mindlin
// spring with Tsuji-type damping and a Coulomb limit. A pure function of the contact state and the
// spring carried over from the last step (the contact history, owned by dem::ContactKernel); shared
// by the pair and the wall kernel. Conventions: dem/contact/HertzNormal.hpp.
#pragma once

#include "dem/Vec3.hpp"
#include "dem/contact/HertzNormal.hpp"

#include <cmath>

namespace dem {

// Constants of the tangential law for one material pair.
struct MindlinTangentialParams {
  double shear8G = 0.0;           // 8 G*, Pa: S_t = shear8G * sqrt(R* delta)
  double tangentialDamping = 0.0; // 2 sqrt(5/6) |beta| sqrt(8 G*): gamma_t = this * sqrt(m* sqrt(R* delta))
  double slidingFriction = 0.0;   // mu_s
};

// effectiveShearModulus G*, 1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j; restitution e
// and sliding friction mu_s of the pair.
inline MindlinTangentialParams mindlinTangentialParams(double effectiveShearModulus, double restitution,
                                                       double slidingFriction) {
  const double beta = std::abs(restitutionBeta(restitution));
  MindlinTangentialParams p;
  p.shear8G = 8.0 * effectiveShearModulus;
  p.tangentialDamping = 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(8.0 * effectiveShearModulus);
  p.slidingFriction = slidingFriction;
  return p;
}

struct TangentialContact {
  Vec3 force;  // N, on particle i
  Vec3 spring; // m, the updated spring delta_t (store it as the contact history)
};

// Mindlin no-slip stiffness with an incremental spring [MEM, Mindlin & Deresiewicz 1953; Di Renzo &
// Di Maio 2004, Chem. Eng. Sci. 59:525], damping as in the normal law [Tsuji et al. 1992, LIGGGHTS]:
//   F_t = S_t delta_t + gamma_t v_t (on i, which is dragged along with j),  S_t = 8 G* sqrt(R* delta),
//   gamma_t = 2 sqrt(5/6) |beta| sqrt(S_t m*).
// The spring is first rotated into the current tangent plane (its normal component removed), then
// advanced by v_t dt. Coulomb: if |S_t delta_t| > mu_s |F_n| the spring is scaled to the limit and
// F_t = S_t delta_t with |F_t| = mu_s |F_n| (sliding, no tangential damping), as in LIGGGHTS.
// relativeVelocity: v_j - v_i at the contact point; normalSpeed its component along n.
// normalForce: |F_n| = max(0, hertzNormalForce) (van der Waals excluded: a tensile force carries no
// friction). Reads: the spring of the last step (zero for a new contact). Writes: the returned spring.
inline TangentialContact mindlinTangentialForce(const MindlinTangentialParams& p,
                                                const HertzContactScale& scale, const Vec3& normal,
                                                const Vec3& relativeVelocity, double normalSpeed, Vec3 spring,
                                                double timeStep, double normalForce) {
  const Vec3 vt = relativeVelocity - normal * normalSpeed;
  spring -= normal * dot(spring, normal); // keep it in the current tangent plane
  spring += vt * timeStep;
  const double kt = p.shear8G * scale.sqrtRadiusOverlap;
  Vec3 ft = spring * kt + vt * (p.tangentialDamping * scale.sqrtMassScale);
  const double fMax = p.slidingFriction * normalForce;
  const double fs2 = norm2(spring) * kt * kt;
  if (fs2 > fMax * fMax) {
    spring *= fMax / std::sqrt(fs2);
    ft = spring * kt;
  }
  return {ft, spring};
}

} // namespace dem
