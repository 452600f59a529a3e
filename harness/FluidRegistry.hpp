// FluidRegistry: the fluid models a scene may name in [fluid] model = "..." (or `--fluid`), one
// row per model. Pluggable: the pore-network and LBM engineers add their row in
// harness/FluidRegistry.cpp; nothing else in the reader changes.
//
// A row says how to read the model's own table ([pnm], [lbm]) into dem::FluidSettings (with
// TomlTable, so bad keys get the same file/line/table/key messages) and how to build the
// dem::FluidModel for a Simulation. "none" is not a row: it means Scene::fluid == nullopt.
#pragma once

#include "dem/FluidModel.hpp"
#include "dem/Scene.hpp"
#include "harness/TomlTable.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dem {
class Simulation;
}

namespace harness {

struct FluidModelEntry {
  std::string name; // as written in the scene: "pnm", "lbm"
  std::string description;
  // Reads the model table ([<name>]) into `settings` (model, viscosity and density are already
  // filled from [fluid]). Must declare or read every key it accepts; the reader rejects the rest.
  // Called for the selected model (its table is then required) and for every other registered
  // model whose table is present, so a scene with both [pnm] and [lbm] is checked whole.
  std::function<void(const TomlTable& modelTable, dem::FluidSettings& settings)> read;
  // Builds the model for the particles of `simulation` (called after settling, before the run).
  std::function<std::unique_ptr<dem::FluidModel>(const dem::Scene& scene, const dem::Simulation& simulation)>
      build;
};

const std::vector<FluidModelEntry>& fluidModels();
const FluidModelEntry* findFluidModel(const std::string& name);
// "none" followed by the registered names, for messages and --fluid help.
std::vector<std::string> fluidModelNames();

} // namespace harness
