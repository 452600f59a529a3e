// SceneChecks: the placement checks the scene reader runs after every particle source has been
// read: every particle inside the domain (its centre along periodic axes, the whole sphere along
// the others) and on the inner side of every wall, and no pair overlapping by more than
// [domain] overlap_tolerance of the smaller radius (linked cells, minimum image along periodic
// axes). A failure throws SceneError at the particle's source entry (file, line, table, key).
#pragma once

#include "dem/Scene.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace harness {

// Where a particle came from, for messages about it.
struct ParticleOrigin {
  std::string table;
  int line = 0;
  std::string key;
  std::size_t indexInSource = 0;
};

struct PlacementContext {
  const std::string& file;
  const std::vector<ParticleOrigin>& origins; // one per particle of the scene
  const std::vector<int>& wallLines;          // one per wall
  const std::vector<std::string>& wallTables;
  double overlapTolerance = 0.01;
};

void checkPlacement(const dem::Scene& scene, const PlacementContext& context);

} // namespace harness
