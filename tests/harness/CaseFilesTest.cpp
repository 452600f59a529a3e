// The case files under cases/: every scene (all cases/**/*.toml but the suites' suite.toml data
// files) reads and validates with the scene reader, so a broken case file fails CI; every
// suite.toml parses. The two fluid scenes of cases/fluid/ run through the real `porebench run`
// and their summary.json is checked against a permeability reference (a few seconds each):
//   pnm_fixed_bed.toml     [pnm]: Darcy k of a fixed random bed against Kozeny-Carman
//   lbm_sphere_array.toml  [lbm]: superficial velocity through an SC array against Zick & Homsy
#include "harness/suites/CaseFiles.hpp"

#include "harness/Json.hpp"
#include "harness/Output.hpp"
#include "harness/SceneReader.hpp"
#include "reference/kozeny_carman/kozeny_carman.hpp"
#include "reference/zick_homsy/zick_homsy.hpp"

#include <gtest/gtest.h>
#include <toml.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> caseFiles(bool scenes) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(harness::sourceDir() / "cases"))
    if (entry.is_regular_file() && entry.path().extension() == ".toml" &&
        (entry.path().filename() == "suite.toml") != scenes)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CaseFiles, EverySceneReadsAndValidates) {
  const auto files = caseFiles(true);
  EXPECT_GE(files.size(), 12u);
  for (const auto& file : files) {
    try {
      const dem::Scene scene = harness::readScene(file);
      EXPECT_FALSE(scene.particles.empty()) << file;
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(CaseFiles, EverySuiteDataFileParses) {
  for (const auto& file : caseFiles(false)) {
    const std::string relative = fs::relative(file, harness::sourceDir() / "cases").string();
    EXPECT_NO_THROW(harness::SuiteData{relative}) << file;
  }
}

// Runs `porebench run` on cases/<relative> and returns the one case's metrics.
std::map<std::string, double> runCase(const std::string& relative) {
  const fs::path out = fs::temp_directory_path() / ("porebench_case_" + fs::path(relative).stem().string() +
                                                    "_" + std::to_string(getpid()));
  fs::remove_all(out);
  const std::string command = std::string(POREBENCH_EXE) + " run " + harness::caseFile(relative).string() +
                              " --threads 1 --out " + out.string() + " > " + out.string() + ".log 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log(out.string() + ".log");
  std::stringstream console;
  console << log.rdbuf();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << console.str();
  std::ifstream in(out / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  const auto cases = harness::casesFromSummary(harness::Json::parse(text.str()));
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
  return cases.at(0).metrics;
}

TEST(CaseRuns, PnmFixedBedPermeability) {
  const std::string relative = "fluid/pnm_fixed_bed.toml";
  const toml::value scene = toml::parse(harness::caseFile(relative).string());
  const double mu = toml::find<double>(scene, "fluid", "viscosity");
  const double dp = toml::find<double>(scene, "pnm", "pressure_drop");
  const double d = 2.0 * toml::find<double>(scene, "particles", 0, "radius");
  const auto lo = toml::find<std::vector<double>>(scene, "domain", "lo");
  const auto hi = toml::find<std::vector<double>>(scene, "domain", "hi");
  const auto m = runCase(relative);
  const double eps = m.at("fluid_porosity");
  const double superficial = eps * m.at("fluid_mean_velocity_z_m_s"); // the model reports interstitial
  const double k = mu * superficial * (hi[2] - lo[2]) / dp;           // Darcy
  const double ratio = k / (reference::kozeny_carman::permeabilityOverD2(eps) * d * d);
  EXPECT_GT(ratio, 0.5) << "k = " << k << " m^2";
  EXPECT_LT(ratio, 1.0) << "k = " << k << " m^2";
  EXPECT_LT(m.at("fluid_last_mass_residual_rel"), 1e-9);
}

TEST(CaseRuns, LbmSphereArrayPermeability) {
  const std::string relative = "fluid/lbm_sphere_array.toml";
  const toml::value scene = toml::parse(harness::caseFile(relative).string());
  const double mu = toml::find<double>(scene, "fluid", "viscosity");
  const double g = toml::find<std::vector<double>>(scene, "lbm", "body_force").at(2);
  const double r = toml::find<double>(scene, "particles", 0, "radius");
  const double cell = toml::find<double>(scene, "particles", 0, "cell_size");
  const double phi = 4.0 / 3.0 * std::numbers::pi * r * r * r / (cell * cell * cell);
  const auto m = runCase(relative);
  const double superficial = (1.0 - phi) * m.at("fluid_mean_velocity_z_m_s");
  const double darcy = reference::zick_homsy::permeabilityOverD2(phi) * 4.0 * r * r * g / mu;
  EXPECT_NEAR(superficial / darcy, 1.0, 0.10) << "U_s = " << superficial << " m/s, Darcy " << darcy;
  EXPECT_LT(m.at("fluid_mach_max_sampled"), 0.1);
}

} // namespace
