// OutputContacts: see OutputContacts.hpp.
#include "harness/OutputContacts.hpp"

namespace harness {

LineMesh contactMesh(std::span<const dem::ContactView> contacts) {
  LineMesh m;
  MeshField particle{"particle", "1", 1, {}};
  MeshField force{"normal_force", "N", 1, {}}, overlap{"overlap", "m", 1, {}}, wall{"wall", "1", 1, {}};
  auto point = [&](const dem::Vec3& x, double id) {
    m.points.push_back(x);
    particle.values.push_back(id);
    return static_cast<std::int64_t>(m.points.size() - 1);
  };
  for (const dem::ContactView& c : contacts) {
    const std::int64_t a = point(c.from, static_cast<double>(c.a));
    const std::int64_t b = point(c.to, static_cast<double>(c.b));
    m.lines.push_back({a, b});
    force.values.push_back(c.normalForce);
    overlap.values.push_back(c.overlap);
    wall.values.push_back(c.b < 0 ? 1.0 : 0.0);
  }
  m.pointFields = {std::move(particle)};
  m.lineFields = {std::move(force), std::move(overlap), std::move(wall)};
  return m;
}

} // namespace harness
