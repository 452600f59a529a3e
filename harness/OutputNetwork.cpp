// OutputNetwork: see OutputNetwork.hpp.
#include "harness/OutputNetwork.hpp"

#include "dempnm/FlowNetwork.hpp"
#include "dempnm/PnmFluidModel.hpp"

#include <cmath>
#include <stdexcept>

namespace harness {

LineMesh networkMesh(const dempnm::FlowNetwork& net, const dem::Box& box, const std::array<bool, 3>& periodic,
                     int axis) {
  const dempnm::Tessellation& tess = net.tessellation();
  const dempnm::NetworkGeometry& geom = net.geometry();
  const std::vector<double>& pressure = net.porePressure();
  const std::vector<double>& flux = net.throatFlux();
  // Laws are per window of the merged network (dempnm/PoreMerge.hpp): a facet shows its window's
  // conductance, 0 for a facet inside one merged pore.
  const std::vector<dempnm::ThroatLaw>& laws = net.lawPerWindow();
  const dempnm::MergedNetwork& merged = net.merged();
  const std::size_t np = tess.pores.size(), nt = tess.throats.size();
  if (geom.pores.size() != np || geom.throats.size() != nt || merged.windowOf.size() != nt ||
      laws.size() != merged.windows.size())
    throw std::logic_error("network view: geometry, laws and tessellation disagree in size");
  const bool solved = pressure.size() == np && flux.size() == nt;

  LineMesh m;
  MeshField p{"pressure", "Pa", 1, {}}, voidVolume{"void_volume", "m^3", 1, {}},
      volume{"volume", "m^3", 1, {}}, image{"image", "1", 1, {}};
  auto addPoint = [&](const dem::Vec3& x, std::size_t pore, double pressureShift, bool isImage) {
    m.points.push_back(x);
    p.values.push_back(solved ? pressure[pore] + pressureShift : 0.0);
    voidVolume.values.push_back(geom.pores[pore].voidVolume);
    volume.values.push_back(geom.pores[pore].volume);
    image.values.push_back(isImage ? 1.0 : 0.0);
    return static_cast<std::int64_t>(m.points.size() - 1);
  };
  for (std::size_t i = 0; i < np; ++i)
    addPoint(geom.pores[i].centre, i, 0.0, false);

  const dem::Vec3 length = box.size();
  MeshField g{"conductance", "m^3/(Pa s)", 1, {}}, q{"flow_rate", "m^3/s", 1, {}},
      u{"velocity", "m/s", 1, {}}, area{"fluid_area", "m^2", 1, {}}, len{"length", "m", 1, {}},
      dir{"direction", "1", 3, {}}, window{"window", "1", 1, {}};
  for (std::size_t t = 0; t < nt; ++t) {
    const dempnm::Throat& th = tess.throats[t];
    std::int64_t b = th.pore[1];
    dem::Vec3 to = geom.pores[th.pore[1]].centre;
    if (th.shift != std::array<int, 3>{0, 0, 0}) {
      for (int a = 0; a < 3; ++a)
        to[a] += th.shift[a] * length[a];
      const double jump = periodic[axis] ? -th.shift[axis] * net.pressureDrop() : 0.0;
      b = addPoint(to, th.pore[1], jump, true);
    }
    m.lines.push_back({th.pore[0], b});
    const double flow = solved ? flux[t] : 0.0;
    const double fluidArea = geom.throats[t].fluidArea;
    const int w = merged.windowOf[t];
    g.values.push_back(w >= 0 ? laws[w].conductance : 0.0);
    window.values.push_back(w);
    q.values.push_back(flow);
    u.values.push_back(fluidArea > 0.0 ? flow / fluidArea : 0.0);
    area.values.push_back(fluidArea);
    len.values.push_back(geom.throats[t].length);
    dem::Vec3 d = to - geom.pores[th.pore[0]].centre;
    const double n = dem::norm(d);
    const double sign = flow < 0.0 ? -1.0 : 1.0;
    d = n > 0.0 ? d * (sign / n) : dem::Vec3{};
    dir.values.insert(dir.values.end(), {d.x, d.y, d.z});
  }
  m.pointFields = {std::move(p), std::move(voidVolume), std::move(volume), std::move(image)};
  m.lineFields = {std::move(g),   std::move(q),   std::move(u),     std::move(area),
                  std::move(len), std::move(dir), std::move(window)};
  return m;
}

LineMesh networkMesh(const dempnm::PnmFluidModel& model) {
  if (!model.network())
    throw std::logic_error("network view: the pore network is built at the first fluid exchange");
  return networkMesh(*model.network(), model.config().box, model.config().periodic, 2);
}

} // namespace harness
