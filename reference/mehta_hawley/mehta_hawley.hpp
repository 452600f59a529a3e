// Mehta & Hawley 1969 wall correction of packed-bed laws: M = 1 + (2/3) (d / D) / (1 - eps), with
// D the column (hydraulic) diameter; Kozeny-Carman k_wall = k_KC / M^2. See SOURCE.md ([MEM]).
#pragma once

#include <stdexcept>
#include <string>

namespace reference::mehta_hawley {

// M (dimensionless) for particle diameter d, column hydraulic diameter D (m) and porosity eps.
inline double wallFactor(double d, double columnDiameter, double eps) {
  if (!(d > 0.0 && columnDiameter > 0.0))
    throw std::invalid_argument("mehta_hawley::wallFactor: need d > 0 and D > 0");
  if (!(eps > 0.0 && eps < 1.0))
    throw std::invalid_argument("mehta_hawley::wallFactor: porosity " + std::to_string(eps) +
                                " outside (0, 1)");
  return 1.0 + 2.0 / 3.0 * (d / columnDiameter) / (1.0 - eps);
}

// Hydraulic diameter 4 A / P of a rectangular column section a x b (m).
inline double rectangleHydraulicDiameter(double a, double b) {
  return 2.0 * a * b / (a + b);
}

} // namespace reference::mehta_hawley
