// Mapping: the lattice geometry. Which cells are fluid, wall, open boundary or covered by which
// particle, and the compact list of bounce-back links built from it.
//
// Cell owner codes: Fluid (-1), Wall (-2, static no-slip layer), Open (-3, inlet/outlet plane
// overwritten each step), or a particle index >= 0. A node is covered by a sphere when its
// centre lies strictly inside it (|x - X| < a); touching spheres may share no node.
//
// Links are built at mapping time, never tested per cell in the stream kernel: a link joins a
// fluid node x_f to a solid node x_s = x_f + c_i. It stores the fraction q in (0, 1] of the link
// that lies in fluid (the wall crossing x_w = x_f + q c_i; q = 1/2 for walls and for the Ladd
// law), the owning particle, the unwrapped offset of x_w from the particle centre (for the wall
// velocity and the torque, correct across periodic boundaries) and, for Bouzidi with q < 1/2,
// the second fluid node x_f - c_i (or noSecond, which selects the Ladd fallback).
#pragma once

#include "dem/Vec3.hpp"
#include "lbm/Permeability.hpp"
#include "lbm/StreamCollide.hpp"
#include "lbm/SurfaceLinks.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace lbm {

// A sphere in lattice units: node (i, j, k) sits at lattice position (i, j, k).
struct LatticeSphere {
  dem::Vec3 centre;
  double radius = 0.0;
  dem::Vec3 velocity;        // lu per step
  dem::Vec3 angularVelocity; // rad per step
};

struct Link {
  static constexpr std::uint32_t noSecond = 0xffffffffu;
  std::uint32_t fluid = 0;         // cell index of x_f
  std::uint32_t solid = 0;         // cell index of x_s = x_f + c_i
  std::uint32_t second = noSecond; // cell index of x_f - c_i (Bouzidi, q < 1/2)
  std::int32_t owner = -2;         // particle index, or Wall
  std::uint8_t dir = 0;            // i, pointing from x_f into the solid
  float q = 0.5f;
  dem::Vec3 arm; // x_w - X_p, unwrapped (particle links only)
};

// How moving spheres are re-mapped each step (SolverConfig::mapping):
//   Surface: only the nodes that can have changed side are tested (a band under and over each
//            surface, sorted by distance to it), the compact per-sphere link lists are edited
//            around the nodes that changed (MappingSurface.cpp); the bounce-back recomputes q.
//   Shell:   the shells of depth ~3 cells are re-scanned and every link rebuilt
//            (MappingIncremental.cpp; the default before issue 13's second session).
//   Full:    every sphere re-covered and every link rebuilt (mapParticles), the reference.
// All three give the same owners, covered and uncovered cells (in cell order) and the same set of
// links with the same fields (tests LbmIncrementalMapping.*).
enum class MappingScheme { Surface, Shell, Full };

// A slab of the z axis (lbm/Decomposition.hpp): local plane k is global plane offset + k of a z
// axis of `period` planes (period 0: the global axis is not periodic, so planes off it are not
// covered), and only the fluid cells of the local planes [linkLo, linkHi) get links (the halo
// planes' cells are updated only to be overwritten). Inactive (period < 0): the plain lattice.
struct ZWindow {
  int offset = 0;
  int period = -1;
  int linkLo = 0, linkHi = 0;
  bool active() const { return period >= 0; }
};

class Geometry {
public:
  static constexpr std::int32_t Fluid = -1;
  static constexpr std::int32_t Wall = -2;
  static constexpr std::int32_t Open = -3;

  Geometry(const GridShape& shape, std::array<bool, 3> periodic);

  const GridShape& shape() const { return shape_; }
  std::int32_t owner(std::size_t cell) const { return owner_[cell]; }
  const std::vector<std::int32_t>& owners() const { return owner_; }
  bool periodic(int axis) const { return periodic_[axis]; }

  // Slab decomposition: set before the static cells and the first mapParticles call; mapParticles
  // (the Full scheme) is the only one that honours it.
  void setZWindow(const ZWindow& window) { zWindow_ = window; }
  const ZWindow& zWindow() const { return zWindow_; }

  // Static cells, set before the first mapParticles call.
  void setStatic(int x, int y, int z, std::int32_t code);
  // Rebuild the wall links (call after the static cells are final).
  void buildWallLinks();

  // Map the spheres (replacing the previous particle cells) and rebuild the particle links.
  // Fills `covered` (cells that were fluid and are now solid, with the covering particle) and
  // `uncovered` (cells that were solid and are now fluid, with the particle that left them).
  void mapParticles(std::span<const LatticeSphere> spheres, BoundaryLaw law);
  // The same result as mapParticles, cell for cell and link for link (test LbmIncrementalMapping.*),
  // revisiting only a shell under each sphere's surface when every sphere moved by less than one
  // cell since the last call (MappingIncremental.cpp); otherwise it calls mapParticles.
  void updateParticles(std::span<const LatticeSphere> spheres, BoundaryLaw law);
  // Calls of updateParticles that mapped in full and that updated the shells only.
  std::pair<std::size_t, std::size_t> mappingCounts() const { return {fullMaps_, shellMaps_}; }

  // Surface scheme: the first call (or one after the spheres changed in number or radius, or moved
  // by a cell or more in one call) maps in full; the others test only the nodes near each surface
  // and edit the link lists (MappingSurface.cpp).
  void trackParticles(std::span<const LatticeSphere> spheres, BoundaryLaw law);
  // The Surface scheme's full map (as a first trackParticles call).
  void mapSurfaceInFull(std::span<const LatticeSphere> spheres, BoundaryLaw law);
  // Calls of trackParticles that mapped in full and that tracked the surfaces.
  std::pair<std::size_t, std::size_t> trackingCounts() const { return {surfaceFullMaps_, surfaceTracks_}; }
  // Surface scheme: per sphere, its links (compact, in no particular order), and the spheres they
  // were built for (the last mapping).
  bool surfaceLinksValid() const { return surfaceValid_; }
  const std::vector<std::vector<SurfaceLink>>& surfaceLinks() const { return surface_; }
  const std::vector<LatticeSphere>& mappedSpheres() const { return mapped_; }

  const std::vector<Link>& wallLinks() const { return wallLinks_; }
  // The particle links (q, wall point, second node) of the last mapping; under the Surface scheme
  // they are computed from the compact lists on demand, grouped by sphere.
  const std::vector<Link>& particleLinks() const;
  std::size_t particleLinkCount() const;
  // One compact link as a Link, for sphere s and the given law: the arithmetic of the full map.
  Link expandLink(const SurfaceLink& l, std::int32_t owner, const LatticeSphere& s, BoundaryLaw law) const;
  // Per cell, bit i set when a particle link (x_f = this cell, i) exists (rebuilt with the links).
  std::uint32_t particleLinkDirections(std::size_t cell) const { return linkDirections_[cell]; }
  struct Change {
    std::uint32_t cell;
    std::int32_t particle;
    dem::Vec3 arm; // node position - particle centre, unwrapped
  };
  const std::vector<Change>& covered() const { return covered_; }
  const std::vector<Change>& uncovered() const { return uncovered_; }
  std::size_t fluidCellCount() const;

  // Neighbour of (x, y, z) along c_i with periodic wrap; false if it leaves a non-periodic axis.
  bool neighbour(int x, int y, int z, int i, std::uint32_t& cell) const;

private:
  void mapCells(std::span<const LatticeSphere> spheres);
  void buildSurfaceState(std::span<const LatticeSphere> spheres, BoundaryLaw law);
  void buildBand(std::size_t p, const LatticeSphere& s);
  void buildNearLists(std::span<const LatticeSphere> spheres);
  SurfaceLink makeLink(std::uint32_t solid, std::uint32_t fluid, int i) const;
  void buildParticleLinks(std::span<const LatticeSphere> spheres, BoundaryLaw law);
  void keepShellOnly(std::span<const LatticeSphere> spheres);
  void restoreFullCellList();
  void sortParticleCellsByRow();
  dem::Vec3 unwrappedArm(std::uint32_t cell, const LatticeSphere& s) const;
  double shellDepth() const;

  // The fluid cell c gets links (always, unless a slab window restricts the planes).
  bool linksFrom(std::size_t c) const {
    if (!zWindow_.active())
      return true;
    const std::size_t plane = static_cast<std::size_t>(shape_.sx) * shape_.ny;
    return c >= plane * zWindow_.linkLo && c < plane * zWindow_.linkHi;
  }

  GridShape shape_;
  std::array<bool, 3> periodic_;
  ZWindow zWindow_;
  std::vector<std::int32_t> owner_;
  std::vector<std::int32_t> staticOwner_;
  std::vector<std::uint32_t> particleCells_;
  std::vector<dem::Vec3> particleArms_;         // per particle cell, node - centre (unwrapped)
  std::vector<std::array<int, 3>> particleXyz_; // per particle cell, its (wrapped) node
  std::vector<std::uint8_t> wasParticle_;       // lattice-sized scratch: held by a particle before
  std::array<std::ptrdiff_t, 19> offset_{};     // index offset of the neighbour along c_i
  std::vector<std::uint32_t> sortedCells_;      // scratch of the row sort
  std::vector<dem::Vec3> sortedArms_;
  std::vector<std::array<int, 3>> sortedXyz_;
  std::vector<std::uint32_t> linkMask_;
  std::vector<std::uint32_t> linkDirections_; // lattice-sized, see particleLinkDirections // scratch: per
                                              // particle cell, directions with a link
  std::vector<Link> wallLinks_, particleLinks_;
  // Incremental mapping: the spheres of the last mapping and the overlap margin of its shells;
  // particleCells_ then holds only the shell cells (the deeper ones keep their owner untouched).
  std::vector<LatticeSphere> mapped_;
  double overlapMargin_ = -1.0; // < 0: particleCells_ holds every particle cell
  std::size_t fullMaps_ = 0, shellMaps_ = 0;
  std::vector<Change> covered_, uncovered_;
  // Surface scheme (MappingSurface.cpp). band_[p]: the nodes within kBand of sphere p's surface at
  // bandCentre_[p], by increasing distance gap = | |x - X| - r | to it; near_[p]: the spheres that
  // can share a node with p while none moved by kSkin since nearCentre_.
  struct BandNode {
    float gap;
    std::uint32_t cell;
    std::uint16_t w[3];
  };
  bool surfaceValid_ = false;
  bool cellsStale_ = false; // particleCells_ lags the owners (after trackParticles)
  BoundaryLaw law_ = BoundaryLaw::Bouzidi;
  std::vector<std::vector<SurfaceLink>> surface_;
  std::vector<std::vector<BandNode>> band_;
  std::vector<dem::Vec3> bandCentre_, nearCentre_;
  std::vector<std::vector<std::uint32_t>> near_;
  std::size_t surfaceFullMaps_ = 0, surfaceTracks_ = 0;
  mutable std::vector<Link> expanded_; // particleLinks() under the Surface scheme
  mutable bool expandedValid_ = false;
};

// Covered and uncovered cells are listed in cell order by every scheme.
void sortChangesByCell(std::vector<Geometry::Change>& changes);

} // namespace lbm
