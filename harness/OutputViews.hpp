// OutputViews: the ParaView views `porebench run` writes next to result.xdmf at every output
// sample ([output] views = true): contacts.xdmf (force chains, OutputContacts.hpp) always,
// network.xdmf (OutputNetwork.hpp) when the fluid model is the pore network, lattice.xdmf
// (OutputLattice.hpp, every node up to kMaxLatticeViewNodes, else every k-th node per axis) when it is the
// lattice Boltzmann model. The fluid views start at the first sample after the model's first
// exchange (the network does not exist before it).
#pragma once

#include "dem/Simulation.hpp"
#include "harness/OutputContacts.hpp"
#include "harness/OutputLattice.hpp"
#include "harness/OutputNetwork.hpp"

#include <filesystem>
#include <memory>

namespace harness {

// About 56 bytes a node (velocity, density, pressure, flag, owner as doubles): 11 MB a sample.
inline constexpr long long kMaxLatticeViewNodes = 200000;

class RunViews {
public:
  RunViews(const std::filesystem::path& dir, const dem::Simulation& simulation);
  void sample(const dem::Simulation& simulation);
  void finish();

private:
  ContactViewSeries contacts_;
  std::unique_ptr<NetworkViewSeries> network_;
  std::unique_ptr<LatticeViewSeries> lattice_;
};

} // namespace harness
