// ExpandedBedFigures: the expanded-bed suite's snapshot figures (paper Fig. 8, particle snapshots,
// and Fig. 11, pore throats coloured by the fluid velocity). The suite writes each snapshot as CSV
// (particles, throats); this file writes the throat CSV and a figure spec listing the panels, and
// harness/plots/expanded_bed_snapshots.py draws it with matplotlib (design in ExpandedBedParts.hpp).
#include "harness/Json.hpp"
#include "harness/Output.hpp"
#include "harness/Plot.hpp"
#include "harness/suites/ExpandedBedParts.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

namespace harness::expanded_bed {

namespace fs = std::filesystem;

void writeThroatCsv(const fs::path& file, const LineMesh& mesh) {
  const std::vector<double>* velocity = nullptr;
  for (const MeshField& f : mesh.lineFields)
    if (f.name == "velocity")
      velocity = &f.values;
  std::ostringstream o;
  o.precision(9);
  o << "x0_m,y0_m,z0_m,x1_m,y1_m,z1_m,velocity_m_s\n";
  for (std::size_t k = 0; k < mesh.lines.size(); ++k) {
    const dem::Vec3& a = mesh.points[mesh.lines[k][0]];
    const dem::Vec3& b = mesh.points[mesh.lines[k][1]];
    o << a.x << "," << a.y << "," << a.z << "," << b.x << "," << b.y << "," << b.z << ","
      << (velocity ? std::abs((*velocity)[k]) : NAN) << "\n";
  }
  writeTextAtomically(file, o.str());
}

Plot snapshotFigure(const fs::path& outDir, const std::string& name, const std::string& kind,
                    const std::string& title, const std::vector<std::pair<std::string, fs::path>>& panels,
                    const dem::Box& box, const std::string& caption) {
  Json spec = Json::object();
  spec["kind"] = kind;
  spec["title"] = title;
  spec["box_lo"] = {box.lo.x, box.lo.y, box.lo.z};
  spec["box_hi"] = {box.hi.x, box.hi.y, box.hi.z};
  Json list = Json::array();
  for (const auto& [label, csv] : panels)
    list.push_back(Json{{"label", label}, {"csv", csv.string()}});
  spec["panels"] = list;
  fs::create_directories(outDir / "plot-data");
  const fs::path data = outDir / "plot-data" / (name + ".json");
  writeTextAtomically(data, spec.dump(1) + "\n");
  const std::string error = runPlotScript("expanded_bed_snapshots.py", data, outDir / (name + ".png"));
  if (!error.empty()) {
    std::cerr << "warning: plot " << name << " not drawn: " << error << "\n";
    return Plot{{}, "Plot \"" + title + "\" was not drawn: " + error, "plot-data/" + name + ".json"};
  }
  return Plot{name + ".png", caption, "plot-data/" + name + ".json"};
}

} // namespace harness::expanded_bed
