// OutputNetwork: the pore network of a dempnm::FlowNetwork as a line mesh for ParaView (the
// paper's Figs. 10-11 views), written with harness/OutputMesh.hpp.
//   points (one per pore, at its power centre): pressure (Pa), void_volume (m^3), volume (m^3,
//           the clipped tetrahedron), image (1 for the extra point of a periodic throat, else 0)
//   lines  (one per throat, pore[0] -> pore[1]): conductance g (m^3/(Pa s), the throat law of the
//           paper's Eq. 5), flow_rate q (m^3/s, positive from pore[0] to pore[1]), velocity
//           q / A_f (m/s, the mean speed through the fluid part of the facet), fluid_area A_f
//           (m^2), length L (m), direction (unit vector pore[0] -> pore[1] times the sign of q, so
//           ParaView's glyphs point downstream).
// A throat that crosses a periodic face joins pore[0] to an image point of pore[1] at
// pore[1] + shift L (so no line spans the box); the image carries pore[1]'s volume and its
// pressure less the periodic jump shift_axis dP, and image = 1 (threshold image < 0.5 to sum
// volumes over pores once).
//
// For other suites (e.g. an expanded bed): NetworkViewSeries views(dir, "network"); then
// views.add(time, network, box, periodic, axis) at each output step and views.finish().
#pragma once

#include "dem/Packing.hpp"
#include "harness/OutputMesh.hpp"

#include <array>
#include <filesystem>
#include <string>

namespace dempnm {
class FlowNetwork;
class PnmFluidModel;
} // namespace dempnm

namespace harness {

// The mesh of the network's last solve. `box`, `periodic`, `axis`: those of the problem the
// network was built for (the coupled model's flow axis is z).
LineMesh networkMesh(const dempnm::FlowNetwork& network, const dem::Box& box,
                     const std::array<bool, 3>& periodic, int axis);
// The coupled model's network (its config's box and periodicity, axis z); throws
// std::logic_error before the model's first exchange.
LineMesh networkMesh(const dempnm::PnmFluidModel& model);

class NetworkViewSeries {
public:
  NetworkViewSeries(const std::filesystem::path& dir, const std::string& name = "network")
      : series_(dir, name) {}
  void add(double time, const dempnm::FlowNetwork& network, const dem::Box& box,
           const std::array<bool, 3>& periodic, int axis) {
    series_.add(time, networkMesh(network, box, periodic, axis));
  }
  void add(double time, const dempnm::PnmFluidModel& model) { series_.add(time, networkMesh(model)); }
  void finish() { series_.finish(); }

private:
  LineMeshSeries series_;
};

} // namespace harness
