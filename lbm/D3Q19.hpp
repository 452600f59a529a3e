// D3Q19: the velocity set, weights and opposites of the D3Q19 lattice (Qian, d'Humieres and
// Lallemand 1992; physics.md 5.1). Ordering: 0 is the rest velocity, 1..9 are one member of each
// opposite pair and i + 9 is the opposite of i, so TRT pairs are (i, i + 9) for i = 1..9.
#pragma once

#include <array>

namespace lbm::d3q19 {

inline constexpr int Q = 19;
inline constexpr int Pairs = 9;
inline constexpr std::array<int, Q> cx = {0, 1, 0, 0, 1, 1, 1, 1, 0, 0, -1, 0, 0, -1, -1, -1, -1, 0, 0};
inline constexpr std::array<int, Q> cy = {0, 0, 1, 0, 1, -1, 0, 0, 1, 1, 0, -1, 0, -1, 1, 0, 0, -1, -1};
inline constexpr std::array<int, Q> cz = {0, 0, 0, 1, 0, 0, 1, -1, 1, -1, 0, 0, -1, 0, 0, -1, 1, -1, 1};
inline constexpr double w0 = 1.0 / 3.0;
inline constexpr double wFace = 1.0 / 18.0;
inline constexpr double wEdge = 1.0 / 36.0;
inline constexpr std::array<double, Q> w = {w0,    wFace, wFace, wFace, wEdge, wEdge, wEdge,
                                            wEdge, wEdge, wEdge, wFace, wFace, wFace, wEdge,
                                            wEdge, wEdge, wEdge, wEdge, wEdge};
inline constexpr double cs2 = 1.0 / 3.0;

constexpr int opposite(int i) {
  return i == 0 ? 0 : (i <= Pairs ? i + Pairs : i - Pairs);
}

} // namespace lbm::d3q19
