// Builder: see Builder.hpp.
#include "harness/Builder.hpp"

#include <iostream>

namespace harness {

std::unique_ptr<dem::Simulation> buildSimulation(const dem::Scene& scene, const BuildOptions& options) {
  dem::SimulationOptions simOptions;
  simOptions.threads = options.threads;
  return std::make_unique<dem::Simulation>(scene, simOptions);
}

std::string attachFluidModel(const SceneFile& file, dem::Simulation& simulation) {
  if (!file.fluid)
    return "";
  FluidContext context;
  context.box = file.scene.domain.box;
  context.periodic = file.scene.domain.periodic;
  context.viscosity = file.fluid->viscosity;
  context.density = file.fluid->density;
  double sum = 0.0;
  for (double r : simulation.radii())
    sum += 2.0 * r;
  context.meanDiameter = simulation.size() ? sum / static_cast<double>(simulation.size()) : 0.0;
  context.log = &std::cerr;
  simulation.setFluidModel(buildFluidModel(file.fluid->model, file.fluid->config, &context));
  return file.fluid->model;
}

} // namespace harness
