// dempnm/Params: the parameter rows of the pore-network models (dem/Params.hpp); the member
// initialisers of PnmOptions and PnmFluidConfig are the only defaults of these keys.
// - networkParams():      the throat laws and the network's numerics, shared by the coupled model
//                         ([pnm] of a scene) and `porebench permeability --fluid pnm`
// - permeabilityParams(): the fixed-bed permeability only
// - coupledParams():      the coupled DEM-PNM model only (dempnm/PnmFluidModel.hpp)
#pragma once

#include "dem/Params.hpp"
#include "dempnm/Permeability.hpp"
#include "dempnm/PnmFluidModel.hpp"

namespace dempnm {

const dem::ParamTable<PnmOptions>& networkParams();
const dem::ParamTable<PnmOptions>& permeabilityParams();
const dem::ParamTable<PnmFluidConfig>& coupledParams();

} // namespace dempnm
