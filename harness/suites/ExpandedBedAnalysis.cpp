// ExpandedBedAnalysis.cpp: bed height and porosity, contacts, the pore graph and its shortest
// paths, the pore-pressure profile (design in ExpandedBedAnalysis.hpp).
#include "harness/suites/ExpandedBedAnalysis.hpp"

#include "dempnm/FlowNetwork.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

namespace harness::expanded_bed {

BedState bedState(const dem::Packing& p, double floorZ) {
  if (p.size() == 0)
    throw std::invalid_argument("bedState: no particles");
  std::vector<double> top(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    top[i] = p.centre[i].z + p.radius[i] - floorZ;
  std::vector<double> sorted = top;
  const std::size_t k = std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * sorted.size()));
  std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
  BedState s;
  s.height = sorted[k];
  const dem::Vec3 size = p.box.size();
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (top[i] <= s.height)
      solid += 4.0 / 3.0 * M_PI * p.radius[i] * p.radius[i] * p.radius[i];
  s.porosity = 1.0 - solid / (size.x * size.y * s.height);
  return s;
}

ContactStatistics contactStatistics(const dem::Packing& p, double youngModulus, double poissonRatio) {
  ContactStatistics s;
  const dem::Vec3 l = p.box.size();
  const double eStar = youngModulus / (2.0 * (1.0 - poissonRatio * poissonRatio));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      dem::Vec3 d = p.centre[j] - p.centre[i];
      for (int a = 0; a < 3; ++a)
        if (p.periodic[a])
          d[a] -= l[a] * std::round(d[a] / l[a]);
      const double reach = p.radius[i] + p.radius[j];
      const double dist2 = dem::norm2(d);
      if (dist2 >= reach * reach)
        continue;
      const double delta = reach - std::sqrt(dist2);
      const double rStar = p.radius[i] * p.radius[j] / reach;
      // Hertz normal elastic force (Hertz 1882): F = (4/3) E* sqrt(R*) delta^{3/2}.
      s.contacts.push_back({static_cast<int>(i), static_cast<int>(j),
                            4.0 / 3.0 * eStar * std::sqrt(rStar) * std::pow(delta, 1.5)});
    }
  if (p.size() > 0)
    s.coordination = 2.0 * static_cast<double>(s.contacts.size()) / static_cast<double>(p.size());
  for (const Contact& c : s.contacts) {
    s.meanForce += c.force / static_cast<double>(s.contacts.size());
    s.maxForce = std::max(s.maxForce, c.force);
  }
  for (const Contact& c : s.contacts)
    if (c.force > 2.0 * s.meanForce)
      s.strongShare += 1.0 / static_cast<double>(s.contacts.size());
  return s;
}

PoreGraph poreGraph(const dempnm::FlowNetwork& network) {
  const dempnm::Tessellation& tess = network.tessellation();
  const dempnm::NetworkGeometry& geom = network.geometry();
  PoreGraph g;
  g.centre.resize(tess.pores.size());
  g.adj.resize(tess.pores.size());
  g.inlet.assign(tess.pores.size(), 0);
  const int inletFace = dempnm::faceId(2, 0);
  for (std::size_t i = 0; i < tess.pores.size(); ++i) {
    g.centre[i] = geom.pores[i].centre;
    for (int s : tess.pores[i].site)
      if (tess.sites[s].face == inletFace)
        g.inlet[i] = 1;
  }
  for (std::size_t t = 0; t < tess.throats.size(); ++t) {
    const auto [a, b] = tess.throats[t].pore;
    const double len = geom.throats[t].length;
    g.adj[a].emplace_back(b, len);
    g.adj[b].emplace_back(a, len);
  }
  return g;
}

namespace {

PorePath makePath(const PoreGraph& g, std::vector<int> pores, double length) {
  PorePath p;
  p.length = length;
  if (pores.size() >= 2) {
    const double rise = g.centre[pores.back()].z - g.centre[pores.front()].z;
    p.tortuosity = rise > 0.0 ? length / rise : 0.0;
  }
  p.pores = std::move(pores);
  return p;
}

} // namespace

PorePath dijkstraToTop(const PoreGraph& g, const std::vector<int>& sources, double zTop) {
  const std::size_t n = g.centre.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> from(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int s : sources) {
    dist[s] = 0.0;
    queue.emplace(0.0, s);
  }
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u])
      continue;
    if (g.centre[u].z >= zTop) { // the first top pore settled is the nearest
      std::vector<int> pores;
      for (int v = u; v >= 0; v = from[v])
        pores.push_back(v);
      std::reverse(pores.begin(), pores.end());
      return makePath(g, std::move(pores), d);
    }
    for (const auto& [v, w] : g.adj[u])
      if (d + w < dist[v]) {
        dist[v] = d + w;
        from[v] = u;
        queue.emplace(dist[v], v);
      }
  }
  return {};
}

PorePath depthFirstToTop(const PoreGraph& g, const std::vector<int>& sources, double zTop) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> bestPath, path;
  std::vector<char> onPath(g.centre.size(), 0);
  std::function<void(int, double)> visit = [&](int u, double length) {
    if (length >= best)
      return;
    path.push_back(u);
    onPath[u] = 1;
    if (g.centre[u].z >= zTop) {
      best = length;
      bestPath = path;
    } else {
      for (const auto& [v, w] : g.adj[u])
        if (!onPath[v])
          visit(v, length + w);
    }
    onPath[u] = 0;
    path.pop_back();
  };
  for (int s : sources)
    visit(s, 0.0);
  if (bestPath.empty())
    return {};
  return makePath(g, bestPath, best);
}

std::vector<PorePath> shortestPathsByWidth(const PoreGraph& g, double xLo, double xHi, int bins,
                                           double zTop) {
  std::vector<std::vector<int>> sources(bins);
  for (std::size_t i = 0; i < g.centre.size(); ++i)
    if (g.inlet[i]) {
      const int b = static_cast<int>((g.centre[i].x - xLo) / (xHi - xLo) * bins);
      sources[std::clamp(b, 0, bins - 1)].push_back(static_cast<int>(i));
    }
  std::vector<PorePath> out;
  for (const auto& s : sources)
    if (!s.empty()) {
      PorePath p = dijkstraToTop(g, s, zTop);
      if (!p.pores.empty())
        out.push_back(std::move(p));
    }
  return out;
}

PressureProfile pressureProfile(dempnm::FlowNetwork& network, double superficialVelocity, double bedHeight) {
  // Viscous law: U is proportional to dP without pore-volume sources, so one probe solve gives dP.
  network.solve(1.0);
  const double unit = network.superficialVelocity();
  if (!(unit > 0.0))
    throw std::runtime_error("pressureProfile: no flow through the network at dP = 1 Pa");
  PressureProfile out;
  out.pressureDrop = superficialVelocity / unit;
  network.solve(out.pressureDrop);
  const auto& pressure = network.porePressure();
  const auto& geom = network.geometry();
  for (std::size_t i = 0; i < pressure.size(); ++i) {
    const double z = geom.pores[i].centre.z;
    if (z >= 0.0 && z <= bedHeight && std::isfinite(pressure[i])) {
      out.height.push_back(z);
      out.pressure.push_back(pressure[i]);
    }
  }
  const double n = static_cast<double>(out.height.size());
  if (n < 3)
    return out;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < out.height.size(); ++i) {
    sx += out.height[i];
    sy += out.pressure[i];
    sxx += out.height[i] * out.height[i];
    sxy += out.height[i] * out.pressure[i];
  }
  out.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  out.intercept = (sy - out.slope * sx) / n;
  double res = 0.0, tot = 0.0, upper = 0.0;
  int upperCount = 0;
  for (std::size_t i = 0; i < out.height.size(); ++i) {
    const double e = out.pressure[i] - (out.slope * out.height[i] + out.intercept);
    res += e * e;
    tot += (out.pressure[i] - sy / n) * (out.pressure[i] - sy / n);
    if (out.height[i] > 0.5 * bedHeight) {
      upper += e * e;
      ++upperCount;
    }
  }
  out.rSquared = tot > 0.0 ? 1.0 - res / tot : 0.0;
  out.upperRms = upperCount > 0 ? std::sqrt(upper / upperCount) : 0.0;
  return out;
}

} // namespace harness::expanded_bed
