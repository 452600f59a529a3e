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

  const std::vector<Link>& wallLinks() const { return wallLinks_; }
  const std::vector<Link>& particleLinks() const { return particleLinks_; }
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
  void buildParticleLinks(std::span<const LatticeSphere> spheres, BoundaryLaw law);
  void keepShellOnly(std::span<const LatticeSphere> spheres);
  void restoreFullCellList();
  void sortParticleCellsByRow();
  dem::Vec3 unwrappedArm(std::uint32_t cell, const LatticeSphere& s) const;
  double shellDepth() const;

  GridShape shape_;
  std::array<bool, 3> periodic_;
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
};

} // namespace lbm
