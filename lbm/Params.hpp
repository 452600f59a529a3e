// lbm/Params: the parameter rows of the lattice Boltzmann models (dem/Params.hpp); the member
// initialisers of LbmOptions and LbmFluidConfig are the only defaults of these keys.
// - latticeParams():      the lattice and its numerics, shared by the coupled model ([lbm] of a
//                         scene) and the fixed-bed permeability (`porebench permeability --fluid lbm`)
// - permeabilityParams(): the steady-state run of the permeability only
// - coupledParams():      the coupled DEM-LBM model only (lbm/LbmFluidModel.hpp)
#pragma once

#include "dem/Params.hpp"
#include "lbm/LbmFluidModel.hpp"
#include "lbm/Permeability.hpp"

namespace lbm {

const dem::ParamTable<LbmOptions>& latticeParams();
const dem::ParamTable<LbmOptions>& permeabilityParams();
const dem::ParamTable<LbmFluidConfig>& coupledParams();

} // namespace lbm
