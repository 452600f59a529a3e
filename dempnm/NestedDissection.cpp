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
      : pos_(pos), g_(g), leaf_(std::max(leafSize, 1)), label_(pos.size(), -1) {}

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

  // Halves of `set` at the median along `axis`; the separator is the smaller of the two halves'
  // boundaries (vertices with a neighbour in the other half), removed from its half.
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
    if (sepB.size() < sepA.size()) {
      s.a.insert(s.a.end(), sepA.begin(), sepA.end());
      s.sep = std::move(sepB);
    } else {
      s.b.insert(s.b.end(), sepB.begin(), sepB.end());
      s.sep = std::move(sepA);
    }
    return s;
  }

  std::vector<int> take() { return std::move(out_); }

private:
  const std::vector<std::array<double, 3>>& pos_;
  const Graph& g_;
  int leaf_;
  std::vector<int> label_;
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
