// Effects: the table of the DEM effects a scene may list (`effects = [...]`), one row each:
// name, doc, citation, the effects it needs, the material keys it owns, its own table
// ([gravity], [van_der_waals]) and how listing it builds its dem::Effects member. The scene
// reader, the two-way checks (a key of an effect that is not listed names the effect to add),
// `porebench schema` and cases/README.md are driven from it. The contact formulas themselves are
// the pure functions of dem/contact/, composed by the contact kernel (docs/recipes.md).
#pragma once

#include "dem/Params.hpp"
#include "dem/Scene.hpp"

#include <string>
#include <vector>

namespace dem {

enum class EffectTable { None, Optional, Required };

struct EffectRow {
  std::string name; // as listed in the scene
  std::string doc;
  std::string citation;
  std::vector<std::string> needs;    // effects that must be listed too
  std::string needsReason;           // why, for the message when one is missing
  ParamTable<Material> materialKeys; // required on every [[materials]] entry when listed
  EffectTable table = EffectTable::None;
  std::vector<ParamDoc> (*tableDocs)() = nullptr; // rows of [name]
  // Builds the effect into `effects` from its table (nullptr when the scene has none).
  void (*activate)(Effects& effects, const ParamSource* table) = nullptr;
  bool (*isActive)(const Effects& effects) = nullptr;
};

const std::vector<EffectRow>& effectTable();
const EffectRow* findEffect(const std::string& name);
std::vector<std::string> effectNames();

// Rows of the plain scene structs (dem/Scene.hpp).
const ParamTable<Material>& materialParams();         // [[materials]]: name, density, elastic constants
const ParamTable<Domain>& domainParams();             // [domain]: lo, hi, periodic
const ParamTable<RunControl>& runParams();            // [run]
const ParamTable<RunControl>& outputIntervalParams(); // [output] interval (the rest is the harness's)
const ParamTable<GravityEffect>& gravityParams();
const ParamTable<VanDerWaalsEffect>& vanDerWaalsParams();

} // namespace dem
