// OutputViews: see OutputViews.hpp.
#include "harness/OutputViews.hpp"

#include "dempnm/PnmFluidModel.hpp"
#include "lbm/LbmFluidModel.hpp"

#include <cmath>

namespace harness {

RunViews::RunViews(const std::filesystem::path& dir, const dem::Simulation& simulation) : contacts_(dir) {
  const dem::FluidModel* model = simulation.fluidModel();
  if (dynamic_cast<const dempnm::PnmFluidModel*>(model))
    network_ = std::make_unique<NetworkViewSeries>(dir);
  if (dynamic_cast<const lbm::LbmFluidModel*>(model))
    lattice_ = std::make_unique<LatticeViewSeries>(dir);
}

void RunViews::sample(const dem::Simulation& simulation) {
  contacts_.add(simulation);
  const dem::FluidModel* model = simulation.fluidModel();
  if (network_) {
    const auto& pnm = dynamic_cast<const dempnm::PnmFluidModel&>(*model);
    if (pnm.network())
      network_->add(simulation.time(), pnm);
  }
  if (lattice_) {
    const auto& lbmModel = dynamic_cast<const lbm::LbmFluidModel&>(*model);
    const double ratio = static_cast<double>(lbmModel.nodes()) / static_cast<double>(kMaxLatticeViewNodes);
    const int stride = std::max(1, static_cast<int>(std::ceil(std::cbrt(ratio))));
    lattice_->add(simulation.time(), lbmModel.fieldSample(stride));
  }
}

void RunViews::finish() {
  contacts_.finish();
  if (network_)
    network_->finish();
  if (lattice_)
    lattice_->finish();
}

} // namespace harness
