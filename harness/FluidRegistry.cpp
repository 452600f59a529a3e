// FluidRegistry: see FluidRegistry.hpp. One row per fluid model; the model's own table ([pnm],
// [lbm]) is read with TomlTable so bad keys get file/line/table/key messages. Documented in
// cases/README.md ([fluid], [pnm], [lbm]).
#include "harness/FluidRegistry.hpp"

#include "dem/Simulation.hpp"
#include "dempnm/PnmFluidModel.hpp"
#include "lbm/LbmFluidModel.hpp"

#include <iostream>

namespace harness {

namespace {

double meanDiameter(const dem::Simulation& simulation) {
  double sum = 0.0;
  for (double r : simulation.radii())
    sum += 2.0 * r;
  return simulation.size() ? sum / static_cast<double>(simulation.size()) : 0.0;
}

// [lbm]: D3Q19 lattice Boltzmann (lbm/LbmFluidModel.hpp).
void readLbm(const TomlTable& table, dem::FluidSettings& s) {
  const TomlTable* t = &table;
  s.parameters["resolution"] = t->numberOr("resolution", 10.0, {2.0, std::nullopt, true, false});
  s.parameters["tau"] = t->numberOr("tau", 1.0, NumberRange::openClosed(0.5, 5.0));
  s.parameters["expected_speed"] = t->number("expected_speed", NumberRange::positive());
  const dem::Vec3 g = t->optVec3("body_force").value_or(dem::Vec3{});
  s.parameters["body_force_x"] = g.x;
  s.parameters["body_force_y"] = g.y;
  s.parameters["body_force_z"] = g.z;
  s.parameters["add_gradient_force"] = t->booleanOr("add_gradient_force", true) ? 1.0 : 0.0;
  s.options["collision"] = t->optString("collision", {"trt", "bgk"}).value_or("trt");
  s.options["boundary"] = t->optString("boundary", {"bouzidi", "ladd"}).value_or("bouzidi");
}

std::unique_ptr<dem::FluidModel> buildLbm(const dem::Scene& scene, const dem::Simulation& simulation) {
  const auto& f = *scene.fluid;
  lbm::LbmFluidConfig c;
  c.box = scene.domain.box;
  c.periodic = scene.domain.periodic;
  c.density = f.density;
  c.viscosity = f.viscosity;
  c.diameter = meanDiameter(simulation);
  c.expectedSpeed = f.parameters.at("expected_speed");
  c.bodyForce = {f.parameters.at("body_force_x"), f.parameters.at("body_force_y"),
                 f.parameters.at("body_force_z")};
  c.addGradientForce = f.parameters.at("add_gradient_force") != 0.0;
  c.options.resolution = f.parameters.at("resolution");
  c.options.tau = f.parameters.at("tau");
  c.options.collision = lbm::collisionFromName(f.options.at("collision"));
  c.options.boundaryLaw = lbm::boundaryLawFromName(f.options.at("boundary"));
  return std::make_unique<lbm::LbmFluidModel>(c, &std::cerr);
}

// [pnm]: the pore network, explicit sequential coupling (dempnm/PnmFluidModel.hpp); flow along z.
void readPnm(const TomlTable& table, dem::FluidSettings& s) {
  const TomlTable* t = &table;
  s.options["conductance"] =
      t->optString("conductance", dempnm::conductanceLawNames()).value_or("thompson_fogler");
  s.parameters["inertial"] = t->booleanOr("inertial", false) ? 1.0 : 0.0;
  s.parameters["fluid_time_step"] = t->number("fluid_time_step", NumberRange::positive());
  s.parameters["retessellation_fraction"] =
      t->numberOr("retessellation_fraction", 0.1, NumberRange::nonNegative());
  s.parameters["pressure_drop"] = t->numberOr("pressure_drop", 0.0, NumberRange::nonNegative());
  s.parameters["target_force"] = t->numberOr("target_force", 0.0, NumberRange::nonNegative());
  s.parameters["boundary_drag"] = t->booleanOr("boundary_drag", true) ? 1.0 : 0.0;
}

std::unique_ptr<dem::FluidModel> buildPnm(const dem::Scene& scene, const dem::Simulation&) {
  const auto& f = *scene.fluid;
  dempnm::PnmFluidConfig o;
  o.network.conductance = f.options.at("conductance");
  o.network.inertial = f.parameters.at("inertial") != 0.0;
  o.box = scene.domain.box;
  o.periodic = scene.domain.periodic;
  o.viscosity = f.viscosity;
  o.density = f.density;
  o.fluidTimeStep = f.parameters.at("fluid_time_step");
  o.retessellationFraction = f.parameters.at("retessellation_fraction");
  o.initialPressureDrop = f.parameters.at("pressure_drop");
  o.targetForce = f.parameters.at("target_force");
  o.boundaryDrag = f.parameters.at("boundary_drag") != 0.0;
  return std::make_unique<dempnm::PnmFluidModel>(o);
}

} // namespace

const std::vector<FluidModelEntry>& fluidModels() {
  static const std::vector<FluidModelEntry> entries = {
      {"pnm", "pore network, explicit sequential coupling (paper Fig. 2), flow along z", readPnm, buildPnm},
      {"lbm", "D3Q19 lattice Boltzmann with moving bounce-back particles", readLbm, buildLbm},
  };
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
