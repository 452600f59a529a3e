// NestedDissection: a fill-reducing elimination order for the pore-pressure matrix from the pore
// positions (geometric nested dissection; George 1973, SIAM J. Numer. Anal. 10:345; Gilbert,
// Miller & Teng 1998, SIAM J. Sci. Comput. 19:2091).
//
// Why: with OpenBLAS the numeric factorisation of an 8 000-sphere walled network takes 0.13 s CPU,
// but METIS_NodeND inside cholmod_analyze took 0.29 s (AMD: 0.04 s, but twice the fill and 4x
// the flops). The pore graph is a Delaunay dual embedded in space, so cutting it by planes gives
// separators as small as METIS's multilevel ones at a fraction of the cost (O(N log N)).
//
// Recursion on a vertex set S: split S at the median coordinate of its longest extent; the
// separator is a minimum vertex cover of the edges across the cut (from a maximum matching of the
// two halves' boundaries, Koenig's theorem), at most the smaller boundary; order half A, half B,
// then the separator. Sets of at
// most `leafSize` vertices keep their input order. Works for periodic graphs too: the adjacency,
// not the geometry, decides what is on the boundary, so wrapped edges are cut correctly.
#pragma once

#include <array>
#include <utility>
#include <vector>

namespace dempnm {

// perm[k] = the vertex eliminated k-th (CHOLMOD's "Perm" convention). n = position.size();
// pairs (i, j) are the edges (each once, i != j).
std::vector<int> nestedDissectionOrder(const std::vector<std::array<double, 3>>& position,
                                       const std::vector<std::pair<int, int>>& pairs, int leafSize = 8);

} // namespace dempnm
