// FieldSample: see FieldSample.hpp.
#include "lbm/FieldSample.hpp"

#include "lbm/Lattice.hpp"
#include "lbm/Mapping.hpp"
#include "lbm/Solver.hpp"
#include "lbm/Units.hpp"

#include <stdexcept>

namespace lbm {

FieldSample sampleFields(const Solver& solver, const Lattice& lattice, const Units& units,
                         const dem::Vec3& lo, int stride) {
  if (stride < 1)
    throw std::invalid_argument("lattice view: the stride must be >= 1");
  FieldSample s;
  s.stride = stride;
  s.spacing = stride * lattice.dx;
  for (int a = 0; a < 3; ++a) {
    s.nodes[a] = (lattice.cells[a] + stride - 1) / stride;
    s.origin[a] = lo[a] + lattice.offset[a] * lattice.dx;
  }
  const std::size_t count = static_cast<std::size_t>(s.nodes[0]) * s.nodes[1] * s.nodes[2];
  s.velocity.reserve(3 * count);
  s.density.reserve(count);
  s.pressure.reserve(count);
  s.flag.reserve(count);
  s.owner.reserve(count);
  const Geometry& geo = solver.geometry();
  // Reference density in SI: pressureToSi(1) = rho0 dx^2 / dt^2 (lattice rho0 = 1).
  const double rho0 = units.pressureToSi(1.0) * units.dt() * units.dt() / (units.dx() * units.dx());
  for (int z = 0; z < lattice.cells[2]; z += stride)
    for (int y = 0; y < lattice.cells[1]; y += stride)
      for (int x = 0; x < lattice.cells[0]; x += stride) {
        const std::int32_t o = geo.owner(geo.shape().index(x, y, z));
        const bool fluid = o == Geometry::Fluid || o == Geometry::Open;
        const CellState c = fluid ? solver.cell(x, y, z) : CellState{1.0, {}};
        for (int a = 0; a < 3; ++a)
          s.velocity.push_back(units.velocityToSi(c.velocity[a]));
        s.density.push_back(c.density * rho0);
        s.pressure.push_back(units.pressureToSi((c.density - 1.0) / 3.0));
        s.flag.push_back(o == Geometry::Fluid ? 0 : o >= 0 ? 1 : o == Geometry::Wall ? 2 : 3);
        s.owner.push_back(o >= 0 ? o : -1);
      }
  return s;
}

} // namespace lbm
