// NeighbourList: the cell sort and the half-stencil pair list (design in NeighbourList.hpp).
#include "dem/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

PeriodicBox::PeriodicBox(const Box& box, std::array<bool, 3> periodicAxes)
    : lo(box.lo), length(box.size()), periodic(periodicAxes) {
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c)
        imageShift[static_cast<std::size_t>((a + 1) * 9 + (b + 1) * 3 + (c + 1))] =
            Vec3{a * length.x, b * length.y, c * length.z};
}

NeighbourList::NeighbourList(const PeriodicBox& box, double cutoff, double skin)
    : box_(box), cutoff_(cutoff), skin_(skin) {}

void NeighbourList::rebuild(ParticleStore& store, bool withPairs) {
  sortByCell(store);
  if (withPairs)
    listPairs(store);
  positionsAtBuild_ = store.position;
  maxDisplacement2_ = 0.0;
  ++builds_;
}

// Wraps positions into the periodic box, bins particles into cells and reorders the store by cell
// (counting sort). Leaves cellStart_ for listPairs and order_ = old slot of new slot.
void NeighbourList::sortByCell(ParticleStore& store) {
  const std::size_t n = store.size();
  std::vector<Vec3>& x = store.position;
  for (std::size_t i = 0; i < n; ++i)
    box_.wrap(x[i]);
  // Grid: the periodic box on periodic axes, the particles' bounding box on the others.
  Vec3 gLo = box_.lo, gHi = box_.lo + box_.length;
  for (int k = 0; k < 3; ++k) {
    if (box_.periodic[k])
      continue;
    double a = std::numeric_limits<double>::infinity(), b = -a;
    for (std::size_t i = 0; i < n; ++i) {
      a = std::min(a, x[i][k]);
      b = std::max(b, x[i][k]);
    }
    gLo[k] = a;
    gHi[k] = b;
  }
  for (int k = 0; k < 3; ++k) {
    const double extent = gHi[k] - gLo[k];
    cells_[k] = std::max(1, static_cast<int>(extent / cutoff_));
    // Bound the grid for sparse scenes: at most ~ 2 n^(1/3) + 1 cells per wall-bounded axis beyond need.
    if (!box_.periodic[k])
      cells_[k] = std::min(cells_[k], 4 * static_cast<int>(std::cbrt(double(n))) + 4);
    cellEdge_[k] = extent > 0.0 ? extent / cells_[k] : cutoff_;
  }
  gridLo_ = gLo;
  const std::size_t nCells = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
  cellOf_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>((x[i][k] - gridLo_[k]) / cellEdge_[k]), 0, cells_[k] - 1);
    cellOf_[i] = (c[0] * cells_[1] + c[1]) * cells_[2] + c[2];
  }
  cellStart_.assign(nCells + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    ++cellStart_[static_cast<std::size_t>(cellOf_[i]) + 1];
  for (std::size_t c = 0; c < nCells; ++c)
    cellStart_[c + 1] += cellStart_[c];
  order_.resize(n);
  cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order_[static_cast<std::size_t>(cursor_[static_cast<std::size_t>(cellOf_[i])]++)] = static_cast<int>(i);
  store.reorder(order_);
}

void NeighbourList::listPairs(const ParticleStore& store) {
  const std::size_t n = store.size();
  const std::vector<Vec3>& x = store.position;
  const std::vector<double>& invMass = store.inverseMass;
  std::swap(start_, previousStart_);
  std::swap(neighbour_, previousNeighbour_);
  start_.assign(n + 1, 0);
  neighbour_.clear();
  imageCode_.clear();
  const double cut2 = cutoff_ * cutoff_;
  // Half stencil: own cell (j > i) plus 13 of the 26 neighbours.
  static constexpr int stencil[13][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                                         {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                                         {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
  // Cells in order; particles are sorted by cell, so cell c holds slots [cellStart_[c], cellStart_[c+1]).
  struct Neighbour {
    int first, last;
    Vec3 shift;
    std::uint8_t code;
  };
  std::array<Neighbour, 13> around{};
  for (int cx = 0; cx < cells_[0]; ++cx)
    for (int cy = 0; cy < cells_[1]; ++cy)
      for (int cz = 0; cz < cells_[2]; ++cz) {
        const std::size_t c = static_cast<std::size_t>((cx * cells_[1] + cy) * cells_[2] + cz);
        const int first = cellStart_[c], last = cellStart_[c + 1];
        if (first == last)
          continue;
        int count = 0;
        for (const auto& s : stencil) {
          int q[3] = {cx + s[0], cy + s[1], cz + s[2]};
          int code[3] = {1, 1, 1};
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            if (q[k] < 0 || q[k] >= cells_[k]) {
              if (!box_.periodic[k]) {
                inside = false;
                break;
              }
              // Neighbour across the periodic face: its image sits one box length away.
              code[k] = q[k] < 0 ? 0 : 2;
              q[k] = q[k] < 0 ? q[k] + cells_[k] : q[k] - cells_[k];
            }
          }
          if (!inside)
            continue;
          const std::size_t qc = static_cast<std::size_t>((q[0] * cells_[1] + q[1]) * cells_[2] + q[2]);
          if (cellStart_[qc] == cellStart_[qc + 1])
            continue;
          const std::uint8_t sc = static_cast<std::uint8_t>(code[0] * 9 + code[1] * 3 + code[2]);
          around[static_cast<std::size_t>(count++)] = {cellStart_[qc], cellStart_[qc + 1],
                                                       box_.imageShift[sc], sc};
        }
        for (int i = first; i < last; ++i) {
          const std::size_t iu = static_cast<std::size_t>(i);
          const Vec3 xi = x[iu];
          const bool iFixed = invMass[iu] == 0.0;
          for (int j = i + 1; j < last; ++j) {
            const std::size_t ju = static_cast<std::size_t>(j);
            if (norm2(x[ju] - xi) < cut2 && !(iFixed && invMass[ju] == 0.0)) {
              neighbour_.push_back(static_cast<std::uint32_t>(j));
              imageCode_.push_back(PeriodicBox::kNoShift);
            }
          }
          for (int a = 0; a < count; ++a) {
            const Neighbour& nb = around[static_cast<std::size_t>(a)];
            const Vec3 xis = xi - nb.shift;
            for (int j = nb.first; j < nb.last; ++j) {
              const std::size_t ju = static_cast<std::size_t>(j);
              if (norm2(x[ju] - xis) < cut2 && !(iFixed && invMass[ju] == 0.0)) {
                neighbour_.push_back(static_cast<std::uint32_t>(j));
                imageCode_.push_back(nb.code);
              }
            }
          }
          start_[iu + 1] = static_cast<std::uint32_t>(neighbour_.size());
        }
      }
}

} // namespace dem
