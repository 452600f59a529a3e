// FloatFactor.cpp: the float copy of a supernodal factor and its triangular solves (FloatFactor.hpp).
// Per supernode, the forward solve is a dense lower-triangular solve of the diagonal block and a
// column-major update of the rows below, scattered through the row indices; the back solve gathers
// those rows and takes one dot product per column (both loops run along contiguous columns).
#include "dempnm/FloatFactor.hpp"

#include <cholmod.h>

#include <algorithm>
#include <stdexcept>

namespace dempnm {

void FloatFactor::assign(const cholmod_factor& f) {
  if (!f.is_super || f.xtype != CHOLMOD_REAL || f.itype != CHOLMOD_INT || f.dtype != CHOLMOD_DOUBLE)
    throw std::invalid_argument("pnm float factor: needs a real, double, int-indexed supernodal factor");
  n_ = static_cast<int>(f.n);
  const std::size_t ns = f.nsuper;
  const auto* super = static_cast<const int*>(f.super);
  const auto* pi = static_cast<const int*>(f.pi);
  const auto* px = static_cast<const int*>(f.px);
  super_.assign(super, super + ns + 1);
  pi_.assign(pi, pi + ns + 1);
  px_.assign(px, px + ns + 1);
  const auto* s = static_cast<const int*>(f.s);
  s_.assign(s, s + pi[ns]);
  const auto* perm = static_cast<const int*>(f.Perm);
  perm_.assign(perm, perm + n_);
  const auto* x = static_cast<const double*>(f.x);
  values_.resize(static_cast<std::size_t>(px[ns]));
  std::transform(x, x + px[ns], values_.begin(), [](double v) { return static_cast<float>(v); });
  y_.assign(static_cast<std::size_t>(n_), 0.0f);
  int maxRows = 0;
  for (std::size_t k = 0; k < ns; ++k)
    maxRows = std::max(maxRows, pi[k + 1] - pi[k]);
  work_.assign(static_cast<std::size_t>(maxRows), 0.0f);
}

namespace {

float dot(const float* a, const float* b, int n) {
  float sum = 0.0f;
#pragma omp simd reduction(+ : sum)
  for (int i = 0; i < n; ++i)
    sum += a[i] * b[i];
  return sum;
}

} // namespace

void FloatFactor::solve(const double* b, double* x) {
  float* y = y_.data();
  float* w = work_.data();
  const float* values = values_.data();
  const int* rows = s_.data();
  for (int k = 0; k < n_; ++k)
    y[k] = static_cast<float>(b[perm_[k]]);
  const int ns = static_cast<int>(super_.size()) - 1;
  // Forward: L y = b. The diagonal block first, then the rows below, four columns per pass over w.
  for (int k = 0; k < ns; ++k) {
    const int k1 = super_[k], nscol = super_[k + 1] - k1;
    const int nsrow = pi_[k + 1] - pi_[k];
    const int below = nsrow - nscol;
    const float* l = values + px_[k];
    const int* r = rows + pi_[k] + nscol;
    float* yk = y + k1;
    for (int j = 0; j < nscol; ++j) {
      const float* col = l + static_cast<long>(j) * nsrow;
      const float yj = yk[j] / col[j];
      yk[j] = yj;
#pragma omp simd
      for (int i = j + 1; i < nscol; ++i)
        yk[i] -= col[i] * yj;
    }
    if (below == 0)
      continue;
    std::fill(w, w + below, 0.0f);
    int j = 0;
    for (; j + 4 <= nscol; j += 4) {
      const float* c0 = l + static_cast<long>(j) * nsrow + nscol;
      const float *c1 = c0 + nsrow, *c2 = c1 + nsrow, *c3 = c2 + nsrow;
      const float y0 = yk[j], y1 = yk[j + 1], y2 = yk[j + 2], y3 = yk[j + 3];
#pragma omp simd
      for (int i = 0; i < below; ++i)
        w[i] += c0[i] * y0 + c1[i] * y1 + c2[i] * y2 + c3[i] * y3;
    }
    for (; j < nscol; ++j) {
      const float* c0 = l + static_cast<long>(j) * nsrow + nscol;
      const float y0 = yk[j];
#pragma omp simd
      for (int i = 0; i < below; ++i)
        w[i] += c0[i] * y0;
    }
    for (int i = 0; i < below; ++i)
      y[r[i]] -= w[i];
  }
  // Back: L^T x = y. The rows below first (they hold later supernodes' final values), then the
  // diagonal block's transposed triangle from its last column.
  for (int k = ns - 1; k >= 0; --k) {
    const int k1 = super_[k], nscol = super_[k + 1] - k1;
    const int nsrow = pi_[k + 1] - pi_[k];
    const int below = nsrow - nscol;
    const float* l = values + px_[k];
    const int* r = rows + pi_[k] + nscol;
    float* yk = y + k1;
    if (below > 0) {
      for (int i = 0; i < below; ++i)
        w[i] = y[r[i]];
      int j = 0;
      for (; j + 4 <= nscol; j += 4) {
        const float* c0 = l + static_cast<long>(j) * nsrow + nscol;
        const float *c1 = c0 + nsrow, *c2 = c1 + nsrow, *c3 = c2 + nsrow;
        float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
#pragma omp simd reduction(+ : s0, s1, s2, s3)
        for (int i = 0; i < below; ++i) {
          s0 += c0[i] * w[i];
          s1 += c1[i] * w[i];
          s2 += c2[i] * w[i];
          s3 += c3[i] * w[i];
        }
        yk[j] -= s0;
        yk[j + 1] -= s1;
        yk[j + 2] -= s2;
        yk[j + 3] -= s3;
      }
      for (; j < nscol; ++j)
        yk[j] -= dot(l + static_cast<long>(j) * nsrow + nscol, w, below);
    }
    for (int j = nscol - 1; j >= 0; --j) {
      const float* col = l + static_cast<long>(j) * nsrow;
      yk[j] = (yk[j] - dot(col + j + 1, yk + j + 1, nscol - j - 1)) / col[j];
    }
  }
  for (int k = 0; k < n_; ++k)
    x[perm_[k]] = static_cast<double>(y[k]);
}

} // namespace dempnm
