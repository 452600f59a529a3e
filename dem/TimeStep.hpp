// TimeStep: the Rayleigh time step that sets the DEM step size (physics.md §1.2).
#pragma once

#include "dem/Scene.hpp"

namespace dem {

// Rayleigh step [SRC: chaos-polymtl/lethe, DEM input_parameter_inspection]:
//   dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766),  G = E / (2 (1 + nu)).  Units: s.
double rayleighTimeStep(const Material& material, double radius);

// Smallest Rayleigh step over the scene's particles (each with its own material); throws
// std::invalid_argument if the scene has no particles.
double sceneRayleighTimeStep(const Scene& scene);

// Hertz contact duration of a head-on elastic collision [MEM, Johnson 1985, Contact Mechanics
// §11.4]: t_c = 2.868 (m*^2 / (R* E*^2 v_imp))^{1/5}. Inputs SI, result in s.
double hertzContactTime(double effectiveMass, double effectiveRadius, double effectiveModulus,
                        double impactSpeed);

} // namespace dem
