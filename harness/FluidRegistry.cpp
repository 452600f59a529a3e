// FluidRegistry: see FluidRegistry.hpp. Add one row per fluid model.
#include "harness/FluidRegistry.hpp"

namespace harness {

const std::vector<FluidModelEntry>& fluidModels() {
  static const std::vector<FluidModelEntry> entries = {};
  return entries;
}

const FluidModelEntry* findFluidModel(const std::string& name) {
  for (const auto& entry : fluidModels())
    if (entry.name == name)
      return &entry;
  return nullptr;
}

std::vector<std::string> fluidModelNames() {
  std::vector<std::string> names{"none"};
  for (const auto& entry : fluidModels())
    names.push_back(entry.name);
  return names;
}

} // namespace harness
