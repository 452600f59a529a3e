// NestedDissection.cpp: geometric nested dissection (design in NestedDissection.hpp).
#include "dempnm/NestedDissection.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dempnm {
namespace {

struct Graph {
  std::vector<int> start, adj; // CSR adjacency
};

class Dissector {
public:
  Dissector(const std::vector<std::array<double, 3>>& pos, const Graph& g, int leafSize)
      : pos_(pos), g_(g), leaf_(std::max(leafSize, 1)), label_(pos.size(), -1), local_(pos.size(), -1) {}

  // Appends `set` to out_ in nested-dissection order. Labels are fresh per split, so vertices
  // outside `set` (ordered already or elsewhere in the tree) never match a half's label.
  void order(std::vector<int> set) {
    if (static_cast<int>(set.size()) <= leaf_) {
      out_.insert(out_.end(), set.begin(), set.end());
      return;
    }
    // Longest extent only: trying all three axes and keeping the smallest separator gave 1 % less
    // fill (8 000 walled: 7.51 M vs 7.59 M) for three times the ordering time (~45 ms CPU).
    std::array<double, 3> lo = pos_[set[0]], hi = lo;
    for (int v : set)
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], pos_[v][d]);
        hi[d] = std::max(hi[d], pos_[v][d]);
      }
    int axis = 0;
    for (int d = 1; d < 3; ++d)
      if (hi[d] - lo[d] > hi[axis] - lo[axis])
        axis = d;
    Split best = split(std::move(set), axis);
    // The separator's labels must not match any later half's label.
    const int idSep = next_++;
    for (int v : best.sep)
      label_[v] = idSep;
    order(std::move(best.a));
    order(std::move(best.b));
    out_.insert(out_.end(), best.sep.begin(), best.sep.end());
  }

  struct Split {
    std::vector<int> a, b, sep;
  };

  // Halves of `set` at the median along `axis`. The edges across the cut form a bipartite graph
  // between the two halves' boundaries; the separator is a minimum vertex cover of it (Koenig's
  // theorem: from a maximum matching; Pothen & Fan 1990, ACM TOMS 16:303, the wide-to-narrow
  // separator step of multilevel orderings), never larger than the smaller boundary, which was the
  // separator before (8 000 walled: docs/pnm.md, 'Speed, third session').
  Split split(std::vector<int> set, int axis) {
    const auto mid = set.begin() + static_cast<long>(set.size() / 2);
    std::nth_element(set.begin(), mid, set.end(),
                     [&](int a, int b) { return pos_[a][axis] < pos_[b][axis]; });
    const int idA = next_++, idB = next_++;
    for (auto it = set.begin(); it != set.end(); ++it)
      label_[*it] = it < mid ? idA : idB;
    Split s;
    std::vector<int> sepA, sepB;
    for (int v : set) {
      const int own = label_[v], other = own == idA ? idB : idA;
      bool boundary = false;
      for (int k = g_.start[v]; k < g_.start[v + 1] && !boundary; ++k)
        boundary = label_[g_.adj[k]] == other;
      (own == idA ? (boundary ? sepA : s.a) : (boundary ? sepB : s.b)).push_back(v);
    }
    const std::vector<char> inCover = minimumCover(sepA, sepB, idB);
    for (std::size_t k = 0; k < sepA.size(); ++k)
      (inCover[k] ? s.sep : s.a).push_back(sepA[k]);
    for (std::size_t k = 0; k < sepB.size(); ++k)
      (inCover[sepA.size() + k] ? s.sep : s.b).push_back(sepB[k]);
    return s;
  }

  // Minimum vertex cover of the cut edges (left = sepA, right = sepB, labelled idB): a maximum
  // matching by augmenting paths (greedy start), then Koenig's construction: Z = the vertices
  // reached from unmatched left vertices by alternating paths; cover = (left \ Z) + (right in Z).
  // Returns one flag per vertex, left first.
  std::vector<char> minimumCover(const std::vector<int>& left, const std::vector<int>& right, int idB) {
    const int nl = static_cast<int>(left.size()), nr = static_cast<int>(right.size());
    for (int k = 0; k < nr; ++k)
      local_[right[k]] = k;
    std::vector<int> start(nl + 1, 0), adj;
    for (int k = 0; k < nl; ++k) {
      const int v = left[k];
      for (int e = g_.start[v]; e < g_.start[v + 1]; ++e)
        if (label_[g_.adj[e]] == idB)
          adj.push_back(local_[g_.adj[e]]);
      start[k + 1] = static_cast<int>(adj.size());
    }
    std::vector<int> matchL(nl, -1), matchR(nr, -1), seen(nr, -1);
    for (int k = 0; k < nl; ++k)
      for (int e = start[k]; e < start[k + 1]; ++e)
        if (matchR[adj[e]] < 0) {
          matchL[k] = adj[e];
          matchR[adj[e]] = k;
          break;
        }
    // Iterative depth-first search for an augmenting path from each unmatched left vertex.
    std::vector<std::pair<int, int>> stack; // (left vertex, next edge)
    for (int root = 0; root < nl; ++root) {
      if (matchL[root] >= 0)
        continue;
      stack.assign(1, {root, start[root]});
      while (!stack.empty()) {
        auto& [l, e] = stack.back();
        if (e == start[l + 1]) {
          stack.pop_back();
          continue;
        }
        const int r = adj[e++];
        if (seen[r] == root)
          continue;
        seen[r] = root;
        if (matchR[r] < 0) {
          // Augment: level i of the stack reached level i + 1 through the edge before its cursor.
          for (const auto& [lv, next] : stack) {
            matchL[lv] = adj[next - 1];
            matchR[adj[next - 1]] = lv;
          }
          break;
        }
        stack.push_back({matchR[r], start[matchR[r]]});
      }
    }
    std::vector<char> zl(nl, 0), zr(nr, 0), cover(nl + nr, 0);
    std::vector<int> queue;
    for (int k = 0; k < nl; ++k)
      if (matchL[k] < 0) {
        zl[k] = 1;
        queue.push_back(k);
      }
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (int e = start[queue[q]]; e < start[queue[q] + 1]; ++e) {
        const int r = adj[e];
        if (zr[r])
          continue;
        zr[r] = 1;
        const int l = matchR[r];
        if (l >= 0 && !zl[l]) {
          zl[l] = 1;
          queue.push_back(l);
        }
      }
    for (int k = 0; k < nl; ++k)
      cover[k] = !zl[k];
    for (int k = 0; k < nr; ++k)
      cover[nl + k] = zr[k];
    return cover;
  }

  std::vector<int> take() { return std::move(out_); }

private:
  const std::vector<std::array<double, 3>>& pos_;
  const Graph& g_;
  int leaf_;
  std::vector<int> label_;
  std::vector<int> local_; // index of a right-boundary vertex in minimumCover
  int next_ = 1;
  std::vector<int> out_;
};

} // namespace

std::vector<int> nestedDissectionOrder(const std::vector<std::array<double, 3>>& position,
                                       const std::vector<std::pair<int, int>>& pairs, int leafSize) {
  const int n = static_cast<int>(position.size());
  Graph g;
  g.start.assign(n + 1, 0);
  for (auto [i, j] : pairs) {
    if (i < 0 || j < 0 || i >= n || j >= n || i == j)
      throw std::invalid_argument("nestedDissectionOrder: edge (" + std::to_string(i) + ", " +
                                  std::to_string(j) + ") is not a pair of distinct vertices in [0, " +
                                  std::to_string(n) + ")");
    ++g.start[i + 1];
    ++g.start[j + 1];
  }
  for (int v = 0; v < n; ++v)
    g.start[v + 1] += g.start[v];
  g.adj.resize(g.start[n]);
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (auto [i, j] : pairs) {
    g.adj[fill[i]++] = j;
    g.adj[fill[j]++] = i;
  }
  std::vector<int> all(n);
  for (int v = 0; v < n; ++v)
    all[v] = v;
  Dissector d(position, g, leafSize);
  d.order(std::move(all));
  return d.take();
}

} // namespace dempnm
