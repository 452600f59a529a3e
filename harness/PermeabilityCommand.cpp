// PermeabilityCommand: `porebench permeability --packing FILE.csv --box x0,y0,z0,x1,y1,z1
// [--axis z] [--periodic x,y] [--fluid pnm|lbm] [--set KEY=VALUE ...] [--json FILE] [--out DIR]`
// (design.md); --out DIR also writes the views for ParaView (network.xdmf/.h5 for pnm, lattice.xdmf/.h5
// for lbm; docs/harness.md "Views");
// --resolution, --conductance, --walls, --pore-merge, --inertial-law, --boundary and --collision
// stand for the keys of those names (pore_merge, inertial_law with underscores).
// Reads the packing (dem/PackingIo), poses dem::PermeabilityProblem and hands it with the settings
// to the model's row of the registry (harness/models/FluidModels.hpp), which reads them with the
// model's permeability rows; prints and writes the result JSON.
#include "dem/PackingIo.hpp"
#include "harness/Commands.hpp"
#include "harness/Json.hpp"
#include "harness/KeyValueTable.hpp"
#include "harness/Output.hpp"
#include "harness/SceneError.hpp"
#include "harness/TomlTable.hpp"
#include "harness/models/FluidModels.hpp"

#include <fmt/format.h>

#include <iostream>
#include <sstream>

namespace harness {

namespace {

std::vector<std::string> splitComma(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty())
      parts.push_back(part);
  return parts;
}

int axisIndex(const std::string& name) {
  if (name == "x")
    return 0;
  if (name == "y")
    return 1;
  if (name == "z")
    return 2;
  throw std::invalid_argument("axis \"" + name + "\" is not one of x, y, z");
}

dem::Box parseBox(const std::string& text) {
  const auto parts = splitComma(text);
  if (parts.size() != 6)
    throw std::invalid_argument("--box wants 6 comma-separated numbers x0,y0,z0,x1,y1,z1 (m), got \"" + text +
                                "\"");
  double v[6];
  for (int i = 0; i < 6; ++i) {
    std::size_t used = 0;
    try {
      v[i] = std::stod(parts[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != parts[i].size())
      throw std::invalid_argument("--box: \"" + parts[i] + "\" is not a number");
  }
  dem::Box box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  for (int k = 0; k < 3; ++k)
    if (!(box.hi[k] > box.lo[k]))
      throw std::invalid_argument("--box: the upper corner must exceed the lower corner on every axis");
  return box;
}

} // namespace

int permeabilityCommand(const PermeabilityCommandOptions& o) {
  dem::PermeabilityProblem problem;
  const FluidModelRow* model = findFluidModel(o.fluid);
  try {
    if (!model)
      throw std::invalid_argument("--fluid \"" + o.fluid + "\": no such fluid model in this build");
    if (!(o.viscosity > 0.0) || !(o.density > 0.0))
      throw std::invalid_argument("--viscosity and --density must be positive");
    std::array<bool, 3> periodic{};
    for (const auto& a : splitComma(o.periodic))
      periodic[axisIndex(a)] = true;
    problem.packing = dem::readPackingCsv(o.packing.string(), parseBox(o.box), periodic);
    problem.axis = axisIndex(o.axis);
    problem.viscosity = o.viscosity;
    problem.density = o.density;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  applyThreads(o.threads);
  dem::PermeabilityResult r;
  try {
    const toml::value settings = keyValueTable(o.settings, "--set");
    const TomlTable table(settings, "--set", "permeability --fluid " + o.fluid);
    std::any options = model->permeabilityDefaults();
    model->readPermeability(TomlParamSource(table), options);
    table.finish(); // an unknown key stops here, before the run
    if (!o.out.empty() && !model->permeabilityViews)
      throw std::invalid_argument("--out: the fluid model \"" + o.fluid + "\" writes no views");
    r = o.out.empty() ? model->permeability(problem, options, o.threads)
                      : model->permeabilityViews(problem, options, o.threads, o.out);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: permeability (" << o.fluid << ") failed: " << e.what() << "\n";
    return kExitRunFailed;
  }
  Json j = Json::object();
  j["permeability_m2"] = r.permeability_m2;
  j["k_over_d2"] = r.k_over_d2;
  j["porosity"] = r.porosity;
  j["pressure_drop_pa"] = r.pressure_drop_pa;
  j["flow_rate_m3_s"] = r.flow_rate_m3_s;
  j["force_balance_rel_error"] = r.force_balance_rel_error;
  j["wall_s"] = r.wall_s;
  Json components = Json::object();
  for (const auto& [name, seconds] : r.component_wall_s)
    components[name] = seconds;
  j["component_wall_s"] = components;
  Json diagnostics = Json::object();
  for (const auto& [name, value] : r.diagnostics)
    diagnostics[name] = value;
  j["diagnostics"] = diagnostics;
  j["fluid"] = o.fluid;
  const std::string text = j.dump(2) + "\n";
  std::cout << text;
  if (!o.json.empty()) {
    try {
      writeTextAtomically(o.json, text);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitRunFailed;
    }
  }
  return kExitOk;
}

} // namespace harness
