// OutputLattice: lattice fields (lbm/FieldSample.hpp) as XDMF 3 + HDF5 for ParaView, a temporal
// collection of 3DCoRectMesh grids (origin, spacing; node-centred attributes, x fastest).
//   NAME.h5    /step_NNNNNN/{velocity (N x 3, m/s), density (kg/m^3), pressure (Pa, relative to
//              the reference density), flag (0 fluid, 1 particle, 2 wall, 3 open plane), owner
//              (particle index or -1)}, each with `units`; /time (s); step attribute `time`.
//   NAME.xdmf  the index; ParaView's Threshold on flag < 0.5 shows the fluid only.
// Written like OutputMesh: NAME.h5 renamed into place by finish(), the XDMF atomically after it.
// For other suites: LatticeViewSeries views(dir, "lattice"); views.add(time, sample); finish().
#pragma once

#include "lbm/FieldSample.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace H5 {
class H5File;
}

namespace harness {

class LatticeViewSeries {
public:
  LatticeViewSeries(const std::filesystem::path& dir, const std::string& name = "lattice");
  ~LatticeViewSeries(); // removes the temporary file if finish() was not reached
  LatticeViewSeries(const LatticeViewSeries&) = delete;
  LatticeViewSeries& operator=(const LatticeViewSeries&) = delete;

  void add(double time, const lbm::FieldSample& sample);
  void finish();

private:
  struct StepShape {
    double time;
    std::array<int, 3> nodes;
    dem::Vec3 origin;
    double spacing;
  };
  std::filesystem::path dir_, tmp_;
  std::string name_;
  std::unique_ptr<H5::H5File> file_;
  std::vector<StepShape> steps_;
  bool finished_ = false;
};

void writeLatticeView(const std::filesystem::path& dir, const std::string& name,
                      const lbm::FieldSample& sample, double time = 0.0);

} // namespace harness
