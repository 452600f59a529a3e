// Scene: the one non-trivial member of the plain Scene structs, the list of active effect names.
#include "dem/Scene.hpp"

namespace dem {

// Canonical order (the Scene keeps no record of the TOML order): the names are the TOML effect
// names of cases/README.md.
std::vector<std::string> Effects::names() const {
  std::vector<std::string> out;
  if (gravity)
    out.emplace_back("gravity");
  if (hertzMindlin)
    out.emplace_back("hertz_mindlin");
  if (slidingFriction)
    out.emplace_back("sliding_friction");
  if (rollingFriction)
    out.emplace_back("rolling_friction");
  if (vanDerWaals)
    out.emplace_back("van_der_waals");
  return out;
}

} // namespace dem
