// FixedBed: the PNM's fixed-array drag against the converged LBM (design in FixedBed.hpp).
#include "harness/comparison/FixedBed.hpp"

#include "dem/PackingGenerator.hpp"
#include "harness/Metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace harness::comparison {

dem::Packing dragArray(double phi, int spheres, int seed) {
  const double r = kDragArrayRadius;
  const double side = std::cbrt(spheres * 4.0 / 3.0 * M_PI * r * r * r / phi);
  const dem::Box box{{0, 0, 0}, {side, side, side}};
  return dem::randomPacking(box, {true, true, true}, 1.0 - phi, r, 0.0,
                            static_cast<std::uint64_t>(1000 + seed));
}

ConvergedValue convergedValue(const std::vector<double>& n, const std::vector<double>& f) {
  ConvergedValue e;
  const std::optional<metrics::Extrapolation> x = metrics::richardson(n, f); // throws below 3 values
  e.finest = f.back();
  if (!x) {
    e.value = e.finest;
    const auto [mn, mx] = std::minmax({f[f.size() - 3], f[f.size() - 2], f.back()});
    e.floor = (mx - mn) / std::abs(e.finest);
    return e;
  }
  e.monotone = true;
  e.value = x->value;
  e.order = x->order;
  e.floor = std::abs(e.finest / e.value - 1.0);
  return e;
}

FixedBedError fixedBedError(double pnm, double bvk, const ConvergedValue& lbm, double pnmOther,
                            double bvkOther) {
  FixedBedError e;
  e.relLbm = pnm / lbm.value - 1.0;
  // The converged LBM lies between the finest run and the extrapolation; without an order, within
  // the floor (the spread of the three finest) of the finest run.
  const double a = lbm.monotone ? pnm / lbm.finest - 1.0 : pnm / (lbm.value * (1.0 + lbm.floor)) - 1.0;
  const double b = lbm.monotone ? e.relLbm : pnm / (lbm.value * (1.0 - lbm.floor)) - 1.0;
  e.relLbmLo = std::min(a, b);
  e.relLbmHi = std::max(a, b);
  e.relBvk = pnm / bvk - 1.0;
  e.lbmFloor = lbm.floor;
  e.seedSpread = std::isnan(pnmOther) ? 0.0 : std::abs((pnmOther / bvkOther - 1.0) - e.relBvk);
  e.floor = std::max(e.lbmFloor, e.seedSpread);
  e.distinguishable = e.relLbmLo > e.floor || e.relLbmHi < -e.floor;
  return e;
}

} // namespace harness::comparison
