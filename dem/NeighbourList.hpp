// NeighbourList: the broad phase of the DEM engine. Linked cells of edge >= cutoff (2 R_max + van
// der Waals cut-off + Verlet skin), a counting sort of the particle store by cell, and a half list
// (each pair once: own cell with j > i plus a 13-cell half stencil) in CSR form. Each entry carries
// the code of the periodic image of j it refers to (one of the 27 shifts of PeriodicBox).
// Positions are wrapped into the box only at a build, so the image codes stay valid until the next
// one; a build is due when a particle has moved more than half the skin since the last.
// Pairs of two fixed particles are not listed (they never interact).
// The list of the previous build and the slot permutation of the last sort are kept, so that the
// contact kernel can carry the contact history over (dem/ContactKernel.hpp). The engine's other
// parts: dem/ParticleStore.hpp.
#pragma once

#include "dem/Packing.hpp"
#include "dem/ParticleStore.hpp"
#include "dem/Vec3.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dem {

// The domain box with its periodic axes and the shift vectors of the 27 periodic images.
struct PeriodicBox {
  PeriodicBox(const Box& box, std::array<bool, 3> periodicAxes);
  // Wraps p into [lo, lo + length) along the periodic axes.
  void wrap(Vec3& p) const {
    for (int k = 0; k < 3; ++k)
      if (periodic[k])
        p[k] -= length[k] * std::floor((p[k] - lo[k]) / length[k]);
  }

  Vec3 lo, length;
  std::array<bool, 3> periodic{};
  // imageShift[(a + 1) * 9 + (b + 1) * 3 + (c + 1)] = (a L_x, b L_y, c L_z); code 13: no shift.
  std::array<Vec3, 27> imageShift{};
  static constexpr std::uint8_t kNoShift = 13;
};

class NeighbourList {
public:
  // cutoff: the largest centre distance at which two particles can interact, plus the skin (m).
  NeighbourList(const PeriodicBox& box, double cutoff, double skin);

  // Wraps the positions, sorts the store by cell (ParticleStore::reorder) and, if listPairs, builds
  // the pair list. Resets the displacement since the build.
  void rebuild(ParticleStore& store, bool listPairs);
  // True before the first build and when a particle has moved more than half the skin since the last.
  bool rebuildDue() const { return builds_ == 0 || 4.0 * maxDisplacement2_ > skin_ * skin_; }
  // The integrator reports the largest squared displacement since the build after each drift.
  void noteDisplacement(double maxSquaredDisplacement) {
    maxDisplacement2_ = std::max(maxDisplacement2_, maxSquaredDisplacement);
  }
  const Vec3* positionsAtBuild() const { return positionsAtBuild_.data(); }
  std::size_t builds() const { return builds_; }

  const PeriodicBox& box() const { return box_; }
  // CSR: the entries of slot i are [start()[i], start()[i + 1]), neighbour()[k] the slot of j,
  // imageCode()[k] the periodic image of j (PeriodicBox::imageShift).
  const std::vector<std::uint32_t>& start() const { return start_; }
  const std::vector<std::uint32_t>& neighbour() const { return neighbour_; }
  const std::vector<std::uint8_t>& imageCode() const { return imageCode_; }
  std::size_t entries() const { return neighbour_.size(); }
  // The list of the build before (in the slots of that build) and the permutation of the last
  // sort: new slot i was old slot oldSlot()[i].
  const std::vector<std::uint32_t>& previousStart() const { return previousStart_; }
  const std::vector<std::uint32_t>& previousNeighbour() const { return previousNeighbour_; }
  const std::vector<int>& oldSlot() const { return order_; }

private:
  void sortByCell(ParticleStore& store);
  void listPairs(const ParticleStore& store);

  PeriodicBox box_;
  double cutoff_ = 0.0, skin_ = 0.0;
  std::array<int, 3> cells_{1, 1, 1};
  Vec3 gridLo_, cellEdge_;
  std::vector<int> cellOf_, cellStart_, order_, cursor_;
  std::vector<std::uint32_t> start_, neighbour_, previousStart_, previousNeighbour_;
  std::vector<std::uint8_t> imageCode_;
  std::vector<Vec3> positionsAtBuild_;
  double maxDisplacement2_ = 0.0;
  std::size_t builds_ = 0;
};

} // namespace dem
