// MaterialPair: the constants of the contact laws (dem/contact/*.hpp) for one pair of materials,
// built once per pair when dem::ContactKernel is constructed (a table over material pairs and one
// over wall-material pairs), so the kernels read them instead of recomputing moduli per contact.
#pragma once

#include "dem/Scene.hpp"
#include "dem/contact/HertzNormal.hpp"
#include "dem/contact/MindlinTangential.hpp"
#include "dem/contact/RollingResistance.hpp"

namespace dem {

struct MaterialPair {
  HertzNormalParams normal;
  MindlinTangentialParams tangential;
  RollingResistanceParams rolling;
};

// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j;  1/G* = 2(2 - nu_i)(1 + nu_i)/E_i + 2(2 - nu_j)(1 + nu_j)/E_j.
// Restitution and friction of unlike materials: the arithmetic mean (the Scene gives one value per
// material; LIGGGHTS asks for a pair matrix instead). Identical materials are unaffected.
inline MaterialPair makeMaterialPair(const Material& a, const Material& b) {
  const double invE = (1.0 - a.poissonRatio * a.poissonRatio) / a.youngModulus +
                      (1.0 - b.poissonRatio * b.poissonRatio) / b.youngModulus;
  const double invG = 2.0 * (2.0 - a.poissonRatio) * (1.0 + a.poissonRatio) / a.youngModulus +
                      2.0 * (2.0 - b.poissonRatio) * (1.0 + b.poissonRatio) / b.youngModulus;
  const double eStar = 1.0 / invE, gStar = 1.0 / invG;
  const double restitution = 0.5 * (a.restitution + b.restitution);
  MaterialPair p;
  p.normal = hertzNormalParams(eStar, restitution);
  p.tangential = mindlinTangentialParams(gStar, restitution, 0.5 * (a.slidingFriction + b.slidingFriction));
  p.rolling.rollingFriction = 0.5 * (a.rollingFriction + b.rollingFriction);
  return p;
}

} // namespace dem
