// Scene: the validated, plain-SI description of one DEM case, as the harness's scene reader
// produces it from TOML and as dem::Simulation consumes it. No parsing or file I/O here.
//
// "Only the effects a scene calls for": every optional physics block is a std::optional; an
// effect absent from the scene is std::nullopt and the Simulation never constructs it. The table
// of effects (names, docs, parameters) is dem/Effects.hpp; the fluid model, the settling stage and
// the output settings of a scene file are the harness's (harness/SceneReader.hpp).
#pragma once

#include "dem/Packing.hpp"
#include "dem/Vec3.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace dem {

struct Material {
  std::string name;
  double density = 0.0;         // kg/m^3
  double youngModulus = 0.0;    // Pa
  double poissonRatio = 0.0;    // (0, 0.5)
  double restitution = 0.0;     // normal coefficient of restitution, (0, 1]
  double slidingFriction = 0.0; // mu_s, used only if the sliding_friction effect is active
  double rollingFriction = 0.0; // mu_r, dimensionless (torque = mu_r R* |F_n|), rolling_friction only
};

struct Domain {
  Box box;
  std::array<bool, 3> periodic{false, false, false};
};

// Infinite plane wall: fluid and particles on the side the normal points to.
struct PlaneWall {
  std::string name;
  Vec3 point;
  Vec3 normal;      // unit
  int material = 0; // index into Scene::materials
};

struct ParticleInit {
  Vec3 position;
  double radius = 0.0;
  int material = 0;
  Vec3 velocity;
  Vec3 angularVelocity;
  bool fixed = false; // fixed particles feel forces but do not move (fixed beds)
};

// Effects (design.md: each listed effect is built, nothing else).
struct GravityEffect {
  Vec3 acceleration{0.0, 0.0, -9.81}; // m/s^2
};
struct HertzMindlinEffect {};    // normal Hertz + damping from the material's restitution
struct SlidingFrictionEffect {}; // Mindlin tangential spring with Coulomb limit, mu_s per material
struct RollingFrictionEffect {}; // constant-torque rolling resistance, mu_r per material
struct VanDerWaalsEffect {
  double hamaker = 0.0;         // J
  double minSeparation = 4e-10; // h_min, m
  double cutoff = 1e-6;         // h beyond which the force is zero, m
};

struct Effects {
  std::optional<GravityEffect> gravity;
  std::optional<HertzMindlinEffect> hertzMindlin;
  std::optional<SlidingFrictionEffect> slidingFriction;
  std::optional<RollingFrictionEffect> rollingFriction;
  std::optional<VanDerWaalsEffect> vanDerWaals;
  // Names of the active effects, in the order of the effect table (dem/Effects.hpp).
  std::vector<std::string> names() const;
};

struct RunControl {
  double duration = 0.0; // s of simulated time
  // Exactly one of the two is set by the reader: the fraction of the Rayleigh step, or dt in s.
  std::optional<double> rayleighFraction;
  std::optional<double> timeStep;
  double outputInterval = 0.0; // s between samples (0: only the final state)
};

struct Scene {
  std::string sourcePath; // the TOML file, for messages and provenance
  std::string sourceText; // the TOML text, stored in result.h5
  Domain domain;
  std::vector<Material> materials;
  std::vector<ParticleInit> particles;
  std::vector<PlaneWall> walls;
  Effects effects;
  RunControl run;
};

} // namespace dem
