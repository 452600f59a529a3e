// FluidModels: the one registry of fluid models, one row per model. Every path that makes a fluid
// model goes through a row: the scene reader ([fluid] model = "...", `--fluid`, the model's own
// table [pnm] / [lbm]), the Builder of `porebench run`, the periodic-cell comparison, the stability
// suite, and `porebench permeability` (which the permeability and cost suites run).
//
// A row holds the model's parameter tables (declared in the model's module: dempnm/Params.hpp,
// lbm/Params.hpp; the member initialisers there are the only defaults), reads a table of them into
// the model's own configuration (kept as std::any, so the harness passes it on untouched and only
// the row's own code casts it), builds the coupled dem::FluidModel from a configuration and the
// scene's context, and computes the fixed-bed permeability of a packing. Adding a model is one row
// here (docs/recipes.md).
#pragma once

#include "dem/FluidModel.hpp"
#include "dem/Packing.hpp"
#include "dem/Params.hpp"

#include <any>
#include <array>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace harness {

// What a coupled model takes from the scene and its particles besides its own table.
struct FluidContext {
  dem::Box box;
  std::array<bool, 3> periodic{false, false, false};
  double viscosity = 0.0;      // Pa s
  double density = 0.0;        // kg/m^3
  double meanDiameter = 0.0;   // m, of the particles the model is built for
  std::ostream* log = nullptr; // derived numbers (tau, Mach, ...); nullptr: none
};

// One section of the schema: a table name ("[lbm]") and its rows.
struct ParamSection {
  std::string title;
  std::string note; // what the section is for
  std::vector<dem::ParamDoc> rows;
};

struct FluidModelRow {
  std::string name; // as written in a scene and after --fluid: "pnm", "lbm"
  std::string description;
  // The rows of the scene table [name] (coupled model), and of `permeability --set` (fixed bed).
  std::vector<ParamSection> (*schema)() = nullptr;
  // The coupled model's configuration with every default, then with the table's keys read in.
  std::any (*coupledDefaults)() = nullptr;
  void (*readCoupled)(const dem::ParamSource& table, std::any& config) = nullptr;
  // `context` fills the box, periodicity, fluid and diameter; nullptr: `config` is complete.
  std::unique_ptr<dem::FluidModel> (*build)(const std::any& config, const FluidContext* context) = nullptr;
  // The fixed-bed permeability: its options with every default, with the keys of a table read in
  // (the rows of the permeability section), and the run (threads 0: the options' own).
  std::any (*permeabilityDefaults)() = nullptr;
  void (*readPermeability)(const dem::ParamSource& table, std::any& options) = nullptr;
  dem::PermeabilityResult (*permeability)(const dem::PermeabilityProblem& problem, const std::any& options,
                                          int threads) = nullptr;
  // The same run, also writing its ParaView views into `dir` (`porebench permeability --out DIR`:
  // network.xdmf/.h5 for pnm, lattice.xdmf/.h5 for lbm; docs/harness.md "Views"); nullptr: none.
  dem::PermeabilityResult (*permeabilityViews)(const dem::PermeabilityProblem& problem,
                                               const std::any& options, int threads,
                                               const std::filesystem::path& dir) = nullptr;
  // The flux-controlled fixed bed of `porebench drag` (harness/Drag.hpp): the drive iterated until
  // the superficial velocity is `superficialVelocity` (m/s). prepareDrag first sets what the drag run
  // needs and the user left alone (`keysSet`: the --set keys given): pnm the inertial throat term on,
  // lbm tau for a lattice speed below Mach 0.1 at the target Re. nullptr: the model has no drag run.
  void (*prepareDrag)(std::any& options, const dem::PermeabilityProblem& problem, double reynolds,
                      const std::vector<std::string>& keysSet) = nullptr;
  dem::PermeabilityResult (*drag)(const dem::PermeabilityProblem& problem, const std::any& options,
                                  double superficialVelocity, int threads) = nullptr;
};

const std::vector<FluidModelRow>& fluidModels();
// nullptr when no row has that name.
const FluidModelRow* findFluidModel(const std::string& name);
// "none" followed by the registered names, for messages and --fluid help.
std::vector<std::string> fluidModelNames();

// The row named `name`; throws std::invalid_argument naming the registered ones if there is none.
const FluidModelRow& fluidModel(const std::string& name);

// The coupled model of row `name` with `config` (from readCoupled, or a complete configuration of
// the model's own type, e.g. lbm::LbmFluidConfig, with context nullptr).
std::unique_ptr<dem::FluidModel> buildFluidModel(const std::string& name, const std::any& config,
                                                 const FluidContext* context = nullptr);
// The fixed-bed permeability with row `name` and `options` of the model's own type
// (dempnm::PnmOptions, lbm::LbmOptions).
dem::PermeabilityResult fluidPermeability(const std::string& name, const dem::PermeabilityProblem& problem,
                                          const std::any& options, int threads = 0);

} // namespace harness
