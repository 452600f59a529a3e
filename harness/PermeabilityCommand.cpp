// PermeabilityCommand: `porebench permeability --packing FILE.csv --box x0,y0,z0,x1,y1,z1
// [--axis z] [--periodic x,y] [--fluid pnm|lbm] [--set KEY=VALUE ...] [--json FILE] [--out DIR]`
// (design.md); --out DIR also writes the views for ParaView (network.xdmf/.h5 for pnm, lattice.xdmf/.h5
// for lbm; docs/harness.md "Views");
// --resolution, --conductance, --walls, --pore-merge, --inertial-law, --boundary and --collision
// stand for the keys of those names (pore_merge, inertial_law with underscores).
// Reads and checks every input (harness/PermeabilityInput.hpp), hands the problem with the settings
// to the model's row of the registry (harness/models/FluidModels.hpp); prints and writes the result
// JSON (atomically).
#include "dem/PackingIo.hpp"
#include "harness/Commands.hpp"
#include "harness/Json.hpp"
#include "harness/KeyValueTable.hpp"
#include "harness/LatticeMemory.hpp"
#include "harness/Output.hpp"
#include "harness/PermeabilityInput.hpp"
#include "harness/SceneChecks.hpp"
#include "harness/SceneError.hpp"
#include "harness/TomlTable.hpp"
#include "harness/models/FluidModels.hpp"
#include "lbm/Decomposition.hpp"
#include "lbm/Permeability.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <sstream>
#include <unistd.h>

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

int axisIndex(const std::string& name, const std::string& option) {
  if (name == "x")
    return 0;
  if (name == "y")
    return 1;
  if (name == "z")
    return 2;
  throw std::invalid_argument(option + ": \"" + name + "\" is not an axis; allowed: x, y, z" +
                              (option == "--periodic" ? " (comma-separated, e.g. x,y)" : ""));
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
    if (used != parts[i].size() || !std::isfinite(v[i]))
      throw std::invalid_argument(
          "--box: \"" + parts[i] + "\" (number " + std::to_string(i + 1) +
          ") is not a finite number; allowed: 6 finite numbers x0,y0,z0,x1,y1,z1 (m)");
  }
  dem::Box box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  for (int k = 0; k < 3; ++k)
    if (!(box.hi[k] > box.lo[k]))
      throw std::invalid_argument(fmt::format("--box: {0}1 = {1:g} m is not above {0}0 = {2:g} m; allowed: "
                                              "the upper corner above the lower one on every axis",
                                              "xyz"[k], box.hi[k], box.lo[k]));
  return box;
}

// The LBM lattice must fit in the physical memory (harness/LatticeMemory.hpp): a resolution that
// does not is refused before anything is allocated.
void checkLbmMemory(const dem::PermeabilityProblem& problem, const std::any& options) {
  const auto& o = std::any_cast<const lbm::LbmOptions&>(options);
  const dem::Packing& packing = problem.packing;
  double diameter = 0.0;
  for (double r : packing.radius)
    diameter += 2.0 * r;
  diameter /= static_cast<double>(std::max<std::size_t>(1, packing.size()));
  const double bytes = lbmLatticeBytes(packing.box, packing.periodic, diameter, o.resolution,
                                       o.precision != lbm::Precision::Double);
  const std::string problemText = latticeMemoryProblem(fmt::format("--resolution {:g}", o.resolution),
                                                       o.resolution, bytes, physicalMemoryBytes());
  if (!problemText.empty())
    throw std::invalid_argument(problemText);
}

} // namespace

PermeabilityInput readPermeabilityInput(const PermeabilityCommandOptions& o) {
  PermeabilityInput in;
  in.model = findFluidModel(o.fluid);
  if (!in.model)
    throw std::invalid_argument("--fluid \"" + o.fluid + "\": no such fluid model in this build");
  if (!(o.viscosity > 0.0) || !(o.density > 0.0) || !std::isfinite(o.viscosity) || !std::isfinite(o.density))
    throw std::invalid_argument("--viscosity and --density: allowed: finite numbers > 0 (Pa s, kg/m^3)");
  if (!(o.overlapTolerance >= 0.0 && o.overlapTolerance <= 0.5))
    throw std::invalid_argument(
        fmt::format("--overlap-tolerance {:g}: allowed: 0 <= tolerance <= 0.5", o.overlapTolerance));
  std::array<bool, 3> periodic{};
  for (const auto& a : splitComma(o.periodic))
    periodic[axisIndex(a, "--periodic")] = true;
  const dem::Box box = parseBox(o.box);
  in.problem.axis = axisIndex(o.axis, "--axis");
  std::vector<int> lines;
  try {
    in.problem.packing = dem::readPackingCsv(o.packing.string(), box, periodic, &lines);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string("--packing: ") + e.what());
  }
  dem::Scene scene;
  scene.domain.box = box;
  scene.domain.periodic = periodic;
  for (std::size_t i = 0; i < in.problem.packing.size(); ++i) {
    dem::ParticleInit p;
    p.position = in.problem.packing.centre[i];
    p.radius = in.problem.packing.radius[i];
    scene.particles.push_back(p);
  }
  const std::vector<ParticleOrigin> origins = csvOrigins(o.packing.string(), lines);
  const std::vector<int> noWallLines;
  const std::vector<std::string> noWallTables;
  PlacementContext context{o.packing.string(), origins, noWallLines, noWallTables, o.overlapTolerance};
  context.requireTiling = true;
  context.toleranceName = "--overlap-tolerance";
  checkPlacement(scene, context);
  in.problem.viscosity = o.viscosity;
  in.problem.density = o.density;

  const toml::value settings = keyValueTable(o.settings, "--set");
  const TomlTable table(settings, "--set", "permeability --fluid " + o.fluid);
  in.options = in.model->permeabilityDefaults();
  in.model->readPermeability(TomlParamSource(table), in.options);
  table.finish(); // an unknown key stops here, before the run
  if (!o.out.empty() && !in.model->permeabilityViews)
    throw std::invalid_argument("--out: the fluid model \"" + o.fluid + "\" writes no views");
  if (o.fluid == "lbm")
    checkLbmMemory(in.problem, in.options);
  return in;
}

int permeabilityCommand(const PermeabilityCommandOptions& o) {
  PermeabilityInput in;
  try {
    in = readPermeabilityInput(o);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  applyThreads(o.threads);
  // Started by mpirun with more than one rank: the LBM splits its lattice into slabs
  // (lbm/Decomposition.hpp), every rank computes the same result and rank 0 alone reports it.
  const lbm::Communicator* world = o.fluid == "lbm" ? lbm::mpiWorld() : nullptr;
  if (world)
    std::any_cast<lbm::LbmOptions&>(in.options).comm = world;
  dem::PermeabilityResult r;
  try {
    r = o.out.empty() ? in.model->permeability(in.problem, in.options, o.threads)
                      : in.model->permeabilityViews(in.problem, in.options, o.threads, o.out);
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
  if (world && world->rank() != 0)
    return 0;
  return printResultJson(j, o.json);
}

} // namespace harness
