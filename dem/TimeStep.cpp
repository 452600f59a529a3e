// TimeStep: Rayleigh step and Hertz contact time (formulas and sources in TimeStep.hpp).
#include "dem/TimeStep.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace dem {

double rayleighTimeStep(const Material& material, double radius) {
  if (!(radius > 0.0) || !(material.density > 0.0) || !(material.youngModulus > 0.0))
    throw std::invalid_argument(
        "rayleighTimeStep: radius, density and Young's modulus must be positive (material '" + material.name +
        "')");
  const double nu = material.poissonRatio;
  const double shearModulus = material.youngModulus / (2.0 * (1.0 + nu));
  return std::numbers::pi * radius * std::sqrt(material.density / shearModulus) / (0.1631 * nu + 0.8766);
}

double sceneRayleighTimeStep(const Scene& scene) {
  if (scene.particles.empty())
    throw std::invalid_argument("sceneRayleighTimeStep: the scene has no particles");
  double dt = std::numeric_limits<double>::infinity();
  for (const ParticleInit& p : scene.particles) {
    if (p.material < 0 || p.material >= static_cast<int>(scene.materials.size()))
      throw std::invalid_argument("sceneRayleighTimeStep: particle material index out of range");
    dt = std::min(dt, rayleighTimeStep(scene.materials[static_cast<std::size_t>(p.material)], p.radius));
  }
  return dt;
}

double hertzContactTime(double effectiveMass, double effectiveRadius, double effectiveModulus,
                        double impactSpeed) {
  // t_c = 2 * integral_0^dmax d(delta)/v(delta), energy (1/2) m v0^2 = (2/5) K dmax^{5/2},
  // K = (4/3) E* sqrt(R*): t_c = 2 (dmax / v0) * integral_0^1 dx / sqrt(1 - x^{5/2})
  //                             = 2.943275 dmax / v0, with the integral = (2/5) B(2/5, 1/2) = 1.47163759216,
  //                             dmax = (15 m v0^2 / (16 E* sqrt(R*)))^{2/5}.
  // This equals Johnson's 2.8683 (m*^2 / (R* E*^2 v0))^{1/5}.
  const double dmax = std::pow(15.0 * effectiveMass * impactSpeed * impactSpeed /
                                   (16.0 * effectiveModulus * std::sqrt(effectiveRadius)),
                               0.4);
  return 2.0 * 1.4716375921623523 * dmax / impactSpeed;
}

} // namespace dem
