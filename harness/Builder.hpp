// Builder: SceneFile -> a ready dem::Simulation with exactly the declared models.
// The Simulation itself constructs only the effects listed in Scene::effects (dem/Simulation.hpp);
// the Builder adds the fluid model named in SceneFile::fluid through its registry row
// (harness/models/FluidModels.hpp), and nothing when the scene has none. Settling (gravity deposition) is run
// by the caller (runSettlingStage) so it can be timed and reported.
#pragma once

#include "dem/Scene.hpp"
#include "dem/Simulation.hpp"
#include "harness/SceneReader.hpp"

#include <memory>

namespace harness {

struct BuildOptions {
  int threads = 0; // OpenMP threads for the DEM force loop; 0 = OpenMP default
};

// Throws std::invalid_argument (from dem::Simulation or a fluid model) for a scene the engine
// rejects; the caller reports it like a SceneError (exit code 2, nothing written).
std::unique_ptr<dem::Simulation> buildSimulation(const dem::Scene& scene, const BuildOptions& options);

// Attaches the scene's fluid model (if any) to `simulation`; call after settling so the model
// sees the settled packing. Returns the model's name, or "" when there is none.
std::string attachFluidModel(const SceneFile& scene, dem::Simulation& simulation);

} // namespace harness
