// ParticleStore: filling from the scene, the cell-order permutation and the optional fields
// (design in ParticleStore.hpp).
#include "dem/ParticleStore.hpp"

#include <numbers>
#include <type_traits>

namespace dem {

ParticleStore::ParticleStore(const Scene& scene) {
  const std::size_t n = scene.particles.size();
  position.resize(n);
  velocity.resize(n);
  angularVelocity.resize(n);
  force.assign(n, Vec3{});
  torque.assign(n, Vec3{});
  radius.resize(n);
  inverseMass.resize(n);
  inverseInertia.resize(n);
  mass.resize(n);
  inertia.resize(n);
  material.resize(n);
  sceneIndex.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleInit& p = scene.particles[i];
    const Material& m = scene.materials[static_cast<std::size_t>(p.material)];
    position[i] = p.position;
    radius[i] = p.radius;
    mass[i] = m.density * 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
    inertia[i] = 0.4 * mass[i] * p.radius * p.radius;
    inverseMass[i] = p.fixed ? 0.0 : 1.0 / mass[i];
    inverseInertia[i] = p.fixed ? 0.0 : 1.0 / inertia[i];
    velocity[i] = p.fixed ? Vec3{} : p.velocity;
    angularVelocity[i] = p.fixed ? Vec3{} : p.angularVelocity;
    material[i] = p.material;
    sceneIndex[i] = static_cast<std::uint32_t>(i);
  }
}

void ParticleStore::reorder(std::span<const int> order) {
  const std::size_t n = size();
  const auto permute = [&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    auto& tmp = std::get<std::vector<T>>(permuteScratch_);
    tmp.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      tmp[i] = a[static_cast<std::size_t>(order[i])];
    a.swap(tmp);
  };
  permute(position);
  permute(velocity);
  permute(angularVelocity);
  permute(force);
  permute(torque);
  permute(radius);
  permute(inverseMass);
  permute(inverseInertia);
  permute(mass);
  permute(inertia);
  permute(material);
  permute(sceneIndex);
  if (!wallSpring.empty()) {
    const std::size_t nw = wallSpringCount;
    auto& tmp = std::get<std::vector<Vec3>>(permuteScratch_);
    tmp = wallSpring;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < nw; ++k)
        wallSpring[i * nw + k] = tmp[static_cast<std::size_t>(order[i]) * nw + k];
  }
}

void ParticleStore::enableExternalLoads() {
  if (hasExternalLoads())
    return;
  externalForce.assign(size(), Vec3{});
  externalTorque.assign(size(), Vec3{});
}

void ParticleStore::enableWallSprings(std::size_t wallCount) {
  wallSpringCount = wallCount;
  wallSpring.assign(size() * wallCount, Vec3{});
}

double ParticleStore::kineticEnergy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < size(); ++i)
    if (inverseMass[i] > 0.0)
      e += 0.5 * mass[i] * norm2(velocity[i]) + 0.5 * inertia[i] * norm2(angularVelocity[i]);
  return e;
}

} // namespace dem
