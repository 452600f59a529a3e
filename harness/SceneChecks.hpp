// SceneChecks: the one placement check every particle source goes through (a scene's list, a CSV
// named in a scene, generated packings, and the CSV of `porebench permeability --packing`), run
// after the particles have been read:
// - centre and radius finite, radius > 0;
// - every particle inside the domain (its centre along periodic axes, the whole sphere along the
//   others) and on the inner side of every wall;
// - no two particles at the same centre (a duplicate, named as such), and no pair overlapping by
//   more than `overlapTolerance` of the smaller radius (linked cells, minimum image along
//   periodic axes, so a sphere and the image of its neighbour across a periodic face count);
// - optionally (`requireTiling`, fixed packings of the permeability command) that the packing
//   tiles the box along every periodic axis: no empty slab wider than the largest diameter at the
//   periodic seam, which is what a box longer than the packing's period leaves.
// A failure throws SceneError at the particle's source entry: the scene file, line, table and key,
// or, for a CSV row, that file and line with the column ("bed.csv:7: [x,y,z,r] z: ..."); the tiling
// check throws std::invalid_argument naming --periodic (it is a command-line value).
#pragma once

#include "dem/Scene.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace harness {

// Where a particle came from, for messages about it.
struct ParticleOrigin {
  std::string table; // scene table ("particles[0]"); "" for a CSV given on the command line
  int line = 0;      // line of `key` in the scene file
  std::string key;
  std::size_t indexInSource = 0;
  std::string csvFile; // the CSV the particle was read from, if any
  int csvLine = 0;     // its line there
};

struct PlacementContext {
  const std::string& file;
  const std::vector<ParticleOrigin>& origins; // one per particle of the scene
  const std::vector<int>& wallLines;          // one per wall
  const std::vector<std::string>& wallTables;
  double overlapTolerance = 0.01;
  bool requireTiling = false;
  std::string toleranceName = "overlap_tolerance ([domain])"; // how the user sets the tolerance
};

void checkPlacement(const dem::Scene& scene, const PlacementContext& context);

// One origin per sphere of a CSV read on its own (dem::readPackingCsv with its `lines`).
std::vector<ParticleOrigin> csvOrigins(const std::string& file, const std::vector<int>& lines);

} // namespace harness
