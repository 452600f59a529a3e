// PressureSolver: the symmetric positive definite pore-pressure system, solved with CHOLMOD.
//
// The pattern (unknown pores and the pairs of them joined by throats) is set once: the lower
// triangle is laid out in compressed columns and cholmod_analyze orders and analyses it once.
// factorize() takes new throat conductances on the same pattern (numeric factorisation only,
// reusing the symbolic one while the tessellation's topology is unchanged); solve() reuses the
// CHOLMOD workspaces, so a re-solve is two triangular solves. Owns its CHOLMOD state (not copyable).
#pragma once

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace dempnm {

class PressureSolver {
public:
  PressureSolver();
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  // n unknowns; `pairs` lists (i, j), i != j, each at most once. Runs cholmod_analyze. With
  // `position` (one point per unknown) the fill-reducing order is the geometric nested dissection
  // of NestedDissection.hpp, otherwise METIS (both: CHOLMOD's postordering on top).
  void setPattern(int n, const std::vector<std::pair<int, int>>& pairs,
                  const std::vector<std::array<double, 3>>& position = {});
  // Matrix A = sum over pairs k of w_k (e_i - e_j)(e_i - e_j)^T + diag(extraDiagonal).
  // Throws std::runtime_error if A is not positive definite.
  void factorize(const std::vector<double>& pairWeight, const std::vector<double>& extraDiagonal);
  void solve(const std::vector<double>& rhs, std::vector<double>& x);
  // Solves with a float copy of the factor and iterative refinement in double (FloatFactor.hpp):
  // x0 = L_f \ b, then x += L_f \ (b - A x) while the relative residual ||b - A x||_inf / ||b||_inf
  // is above `tolerance`, at most `maxSteps` times; if it is still above, solves again with the
  // double factor. The float copy is made on the first call after each factorize().
  struct MixedSolve {
    double residual = 0.0; // relative residual of the float-refined x (before any fallback)
    int refinements = 0;   // refinement steps taken
    bool fellBack = false; // the double factor solved it
  };
  MixedSolve solveMixed(const std::vector<double>& rhs, std::vector<double>& x, double tolerance,
                        int maxSteps = 3);
  // ||b - A x||_inf / ||b||_inf of the factorised matrix.
  double relativeResidual(const std::vector<double>& rhs, const std::vector<double>& x) const;

  int size() const { return n_; }
  long factorNonzeros() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_ = 0;
};

} // namespace dempnm
