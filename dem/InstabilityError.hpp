// InstabilityError: thrown by dem::Simulation when a run goes unstable (a NaN or infinite state,
// or an overlap beyond the allowed fraction of the radius). The message names the step, the
// particle (its index in Scene::particles), the quantity and the likely fix, e.g.
//   "step 1234: particle 17 overlap 12% of radius with particle 40 exceeds 5%: reduce
//    run.rayleigh_fraction or raise the stiffness"
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace dem {

class InstabilityError : public std::runtime_error {
public:
  InstabilityError(const std::string& message, std::size_t step, std::size_t particle)
      : std::runtime_error(message), step_(step), particle_(particle) {}
  std::size_t step() const { return step_; }
  std::size_t particle() const { return particle_; } // index in Scene::particles
private:
  std::size_t step_;
  std::size_t particle_;
};

} // namespace dem
