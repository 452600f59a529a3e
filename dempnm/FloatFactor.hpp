// FloatFactor: a single-precision copy of CHOLMOD's supernodal Cholesky factor and its two
// triangular solves, for the pressure re-solve (issue 11, re-solve <= 10 ms).
//
// The re-solve with the double factor is bound by memory bandwidth: it streams the factor's values
// twice (forward and back), 55 MB at 8 000 spheres walled (docs/pnm.md, 'Third session'). In float
// the copy is half that, and small enough for the last-level cache. PressureSolver uses it with
// iterative refinement in double (Wilkinson 1963; Moler 1967, J. ACM 14:316; for sparse Cholesky
// Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed. 2002, section 12.1): x0 = L_f \ b,
// r = b - A x0 in double, x = x0 + L_f \ r. Each step reduces the error by about
// cond(A) * eps_float, so the result is as accurate as the double solve when that is << 1; the
// solver measures the residual and falls back to the double factor when it is not (PressureSolver).
//
// Layout (CHOLMOD 3, cholmod_factor with is_super): supernode k holds columns super[k]..super[k+1]-1,
// its row indices s[pi[k]..pi[k+1]) (the first nscol of them the supernode's own columns) and a
// column-major nsrow x nscol block of values at x[px[k]]. The factor is of the permuted matrix:
// A(Perm, Perm) = L L^T.
#pragma once

#include <vector>

struct cholmod_factor_struct;

namespace dempnm {

class FloatFactor {
public:
  // Copies the structure and the values (rounded to float) of a supernodal real factor.
  // Throws std::invalid_argument if the factor is not supernodal and real.
  void assign(const cholmod_factor_struct& factor);
  bool empty() const { return super_.empty(); }
  // x = A^-1 b with the float factor (permutation included), arithmetic in float; n values each.
  void solve(const double* b, double* x);
  long valueBytes() const { return static_cast<long>(values_.size() * sizeof(float)); }

private:
  int n_ = 0;
  std::vector<int> super_, pi_, s_, perm_;
  std::vector<long> px_;
  std::vector<float> values_, inverseDiagonal_;
  std::vector<float> y_, work_;
};

} // namespace dempnm
