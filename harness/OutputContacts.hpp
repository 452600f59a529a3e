// OutputContacts: contact force chains as a line mesh for ParaView (harness/OutputMesh.hpp), one
// segment per contact of dem::Simulation::contacts() (dem/ContactView.hpp).
//   points: two per segment (a particle centre and its partner's centre or the contact point on
//           the wall), with particle (scene index, -1 for a wall point)
//   lines:  normal_force (N, the elastic Hertz part (4/3) E* sqrt(R*) delta^{3/2}; the damping
//           part is left out, so a resting chain reads the same at every step), overlap (m),
//           wall (1 for a particle-wall contact, else 0)
// A pair across a periodic face joins the particle to the image of its partner, so no segment
// spans the box.
//
// For other suites: ContactViewSeries chains(dir, "contacts"); chains.add(simulation) at each
// output step; chains.finish().
#pragma once

#include "dem/ContactView.hpp"
#include "dem/Simulation.hpp"
#include "harness/OutputMesh.hpp"

#include <filesystem>
#include <span>
#include <string>

namespace harness {

LineMesh contactMesh(std::span<const dem::ContactView> contacts);

class ContactViewSeries {
public:
  ContactViewSeries(const std::filesystem::path& dir, const std::string& name = "contacts")
      : series_(dir, name) {}
  void add(const dem::Simulation& simulation) {
    const auto c = simulation.contacts();
    series_.add(simulation.time(), contactMesh(c));
  }
  void finish() { series_.finish(); }

private:
  LineMeshSeries series_;
};

} // namespace harness
