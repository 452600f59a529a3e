// StreamCollide: the D3Q19 pull stream-collide sweep, the hot loop of the solver.
//
// Storage is two-lattice structure-of-arrays (PdfField): population i of cell (x, y, z) is
// pop(i)[x + sx (y + ny z)], with the row stride sx padded to a whole number of 64-byte lines
// and each population array offset by an odd number of lines (no power-of-two aliasing between
// the 19 arrays). A lattice holds post-collision populations; one sweep pulls f_i(x - c_i) from
// the source lattice, collides and writes the destination. Every axis wraps (periodic) inside
// the sweep; walls, particles and open boundaries are imposed around it (Solver.hpp).
//
// Kernel variants (all produce identical results, as do the in-place ones of InPlaceStream.hpp;
// measured in bench/lbm_bench.cpp, figures in docs/lbm.md, 'Kernel variants'):
//   Direct: per cell pull 19 values, collide, write 19 values (38 concurrent memory streams).
//   Split:  per chunk of rows, (1) copy each population's shifted source rows into a thread-local
//           buffer one population at a time, (2) collide in the buffer (cache resident), (3) write
//           the buffer back one population at a time with non-temporal stores. At most two
//           memory streams are live at any time, which keeps the hardware prefetchers effective.
//   Fused:  (1)+(2) in one pass reading 19 source streams into the buffer, then (3).
//   SplitPrefetch: Split, with the collision loop of chunk c issuing software prefetches (to L2)
//           of the source lines chunk c + 1 will copy, so the reads overlap the arithmetic.
// Collision (TRT/BGK), forcing (none/uniform Guo) and precision are compile-time policies.
#pragma once

#include "lbm/D3Q19.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <immintrin.h>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace lbm {

// Direct .. SplitPrefetch: two lattices (this file); InPlace, InPlacePrefetch: one lattice, the AA
// pattern of InPlaceStream.hpp (Split with ordinary stores, without and with the prefetch).
enum class KernelVariant { Direct, Split, Fused, SplitPrefetch, InPlace, InPlacePrefetch };
constexpr bool isInPlace(KernelVariant v) {
  return v == KernelVariant::InPlace || v == KernelVariant::InPlacePrefetch;
}

struct AlignedFree {
  void operator()(void* p) const { std::free(p); }
};

template <class Real_T> std::unique_ptr<Real_T[], AlignedFree> allocateAligned(std::size_t n) {
  const std::size_t bytes = ((n * sizeof(Real_T) + 63) / 64) * 64;
  void* p = std::aligned_alloc(64, bytes);
  if (!p)
    throw std::bad_alloc();
  return std::unique_ptr<Real_T[], AlignedFree>(static_cast<Real_T*>(p));
}

// Lattices smaller than this run their loops on one thread: an OpenMP barrier per step costs
// more than the work there, and far more when the cores are shared (a descheduled thread holds
// the barrier for a scheduler time slice).
inline constexpr std::size_t parallelCells = std::size_t(1) << 17;

// Grid dimensions and index arithmetic; x is the fastest index.
struct GridShape {
  int nx = 0, ny = 0, nz = 0;
  int sx = 0;                // padded row stride (elements)
  std::size_t cells = 0;     // sx * ny * nz, including row padding
  std::size_t popStride = 0; // elements between population arrays

  static GridShape make(int nx, int ny, int nz, std::size_t realBytes) {
    GridShape g;
    g.nx = nx;
    g.ny = ny;
    g.nz = nz;
    const int perLine = static_cast<int>(64 / realBytes);
    g.sx = ((nx + perLine - 1) / perLine) * perLine;
    g.cells = static_cast<std::size_t>(g.sx) * ny * nz;
    // Round to 4 KiB and add 9 cache lines, so consecutive population arrays start 576 B apart
    // modulo 4 KiB rather than on the same cache sets.
    const std::size_t perPage = 4096 / realBytes;
    g.popStride = ((g.cells + perPage - 1) / perPage) * perPage + 9 * perLine;
    return g;
  }
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(sx) * (y + static_cast<std::size_t>(ny) * z);
  }
  std::size_t fluidCells() const { return static_cast<std::size_t>(nx) * ny * nz; }
};

template <class Real_T> class PdfField {
public:
  PdfField() = default;
  explicit PdfField(const GridShape& g) : shape_(g), data_(allocateAligned<Real_T>(g.popStride * d3q19::Q)) {
    // First touch with the sweep's static schedule over z planes.
    const std::size_t plane = static_cast<std::size_t>(g.sx) * g.ny;
#pragma omp parallel for schedule(static) if (g.cells >= parallelCells)
    for (int z = 0; z < g.nz; ++z)
      for (int i = 0; i < d3q19::Q; ++i)
        std::fill_n(pop(i) + plane * z, plane, Real_T(d3q19::w[i]));
  }
  Real_T* pop(int i) {
    return data_.get() + shape_.popStride * i;
  }
  const Real_T* pop(int i) const {
    return data_.get() + shape_.popStride * i;
  }
  const GridShape& shape() const {
    return shape_;
  }

private:
  GridShape shape_;
  std::unique_ptr<Real_T[], AlignedFree> data_;
};

// TRT (Ginzburg, Verhaeghe, d'Humieres 2008): omegaPlus relaxes the symmetric part and sets
// nu = cs2 (1/omegaPlus - 1/2); omegaMinus relaxes the antisymmetric part and is fixed by the
// magic parameter Lambda = (1/omegaPlus - 1/2)(1/omegaMinus - 1/2) (physics.md 5.2).
template <class Real_T> struct TrtCollision {
  Real_T omegaPlus, omegaMinus;
  static TrtCollision fromTau(double tau, double magic) {
    const double lp = tau - 0.5;
    const double lm = magic / lp;
    return {Real_T(1.0 / tau), Real_T(1.0 / (lm + 0.5))};
  }
};
// BGK (Bhatnagar, Gross, Krook 1954; Qian et al. 1992): one rate 1/tau for all moments.
template <class Real_T> struct BgkCollision {
  Real_T omegaPlus, omegaMinus; // equal
  static BgkCollision fromTau(double tau, double) { return {Real_T(1.0 / tau), Real_T(1.0 / tau)}; }
};

struct NoForce {};
// Uniform body-force density g (lu) with the Guo, Zheng and Shi 2002 forcing term (physics.md
// 5.5), split into its symmetric and antisymmetric parts for TRT.
template <class Real_T> struct UniformForce { Real_T gx, gy, gz; };

// SIMD pack of W cells (GCC/Clang vector extension); the collision is written once for V = a
// scalar (one cell) or V = Pack<Real_T> (W cells), with scalar constants broadcast.
template <class Real_T> struct PackOf {
  static constexpr int width = static_cast<int>(64 / sizeof(Real_T));
  typedef Real_T type __attribute__((vector_size(64)));
};
template <class Real_T> using Pack = typename PackOf<Real_T>::type;
template <class Real_T> inline Pack<Real_T> loadPack(const Real_T* p) {
  Pack<Real_T> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class Real_T> inline void storePack(Real_T* p, const Pack<Real_T>& v) {
  std::memcpy(p, &v, sizeof v);
}

// Collide one cell (V = Real_T) or one pack of cells (V = Pack<Real_T>) in place.
// Second-order compressible equilibrium (physics.md 5.1).
template <class Real_T, class V, class Coll_T, class Force_T>
inline void collide(V* f, const Coll_T& coll, const Force_T& force) {
  using namespace d3q19;
  using S = Real_T;
  V rho = f[0], jx = f[0] * S(0), jy = jx, jz = jx;
#pragma GCC unroll 18
  for (int i = 1; i < Q; ++i) {
    rho += f[i];
    if (cx[i] != 0)
      jx += S(cx[i]) * f[i];
    if (cy[i] != 0)
      jy += S(cy[i]) * f[i];
    if (cz[i] != 0)
      jz += S(cz[i]) * f[i];
  }
  constexpr bool forced = !std::is_same_v<Force_T, NoForce>;
  if constexpr (forced) {
    jx += S(0.5) * force.gx;
    jy += S(0.5) * force.gy;
    jz += S(0.5) * force.gz;
  }
  const V inv = S(1) / rho;
  const V ux = jx * inv, uy = jy * inv, uz = jz * inv;
  const V usq = S(1.5) * (ux * ux + uy * uy + uz * uz);
  const S op = coll.omegaPlus, om = coll.omegaMinus;
  V ug = ux * S(0);
  if constexpr (forced)
    ug = ux * force.gx + uy * force.gy + uz * force.gz;
  f[0] += op * (S(w[0]) * rho * (S(1) - usq) - f[0]);
  if constexpr (forced)
    f[0] += (S(1) - S(0.5) * op) * S(w[0]) * S(-3) * ug;
#pragma GCC unroll 9
  for (int p = 1; p <= Pairs; ++p) {
    const int q = p + Pairs;
    const S wp = S(w[p]);
    const V cu = S(cx[p]) * ux + S(cy[p]) * uy + S(cz[p]) * uz;
    const V feqPlus = wp * rho * (S(1) + S(4.5) * cu * cu - usq);
    const V feqMinus = wp * rho * S(3) * cu;
    const V fPlus = S(0.5) * (f[p] + f[q]);
    const V fMinus = S(0.5) * (f[p] - f[q]);
    V dPlus = op * (feqPlus - fPlus);
    V dMinus = om * (feqMinus - fMinus);
    if constexpr (forced) {
      const S cg = S(cx[p]) * force.gx + S(cy[p]) * force.gy + S(cz[p]) * force.gz;
      dPlus += (S(1) - S(0.5) * op) * wp * (S(9) * cg * cu - S(3) * ug);
      dMinus += (S(1) - S(0.5) * om) * wp * S(3) * cg;
    }
    f[p] += dPlus + dMinus;
    f[q] += dPlus - dMinus;
  }
}

template <class Real_T, class Coll_T, class Force_T>
inline void collideCell(Real_T* f, const Coll_T& coll, const Force_T& force) {
  collide<Real_T, Real_T>(f, coll, force);
}

// Collide n cells of a structure-of-arrays buffer (population i at buf[i * len + k]), n a
// multiple of the pack width and buf line aligned. With `prefetch` (19 pointers), pack k also
// prefetches line k of each population's next source block into L2.
template <class Real_T, class Coll_T, class Force_T>
inline void collideBuffer(Real_T* buf, std::size_t len, std::size_t n, const Coll_T& coll,
                          const Force_T& force, const Real_T* const* prefetch = nullptr) {
  using V = Pack<Real_T>;
  constexpr int W = PackOf<Real_T>::width;
  for (std::size_t k = 0; k < n; k += W) {
    if (prefetch) {
#pragma GCC unroll 19
      for (int i = 0; i < d3q19::Q; ++i)
        __builtin_prefetch(prefetch[i] + k, 0, 2);
    }
    V f[d3q19::Q];
#pragma GCC unroll 19
    for (int i = 0; i < d3q19::Q; ++i)
      f[i] = loadPack(buf + i * len + k);
    collide<Real_T, V>(f, coll, force);
#pragma GCC unroll 19
    for (int i = 0; i < d3q19::Q; ++i)
      storePack(buf + i * len + k, f[i]);
  }
}

// Copy n elements with non-temporal stores where the destination is line aligned.
template <class Real_T>
inline void streamStore(Real_T* __restrict dst, const Real_T* __restrict src, std::size_t n) {
#if defined(__AVX512F__)
  constexpr std::size_t perVec = 64 / sizeof(Real_T);
  std::size_t k = 0;
  if (reinterpret_cast<std::uintptr_t>(dst) % 64 == 0) {
    for (; k + perVec <= n; k += perVec) {
      if constexpr (sizeof(Real_T) == 8)
        _mm512_stream_pd(reinterpret_cast<double*>(dst + k),
                         _mm512_loadu_pd(reinterpret_cast<const double*>(src + k)));
      else
        _mm512_stream_ps(reinterpret_cast<float*>(dst + k),
                         _mm512_loadu_ps(reinterpret_cast<const float*>(src + k)));
    }
  }
  for (; k < n; ++k)
    dst[k] = src[k];
#else
  std::memcpy(dst, src, n * sizeof(Real_T));
#endif
}

// Copy source row (ys, zs) of one population, shifted by cx along x with periodic wrap, so that
// out[x] = row[(x - cx) mod nx].
template <class Real_T>
inline void pullRow(Real_T* __restrict out, const Real_T* __restrict row, int nx, int cxi) {
  if (cxi == 0) {
    std::memcpy(out, row, nx * sizeof(Real_T));
  } else if (cxi == 1) {
    out[0] = row[nx - 1];
    std::memcpy(out + 1, row, (nx - 1) * sizeof(Real_T));
  } else {
    std::memcpy(out, row + 1, (nx - 1) * sizeof(Real_T));
    out[nx - 1] = row[0];
  }
}

// Thread-local chunk buffers for the Split/Fused variants: 19 x (rows * sx) elements each.
template <class Real_T> class SweepBuffers {
public:
  Real_T* get(int thread, std::size_t elems) {
    if (buffers_.size() <= static_cast<std::size_t>(thread)) {
#pragma omp critical(lbm_sweep_buffers)
      if (buffers_.size() <= static_cast<std::size_t>(thread)) {
        buffers_.resize(thread + 1);
        sizes_.resize(thread + 1, 0);
      }
    }
    if (sizes_[thread] < elems) {
      buffers_[thread] = allocateAligned<Real_T>(elems);
      std::fill_n(buffers_[thread].get(), elems, Real_T(1.0 / d3q19::Q)); // finite in the row padding
      sizes_[thread] = elems;
    }
    return buffers_[thread].get();
  }
  // Size the table for `threads` threads before a parallel region uses it.
  void reserve(int threads) {
    if (buffers_.size() < static_cast<std::size_t>(threads)) {
      buffers_.resize(threads);
      sizes_.resize(threads, 0);
    }
  }

private:
  std::vector<std::unique_ptr<Real_T[], AlignedFree>> buffers_;
  std::vector<std::size_t> sizes_;
};

// Rows per chunk: enough to make each population's stream a few KiB long, few enough that the
// 19-population buffer stays in L2.
// Bytes of the per-thread chunk buffer (a tuning knob for bench/lbm_bench.cpp). 32 KiB keeps the
// 19-population buffer in L1 (one 128-cell row is 19.5 KiB); 96 KiB (L2) measured 25-35 % slower
// (docs/lbm.md, 'Chunk buffer').
inline std::size_t& chunkBufferBytes() {
  static std::size_t bytes = 32 * 1024;
  return bytes;
}

inline int chunkRows(const GridShape& g, std::size_t realBytes) {
  const std::size_t target = chunkBufferBytes();
  const std::size_t perRow = static_cast<std::size_t>(g.sx) * realBytes * d3q19::Q;
  int rows = static_cast<int>(std::max<std::size_t>(1, target / perRow));
  return std::min(rows, g.ny);
}

// Pack of W consecutive cells x0.. of a pulled row: out[k] = row[(x0 + k - cx) mod nx]. Lanes
// beyond nx (row padding) read wrapped values and are never used.
template <class Real_T> inline Pack<Real_T> gatherPack(const Real_T* row, int x0, int nx, int cxi) {
  constexpr int W = PackOf<Real_T>::width;
  const int first = x0 - cxi;
  if (first >= 0 && first + W <= nx)
    return loadPack(row + first);
  alignas(64) Real_T tmp[W];
  for (int k = 0; k < W; ++k) {
    int xs = (first + k) % nx;
    tmp[k] = row[xs < 0 ? xs + nx : xs];
  }
  return loadPack(tmp);
}

template <class Real_T, class Coll_T, class Force_T>
void sweepDirect(const PdfField<Real_T>& src, PdfField<Real_T>& dst, const Coll_T& coll,
                 const Force_T& force) {
  using namespace d3q19;
  using V = Pack<Real_T>;
  constexpr int W = PackOf<Real_T>::width;
  const GridShape& g = src.shape();
  const Real_T* sp[Q];
  Real_T* dp[Q];
  for (int i = 0; i < Q; ++i) {
    sp[i] = src.pop(i);
    dp[i] = dst.pop(i);
  }
#pragma omp parallel for schedule(static) if (g.cells >= parallelCells)
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y) {
      std::size_t rowOff[Q];
      for (int i = 0; i < Q; ++i) {
        const int ys = (y - cy[i] + g.ny) % g.ny, zs = (z - cz[i] + g.nz) % g.nz;
        rowOff[i] = g.index(0, ys, zs);
      }
      const std::size_t out = g.index(0, y, z);
      for (int x = 0; x < g.nx; x += W) {
        V f[Q];
#pragma GCC unroll 19
        for (int i = 0; i < Q; ++i)
          f[i] = gatherPack(sp[i] + rowOff[i], x, g.nx, cx[i]);
        collide<Real_T, V>(f, coll, force);
#pragma GCC unroll 19
        for (int i = 0; i < Q; ++i)
          storePack(dp[i] + out + x, f[i]);
      }
    }
}

template <class Real_T, class Coll_T, class Force_T>
void sweepBuffered(const PdfField<Real_T>& src, PdfField<Real_T>& dst, const Coll_T& coll,
                   const Force_T& force, SweepBuffers<Real_T>& buffers, bool fused,
                   bool prefetchNext = false) {
  using namespace d3q19;
  const GridShape& g = src.shape();
  const int rows = chunkRows(g, sizeof(Real_T));
  const int chunksPerPlane = (g.ny + rows - 1) / rows;
  const int chunks = chunksPerPlane * g.nz;
  const std::size_t len = static_cast<std::size_t>(rows) * g.sx;
  using V = Pack<Real_T>;
  constexpr int W = PackOf<Real_T>::width;
  buffers.reserve(omp_get_max_threads());
#pragma omp parallel if (g.cells >= parallelCells)
  {
    Real_T* buf = buffers.get(omp_get_thread_num(), len * Q);
#pragma omp for schedule(static)
    for (int c = 0; c < chunks; ++c) {
      const int z = c / chunksPerPlane;
      const int y0 = (c % chunksPerPlane) * rows;
      const int nr = std::min(rows, g.ny - y0);
      const std::size_t n = static_cast<std::size_t>(nr) * g.sx;
      if (!fused) {
        for (int i = 0; i < Q; ++i) {
          const Real_T* s = src.pop(i);
          const int zs = (z - cz[i] + g.nz) % g.nz;
          for (int r = 0; r < nr; ++r) {
            const int ys = (y0 + r - cy[i] + g.ny) % g.ny;
            pullRow(buf + i * len + static_cast<std::size_t>(r) * g.sx, s + g.index(0, ys, zs), g.nx, cx[i]);
          }
        }
        if (prefetchNext) {
          const int cn = c + 1 < chunks ? c + 1 : c;
          const int zn = cn / chunksPerPlane, yn = (cn % chunksPerPlane) * rows;
          const Real_T* next[Q];
          for (int i = 0; i < Q; ++i) {
            const int ys = (yn - cy[i] + g.ny) % g.ny, zs = (zn - cz[i] + g.nz) % g.nz;
            next[i] = src.pop(i) + g.index(0, ys, zs);
          }
          collideBuffer(buf, len, n, coll, force, next);
        } else {
          collideBuffer(buf, len, n, coll, force);
        }
      } else {
        for (int r = 0; r < nr; ++r) {
          const Real_T* rowPtr[Q];
          for (int i = 0; i < Q; ++i) {
            const int ys = (y0 + r - cy[i] + g.ny) % g.ny, zs = (z - cz[i] + g.nz) % g.nz;
            rowPtr[i] = src.pop(i) + g.index(0, ys, zs);
          }
          Real_T* b = buf + static_cast<std::size_t>(r) * g.sx;
          for (int x = 0; x < g.nx; x += W) {
            V f[Q];
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i)
              f[i] = gatherPack(rowPtr[i], x, g.nx, cx[i]);
            collide<Real_T, V>(f, coll, force);
#pragma GCC unroll 19
            for (int i = 0; i < Q; ++i)
              storePack(b + i * len + x, f[i]);
          }
        }
      }
      const std::size_t out = g.index(0, y0, z);
      for (int i = 0; i < Q; ++i)
        streamStore(dst.pop(i) + out, buf + i * len, n);
    }
    _mm_sfence();
  }
}

template <class Real_T, class Coll_T, class Force_T>
void sweep(KernelVariant v, const PdfField<Real_T>& src, PdfField<Real_T>& dst, const Coll_T& coll,
           const Force_T& force, SweepBuffers<Real_T>& buffers) {
  switch (v) {
  case KernelVariant::Direct:
    sweepDirect(src, dst, coll, force);
    break;
  case KernelVariant::Split:
    sweepBuffered(src, dst, coll, force, buffers, false);
    break;
  case KernelVariant::Fused:
    sweepBuffered(src, dst, coll, force, buffers, true);
    break;
  case KernelVariant::SplitPrefetch:
    sweepBuffered(src, dst, coll, force, buffers, false, true);
    break;
  case KernelVariant::InPlace:
  case KernelVariant::InPlacePrefetch:
    throw std::logic_error("lbm: an in-place kernel needs the one-lattice field (InPlaceStream.hpp)");
  }
}

} // namespace lbm
