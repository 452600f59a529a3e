// DragCommand: `porebench drag --packing FILE.csv --box x0,y0,z0,x1,y1,z1 --reynolds RE
// [--axis z] [--periodic x,y,z] [--fluid pnm|lbm] [--resolution N] [--collision NAME]
// [--set KEY=VALUE ...] [--json FILE]`: the mean fluid force per particle of a fixed packing at the
// particle Reynolds number Re = rho U_s d / mu, flux-controlled (harness/Drag.hpp). Reads and checks
// the inputs as `porebench permeability` does (harness/PermeabilityInput.hpp: exit code 2 naming the
// file or option), prints and writes the result JSON atomically: normalized_drag (F_d / (3 pi mu d
// U_s), the convention of Beetstra et al. 2007), normalized_total_force, reynolds (reached),
// reynolds_target, porosity, the Beetstra and Tenneti values at that porosity and Re, and the cost
// keys of `permeability` (wall_s, component_wall_s, diagnostics).
#include "harness/Commands.hpp"
#include "harness/Drag.hpp"
#include "harness/Json.hpp"
#include "harness/Output.hpp"
#include "harness/PermeabilityInput.hpp"
#include "harness/SceneError.hpp"
#include "reference/beetstra/beetstra.hpp"
#include "reference/tenneti/tenneti.hpp"

#include <iostream>

namespace harness {

int dragCommand(const DragCommandOptions& o) {
  PermeabilityInput in;
  DragResult r;
  try {
    if (!o.input.out.empty())
      throw std::invalid_argument("--out: `porebench drag` writes no views (use `porebench permeability`)");
    in = readPermeabilityInput(o.input);
  } catch (const SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  applyThreads(o.input.threads);
  try {
    r = fixedBedDrag(*in.model, in.problem, in.options, o.reynolds, assignmentKeys(o.input.settings),
                     o.input.threads);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: drag (" << o.input.fluid << ") failed: " << e.what() << "\n";
    return kExitRunFailed;
  }
  const double phi = 1.0 - r.porosity;
  Json j = Json::object();
  j["normalized_drag"] = r.normalizedDrag;
  j["normalized_total_force"] = r.normalizedTotalForce;
  j["reynolds"] = r.reynolds;
  j["reynolds_target"] = r.reynoldsTarget;
  j["porosity"] = r.porosity;
  j["solid_fraction"] = phi;
  j["superficial_velocity_m_s"] = r.superficialVelocity;
  j["beetstra_normalized_drag"] = reference::beetstra::dragF(phi, r.reynolds);
  j["tenneti_normalized_drag"] = reference::tenneti::dragF(phi, r.reynolds);
  j["permeability_m2"] = r.fluid.permeability_m2;
  j["pressure_drop_pa"] = r.fluid.pressure_drop_pa;
  j["flow_rate_m3_s"] = r.fluid.flow_rate_m3_s;
  j["force_balance_rel_error"] = r.fluid.force_balance_rel_error;
  j["wall_s"] = r.fluid.wall_s;
  Json components = Json::object();
  for (const auto& [name, seconds] : r.fluid.component_wall_s)
    components[name] = seconds;
  j["component_wall_s"] = components;
  Json diagnostics = Json::object();
  for (const auto& [name, value] : r.fluid.diagnostics)
    diagnostics[name] = value;
  j["diagnostics"] = diagnostics;
  j["fluid"] = o.input.fluid;
  return printResultJson(j, o.input.json);
}

} // namespace harness
