// Scene: the validated, plain-SI description of one DEM case, as the harness's scene reader
// produces it from TOML and as dem::Simulation consumes it. No parsing or file I/O here.
//
// "Only the effects a scene calls for": every optional physics block is a std::optional; an
// effect absent from the scene is std::nullopt and the Simulation never constructs it.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dem/Packing.hpp"
#include "dem/Vec3.hpp"

namespace dem {

struct Material {
  std::string name;
  double density = 0.0; // kg/m^3
  double youngModulus = 0.0; // Pa
  double poissonRatio = 0.0; // (0, 0.5)
  double restitution = 0.0; // normal coefficient of restitution, (0, 1]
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
  Vec3 normal; // unit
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
struct HertzMindlinEffect {}; // normal Hertz + damping from the material's restitution
struct SlidingFrictionEffect {}; // Mindlin tangential spring with Coulomb limit, mu_s per material
struct RollingFrictionEffect {}; // constant-torque rolling resistance, mu_r per material
struct VanDerWaalsEffect {
  double hamaker = 0.0; // J
  double minSeparation = 4e-10; // h_min, m
  double cutoff = 1e-6; // h beyond which the force is zero, m
};

struct Effects {
  std::optional<GravityEffect> gravity;
  std::optional<HertzMindlinEffect> hertzMindlin;
  std::optional<SlidingFrictionEffect> slidingFriction;
  std::optional<RollingFrictionEffect> rollingFriction;
  std::optional<VanDerWaalsEffect> vanDerWaals;
  // Names of the active effects, in scene order (for the run summary).
  std::vector<std::string> names() const;
};

struct RunControl {
  double duration = 0.0; // s of simulated time
  // Exactly one of the two is set by the reader: the fraction of the Rayleigh step, or dt in s.
  std::optional<double> rayleighFraction;
  std::optional<double> timeStep;
  double outputInterval = 0.0; // s between samples (0: only the final state)
};

// Fluid model settings (added by the harness). The scene reader validates the [fluid] table and
// the model's own table ([pnm], [lbm]) against harness/FluidRegistry and stores the result here;
// absent (Scene::fluid == nullopt) means model = "none": no fluid model is built.
struct FluidSettings {
  std::string model; // a name registered in harness/FluidRegistry, e.g. "pnm", "lbm"
  double viscosity = 0.0; // Pa s
  double density = 0.0; // kg/m^3
  std::map<std::string, double> parameters; // the model table's numbers, SI, validated
  std::map<std::string, std::string> options; // the model table's strings, validated
};

// Gravity deposition (added by the harness): the reader inserts particles loosely, and the
// harness runs the DEM for `duration` before the [run] stage starts (samples are not recorded).
struct SettlingStage {
  double duration = 0.0; // s of simulated time
};

// What `porebench run` writes besides summary.json (added by the harness).
struct OutputControl {
  bool hdf5 = true; // result.h5 + result.xdmf, particles at every output sample
  bool csv = true; // particles.csv, final state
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
  // Added by the harness (see the structs above).
  std::optional<FluidSettings> fluid;
  std::optional<SettlingStage> settling;
  OutputControl output;
};

} // namespace dem
