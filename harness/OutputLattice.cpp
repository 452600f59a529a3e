// OutputLattice: see OutputLattice.hpp.
#include "harness/OutputLattice.hpp"

#include "harness/Output.hpp"
#include "harness/OutputH5.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>

#include <sstream>
#include <stdexcept>

namespace harness {

namespace fs = std::filesystem;

namespace {

std::string stepGroup(std::size_t k) {
  return fmt::format("/step_{:06d}", k);
}

} // namespace

LatticeViewSeries::LatticeViewSeries(const fs::path& dir, const std::string& name)
    : dir_(dir), tmp_(temporaryPathFor(dir / (name + ".h5"))), name_(name) {
  fs::create_directories(dir);
  file_ = std::make_unique<H5::H5File>(tmp_.string(), H5F_ACC_TRUNC);
  H5::Group root = file_->openGroup("/");
  writeStringAttribute(root, "porebench_version", porebenchVersion());
  writeStringAttribute(root, "git_sha", gitSha());
}

LatticeViewSeries::~LatticeViewSeries() {
  if (finished_)
    return;
  try {
    file_.reset();
  } catch (...) {
  }
  std::error_code ignored;
  fs::remove(tmp_, ignored);
}

void LatticeViewSeries::add(double time, const lbm::FieldSample& s) {
  const std::size_t n = static_cast<std::size_t>(s.nodes[0]) * s.nodes[1] * s.nodes[2];
  if (s.velocity.size() != 3 * n || s.density.size() != n || s.pressure.size() != n || s.flag.size() != n ||
      s.owner.size() != n)
    throw std::invalid_argument(fmt::format("lattice view: fields do not match {} x {} x {} nodes",
                                            s.nodes[0], s.nodes[1], s.nodes[2]));
  const std::string g = stepGroup(steps_.size());
  // XDMF orders 3D structured data z, y, x (x fastest), as FieldSample stores it.
  const std::vector<std::size_t> grid{static_cast<std::size_t>(s.nodes[2]),
                                      static_cast<std::size_t>(s.nodes[1]),
                                      static_cast<std::size_t>(s.nodes[0])};
  std::vector<std::size_t> vec = grid;
  vec.push_back(3);
  writeDoubles(*file_, g + "/velocity", s.velocity, vec, "m/s");
  writeDoubles(*file_, g + "/density", s.density, grid, "kg/m^3");
  writeDoubles(*file_, g + "/pressure", s.pressure, grid, "Pa");
  writeDoubles(*file_, g + "/flag", std::vector<double>(s.flag.begin(), s.flag.end()), grid, "1");
  writeDoubles(*file_, g + "/owner", std::vector<double>(s.owner.begin(), s.owner.end()), grid, "1");
  H5::Group group = file_->openGroup(g);
  writeNumberAttribute(group, "time", time);
  writeNumberAttribute(group, "spacing", s.spacing);
  steps_.push_back({time, s.nodes, s.origin, s.spacing});
}

void LatticeViewSeries::finish() {
  std::vector<double> times;
  for (const auto& s : steps_)
    times.push_back(s.time);
  writeDoubles(*file_, "/time", times, {}, "s");
  file_->close();
  file_.reset();
  const std::string h5 = name_ + ".h5";
  fs::rename(tmp_, dir_ / h5);
  finished_ = true;

  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << fmt::format("  <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", name_);
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    const StepShape& s = steps_[k];
    const std::string g = stepGroup(k);
    const std::string dims = fmt::format("{} {} {}", s.nodes[2], s.nodes[1], s.nodes[0]);
    auto item = [&](const std::string& name, const std::string& d) {
      return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" "
                         "Format=\"HDF\">{}:{}/{}</DataItem>",
                         d, h5, g, name);
    };
    x << fmt::format("   <Grid Name=\"{}_{:06d}\" GridType=\"Uniform\">\n", name_, k)
      << fmt::format("    <Time Value=\"{:.17g}\"/>\n", s.time)
      << fmt::format("    <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"{}\"/>\n", dims)
      << "    <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << fmt::format(
             "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">{:.17g} "
             "{:.17g} {:.17g}</DataItem>\n",
             s.origin.z, s.origin.y, s.origin.x)
      << fmt::format(
             "     <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">{:.17g} "
             "{:.17g} {:.17g}</DataItem>\n",
             s.spacing, s.spacing, s.spacing)
      << "    </Geometry>\n";
    x << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
      << item("velocity", dims + " 3") << "</Attribute>\n";
    for (const char* name : {"density", "pressure", "flag", "owner"})
      x << fmt::format("    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">", name)
        << item(name, dims) << "</Attribute>\n";
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  writeTextAtomically(dir_ / (name_ + ".xdmf"), x.str());
}

void writeLatticeView(const fs::path& dir, const std::string& name, const lbm::FieldSample& sample,
                      double time) {
  LatticeViewSeries series(dir, name);
  series.add(time, sample);
  series.finish();
}

} // namespace harness
