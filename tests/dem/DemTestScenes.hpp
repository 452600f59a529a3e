// Small scene builders shared by the DEM unit tests (plain dem::Scene values, SI).
#pragma once

#include "dem/Scene.hpp"

namespace demtest {

// Glass-like beads of issue 2's reference bed (E = 1e7 Pa, nu = 0.3, 2500 kg/m^3).
inline dem::Material bead(double restitution = 0.5, double mu_s = 0.5, double mu_r = 0.1) {
  dem::Material m;
  m.name = "bead";
  m.density = 2500.0;
  m.youngModulus = 1e7;
  m.poissonRatio = 0.3;
  m.restitution = restitution;
  m.slidingFriction = mu_s;
  m.rollingFriction = mu_r;
  return m;
}

// A scene with one material, a box [-h, h]^3, no periodicity, Hertz-Mindlin contact only.
inline dem::Scene contactScene(const dem::Material& m, double halfBox = 0.02) {
  dem::Scene s;
  s.domain.box = {{-halfBox, -halfBox, -halfBox}, {halfBox, halfBox, halfBox}};
  s.materials.push_back(m);
  s.effects.hertzMindlin = dem::HertzMindlinEffect{};
  s.run.rayleighFraction = 0.05;
  return s;
}

inline dem::ParticleInit sphere(dem::Vec3 x, double r, dem::Vec3 v = {}, dem::Vec3 w = {}) {
  dem::ParticleInit p;
  p.position = x;
  p.radius = r;
  p.velocity = v;
  p.angularVelocity = w;
  return p;
}

inline dem::PlaneWall floorWall(double z = 0.0) {
  dem::PlaneWall w;
  w.name = "floor";
  w.point = {0.0, 0.0, z};
  w.normal = {0.0, 0.0, 1.0};
  return w;
}

// E* = E / (2 (1 - nu^2)) for identical materials (physics.md §1); against a rigid-in-E wall of
// the same material the same formula holds.
inline double effectiveModulus(const dem::Material& m) {
  return m.youngModulus / (2.0 * (1.0 - m.poissonRatio * m.poissonRatio));
}

} // namespace demtest
