// ContactView: one contact of the last force evaluation as a segment, for views (force chains,
// harness/OutputContacts.hpp). Read-only copy; nothing in the step uses it.
#pragma once

#include "dem/Vec3.hpp"

#include <cstdint>

namespace dem {

struct ContactView {
  std::uint32_t a = 0;      // scene index of the first particle
  std::int64_t b = -1;      // scene index of the second particle, -1 for a wall
  Vec3 from;                // centre of a, m
  Vec3 to;                  // centre of b's image touching a, or the contact point on the wall, m
  double overlap = 0.0;     // delta_n, m
  double normalForce = 0.0; // elastic Hertz part (4/3) E* sqrt(R*) delta^{3/2}, N (no damping)
};

} // namespace dem
