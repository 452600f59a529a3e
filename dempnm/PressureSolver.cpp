// PressureSolver.cpp: CHOLMOD (SuiteSparse 5) behind the PressureSolver interface.
#include "dempnm/PressureSolver.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace dempnm {

struct PressureSolver::Impl {
  cholmod_common common;
  cholmod_sparse* a = nullptr;
  cholmod_factor* l = nullptr;
  // Simplicial copy of l for repeated solves: made at the second solve after a factorisation
  // (a re-solve), where plain triangular sweeps beat the supernodal ones on the reference BLAS
  // (BM_PnmResolve CPU, loaded machine: 1000 spheres 0.71 -> 0.41 ms, periodic 1.77 -> 0.85 ms;
  // 8000: 17-19 ms either way, within the noise). Costs a copy of the factor while it lives.
  cholmod_factor* ls = nullptr;
  int solvesSinceFactorize = 0;
  cholmod_dense* b = nullptr;
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  std::vector<long> diagPos; // value index of A(i, i)
  std::vector<long> pairPos; // value index of A(max, min) for each pair
  std::vector<std::pair<int, int>> pairs;

  Impl() {
    cholmod_start(&common);
    // METIS nested dissection: on the tetrahedral pore graphs of random packings it halves the
    // factor's fill against AMD (8000 spheres walled: 5.7 M vs 11.2 M nonzeros, supernodal).
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_METIS;
    common.postorder = 1;
  }
  ~Impl() {
    release();
    cholmod_finish(&common);
  }
  void release() {
    if (a)
      cholmod_free_sparse(&a, &common);
    if (l)
      cholmod_free_factor(&l, &common);
    if (b)
      cholmod_free_dense(&b, &common);
    if (x)
      cholmod_free_dense(&x, &common);
    if (y)
      cholmod_free_dense(&y, &common);
    if (e)
      cholmod_free_dense(&e, &common);
  }
};

PressureSolver::PressureSolver() : impl_(std::make_unique<Impl>()) {}
PressureSolver::~PressureSolver() = default;

void PressureSolver::setPattern(int n, const std::vector<std::pair<int, int>>& pairs) {
  Impl& m = *impl_;
  m.release();
  n_ = n;
  m.pairs = pairs;
  // Column j of the lower triangle: the diagonal, then rows i > j in increasing order.
  std::vector<std::vector<std::pair<int, int>>> col(n); // (row, pair index)
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const int i = std::max(pairs[k].first, pairs[k].second);
    const int j = std::min(pairs[k].first, pairs[k].second);
    col[j].push_back({i, static_cast<int>(k)});
  }
  const std::size_t nnz = pairs.size() + static_cast<std::size_t>(n);
  m.a = cholmod_allocate_sparse(n, n, nnz, 1, 1, -1, CHOLMOD_REAL, &m.common);
  if (!m.a)
    throw std::runtime_error("pnm pressure solver: CHOLMOD could not allocate the matrix");
  auto* p = static_cast<int*>(m.a->p);
  auto* ri = static_cast<int*>(m.a->i);
  m.diagPos.assign(n, 0);
  m.pairPos.assign(pairs.size(), 0);
  long pos = 0;
  for (int j = 0; j < n; ++j) {
    p[j] = static_cast<int>(pos);
    std::sort(col[j].begin(), col[j].end());
    m.diagPos[j] = pos;
    ri[pos++] = j;
    for (auto [i, k] : col[j]) {
      m.pairPos[k] = pos;
      ri[pos++] = i;
    }
  }
  p[n] = static_cast<int>(pos);
  std::memset(m.a->x, 0, sizeof(double) * nnz);
  for (int j = 0; j < n; ++j)
    static_cast<double*>(m.a->x)[m.diagPos[j]] = 1.0;
  m.l = cholmod_analyze(m.a, &m.common);
  if (!m.l || m.common.status < CHOLMOD_OK)
    throw std::runtime_error("pnm pressure solver: cholmod_analyze failed (status " +
                             std::to_string(m.common.status) + ")");
  m.b = cholmod_zeros(n, 1, CHOLMOD_REAL, &m.common);
}

void PressureSolver::factorize(const std::vector<double>& pairWeight,
                               const std::vector<double>& extraDiagonal) {
  Impl& m = *impl_;
  auto* v = static_cast<double*>(m.a->x);
  for (int j = 0; j < n_; ++j)
    v[m.diagPos[j]] = extraDiagonal.empty() ? 0.0 : extraDiagonal[j];
  for (std::size_t k = 0; k < m.pairs.size(); ++k) {
    const double w = pairWeight[k];
    v[m.pairPos[k]] = -w;
    v[m.diagPos[m.pairs[k].first]] += w;
    v[m.diagPos[m.pairs[k].second]] += w;
  }
  cholmod_factorize(m.a, m.l, &m.common);
  if (m.common.status == CHOLMOD_NOT_POSDEF || m.common.status < CHOLMOD_OK)
    throw std::runtime_error("pnm pressure solver: the pressure matrix is not positive definite (CHOLMOD "
                             "status " +
                             std::to_string(m.common.status) + ", column " + std::to_string(m.l->minor) +
                             "); a pore has no path to a fixed pressure");
  if (m.ls)
    cholmod_free_factor(&m.ls, &m.common);
  m.solvesSinceFactorize = 0;
}

void PressureSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  Impl& m = *impl_;
  std::copy(rhs.begin(), rhs.end(), static_cast<double*>(m.b->x));
  if (++m.solvesSinceFactorize == 2 && m.l->is_super) {
    m.ls = cholmod_copy_factor(m.l, &m.common);
    if (m.ls)
      cholmod_change_factor(CHOLMOD_REAL, 1, 0, 1, 1, m.ls, &m.common);
  }
  if (!cholmod_solve2(CHOLMOD_A, m.ls ? m.ls : m.l, m.b, nullptr, &m.x, nullptr, &m.y, &m.e, &m.common))
    throw std::runtime_error("pnm pressure solver: cholmod_solve2 failed");
  const auto* xs = static_cast<const double*>(m.x->x);
  x.assign(xs, xs + n_);
}

long PressureSolver::factorNonzeros() const {
  const cholmod_factor* l = impl_->l;
  if (!l)
    return 0;
  if (l->is_super)
    return static_cast<long>(l->xsize);
  return static_cast<long>(l->nzmax);
}

} // namespace dempnm
