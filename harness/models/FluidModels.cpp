// FluidModels: the rows of the fluid-model registry (design in FluidModels.hpp).
#include "harness/models/FluidModels.hpp"

#include "dempnm/Params.hpp"
#include "dempnm/Permeability.hpp"
#include "dempnm/PnmFluidModel.hpp"
#include "lbm/LbmFluidModel.hpp"
#include "lbm/Params.hpp"
#include "lbm/Permeability.hpp"

#include <stdexcept>

namespace harness {

namespace {

template <class... Tables> std::vector<dem::ParamDoc> rowsOf(const Tables&... tables) {
  std::vector<dem::ParamDoc> rows;
  (
      [&] {
        const auto docs = dem::describeParams(tables);
        rows.insert(rows.end(), docs.begin(), docs.end());
      }(),
      ...);
  return rows;
}

// [pnm]: the pore network, explicit sequential coupling (paper Fig. 2); flow along z.
std::vector<ParamSection> pnmSchema() {
  return {{"[pnm]", "the coupled pore network of `porebench run` (dempnm/PnmFluidModel.hpp); flow along z",
           rowsOf(dempnm::networkParams(), dempnm::coupledParams())},
          {"porebench permeability --fluid pnm --set KEY=VALUE",
           "the fixed-bed pore network (dempnm/Permeability.hpp)",
           rowsOf(dempnm::networkParams(), dempnm::permeabilityParams())}};
}

std::any pnmDefaults() {
  return dempnm::PnmFluidConfig{};
}

void readPnm(const dem::ParamSource& table, std::any& config) {
  auto& c = std::any_cast<dempnm::PnmFluidConfig&>(config);
  dem::readParams(dempnm::networkParams(), table, c.network);
  dem::readParams(dempnm::coupledParams(), table, c);
}

std::unique_ptr<dem::FluidModel> buildPnm(const std::any& config, const FluidContext& context) {
  auto c = std::any_cast<const dempnm::PnmFluidConfig&>(config);
  c.box = context.box;
  c.periodic = context.periodic;
  c.viscosity = context.viscosity;
  c.density = context.density;
  return std::make_unique<dempnm::PnmFluidModel>(c);
}

dem::PermeabilityResult pnmPermeability(const dem::PermeabilityProblem& problem,
                                        const dem::ParamSource& table, int) {
  dempnm::PnmOptions options;
  dem::readParams(dempnm::networkParams(), table, options);
  dem::readParams(dempnm::permeabilityParams(), table, options);
  return dempnm::computePermeability(problem, options);
}

// [lbm]: D3Q19 lattice Boltzmann with moving bounce-back particles.
std::vector<ParamSection> lbmSchema() {
  return {{"[lbm]", "the coupled lattice Boltzmann model of `porebench run` (lbm/LbmFluidModel.hpp)",
           rowsOf(lbm::latticeParams(), lbm::coupledParams())},
          {"porebench permeability --fluid lbm --set KEY=VALUE", "the fixed-bed LBM (lbm/Permeability.hpp)",
           rowsOf(lbm::latticeParams(), lbm::permeabilityParams())}};
}

std::any lbmDefaults() {
  return lbm::LbmFluidConfig{};
}

void readLbm(const dem::ParamSource& table, std::any& config) {
  auto& c = std::any_cast<lbm::LbmFluidConfig&>(config);
  dem::readParams(lbm::latticeParams(), table, c.options);
  dem::readParams(lbm::coupledParams(), table, c);
}

std::unique_ptr<dem::FluidModel> buildLbm(const std::any& config, const FluidContext& context) {
  auto c = std::any_cast<const lbm::LbmFluidConfig&>(config);
  c.box = context.box;
  c.periodic = context.periodic;
  c.viscosity = context.viscosity;
  c.density = context.density;
  c.diameter = context.meanDiameter;
  return std::make_unique<lbm::LbmFluidModel>(c, context.log);
}

dem::PermeabilityResult lbmPermeability(const dem::PermeabilityProblem& problem,
                                        const dem::ParamSource& table, int threads) {
  lbm::LbmOptions options;
  dem::readParams(lbm::latticeParams(), table, options);
  dem::readParams(lbm::permeabilityParams(), table, options);
  options.threads = threads;
  return lbm::computePermeability(problem, options);
}

} // namespace

const std::vector<FluidModelRow>& fluidModels() {
  static const std::vector<FluidModelRow> rows = {
      {"pnm", "pore network, explicit sequential coupling (paper Fig. 2), flow along z", pnmSchema,
       pnmDefaults, readPnm, buildPnm, pnmPermeability},
      {"lbm", "D3Q19 lattice Boltzmann with moving bounce-back particles", lbmSchema, lbmDefaults, readLbm,
       buildLbm, lbmPermeability},
  };
  return rows;
}

const FluidModelRow* findFluidModel(const std::string& name) {
  for (const auto& row : fluidModels())
    if (row.name == name)
      return &row;
  return nullptr;
}

std::vector<std::string> fluidModelNames() {
  std::vector<std::string> names{"none"};
  for (const auto& row : fluidModels())
    names.push_back(row.name);
  return names;
}

std::unique_ptr<dem::FluidModel> buildFluidModel(const std::string& name, const std::any& config,
                                                 const FluidContext& context) {
  const FluidModelRow* row = findFluidModel(name);
  if (!row)
    throw std::invalid_argument("no fluid model \"" + name + "\" in this build");
  return row->build(config, context);
}

} // namespace harness
