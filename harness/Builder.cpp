// Builder: see Builder.hpp.
#include "harness/Builder.hpp"

#include "harness/FluidRegistry.hpp"

#include <stdexcept>

namespace harness {

std::unique_ptr<dem::Simulation> buildSimulation(const dem::Scene& scene, const BuildOptions& options) {
  dem::SimulationOptions simOptions;
  simOptions.threads = options.threads;
  return std::make_unique<dem::Simulation>(scene, simOptions);
}

std::string attachFluidModel(const dem::Scene& scene, dem::Simulation& simulation) {
  if (!scene.fluid)
    return "";
  const FluidModelEntry* entry = findFluidModel(scene.fluid->model);
  if (!entry || !entry->build)
    throw std::invalid_argument("fluid model \"" + scene.fluid->model +
                                "\" cannot be built in this porebench");
  simulation.setFluidModel(entry->build(scene, simulation));
  return entry->name;
}

} // namespace harness
