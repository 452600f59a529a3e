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
  // Solves with a float copy of the factor and one step of iterative refinement in double
  // (FloatFactor.hpp): x0 = L_f \ b, x = x0 + L_f \ (b - A x0). If the refined residual
  // ||b - A x||_inf exceeds `tolerance` x ||b||_inf, solves again with the double factor. The copy
  // is made on the first call after each factorize(). Returns the relative residual of the refined x
  // (before any fallback).
  double solveMixed(const std::vector<double>& rhs, std::vector<double>& x, double tolerance);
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
