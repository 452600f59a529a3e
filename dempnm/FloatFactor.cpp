// FloatFactor.cpp: the float copy of a supernodal factor and its triangular solves (FloatFactor.hpp).
// Per supernode, the supernode's rows (its own columns, then the rows below) are copied into a dense
// vector; the forward solve runs one axpy down each column (the block is contiguous, column-major)
// and scatters the rows below back, the back solve gathers them and takes one dot product per
// column. The inverse diagonal is kept apart, so no division waits on a column's first load.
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
  inverseDiagonal_.resize(static_cast<std::size_t>(n_));
  for (std::size_t k = 0; k < ns; ++k) {
    const int nsrow = pi[k + 1] - pi[k];
    for (int j = 0; j < super[k + 1] - super[k]; ++j)
      inverseDiagonal_[super[k] + j] = static_cast<float>(1.0 / x[px[k] + static_cast<long>(j) * nsrow + j]);
  }
}

namespace {

// sum a[i] b[i] as four contiguous quarters with their own sums, so that the multiply-adds of one
// quarter do not wait on the previous one (the dot products of the back solve are short).
float dot(const float* a, const float* b, int n) {
  const int q = n / 4;
  float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
#pragma omp simd reduction(+ : s0, s1, s2, s3)
  for (int i = 0; i < q; ++i) {
    s0 += a[i] * b[i];
    s1 += a[i + q] * b[i + q];
    s2 += a[i + 2 * q] * b[i + 2 * q];
    s3 += a[i + 3 * q] * b[i + 3 * q];
  }
  for (int i = 4 * q; i < n; ++i)
    s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

} // namespace

void FloatFactor::solve(const double* b, double* x) {
  float* y = y_.data();
  float* t = work_.data(); // the supernode's rows: its own columns, then the rows below
  const float* values = values_.data();
  const int* rows = s_.data();
  for (int k = 0; k < n_; ++k)
    y[k] = static_cast<float>(b[perm_[k]]);
  const int ns = static_cast<int>(super_.size()) - 1;
  // Forward: L y = b, one pass down each column of the supernode (the block is contiguous).
  for (int k = 0; k < ns; ++k) {
    const int k1 = super_[k], nscol = super_[k + 1] - k1;
    const int nsrow = pi_[k + 1] - pi_[k];
    const float* l = values + px_[k];
    const int* r = rows + pi_[k];
    std::copy(y + k1, y + k1 + nscol, t);
    std::fill(t + nscol, t + nsrow, 0.0f);
    for (int j = 0; j < nscol; ++j) {
      const float* col = l + static_cast<long>(j) * nsrow;
      const float tj = t[j] * inverseDiagonal_[k1 + j];
      t[j] = tj;
#pragma omp simd
      for (int i = j + 1; i < nsrow; ++i)
        t[i] -= col[i] * tj;
    }
    std::copy(t, t + nscol, y + k1);
    for (int i = nscol; i < nsrow; ++i)
      y[r[i]] += t[i];
  }
  // Back: L^T x = y, from the last column of the last supernode.
  for (int k = ns - 1; k >= 0; --k) {
    const int k1 = super_[k], nscol = super_[k + 1] - k1;
    const int nsrow = pi_[k + 1] - pi_[k];
    const float* l = values + px_[k];
    const int* r = rows + pi_[k];
    std::copy(y + k1, y + k1 + nscol, t);
    for (int i = nscol; i < nsrow; ++i)
      t[i] = y[r[i]];
    for (int j = nscol - 1; j >= 0; --j) {
      const float* col = l + static_cast<long>(j) * nsrow;
      t[j] = (t[j] - dot(col + j + 1, t + j + 1, nsrow - j - 1)) * inverseDiagonal_[k1 + j];
    }
    std::copy(t, t + nscol, y + k1);
  }
  for (int k = 0; k < n_; ++k)
    x[perm_[k]] = static_cast<double>(y[k]);
}

} // namespace dempnm
