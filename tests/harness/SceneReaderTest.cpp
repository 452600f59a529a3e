// Scene reader: every class of bad input throws SceneError naming file, line, table and key
// and what is allowed (issue 2, item 2); a good scene reads into the expected SI values.
#include "harness/SceneReader.hpp"
#include "lbm/LbmFluidModel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

// A valid two-particle scene; tests break one thing at a time by string replacement.
const std::string kGood = R"(# two spheres on a floor
effects = ["gravity", "hertz_mindlin", "sliding_friction"]

[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.01, 0.01, 0.02]
periodic = ["x", "y"]

[[materials]]
name = "glass"
density = 2500.0
young_modulus = 1e7
poisson_ratio = 0.3
restitution = 0.5
sliding_friction = 0.5

[[walls]]
name = "floor"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]

[[particles]]
source = "list"
positions = [[0.005, 0.005, 0.002], [0.005, 0.005, 0.006]]
radius = 0.001

[gravity]
acceleration = [0.0, 0.0, -9.81]

[run]
duration = 0.01
rayleigh_fraction = 0.2

[output]
interval = 0.001
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

struct Expected {
  int line;
  std::string table;
  std::string key;
  std::vector<std::string> says; // substrings of the message
};

void expectError(const std::string& text, const Expected& e) {
  try {
    harness::parseScene(text, "scene.toml", ".");
    FAIL() << "no SceneError for a scene expected to fail at line " << e.line;
  } catch (const harness::SceneError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.file(), "scene.toml") << message;
    EXPECT_EQ(error.line(), e.line) << message;
    EXPECT_EQ(error.table(), e.table) << message;
    EXPECT_EQ(error.key(), e.key) << message;
    EXPECT_NE(message.find("scene.toml:" + std::to_string(e.line) + ":"), std::string::npos) << message;
    for (const auto& s : e.says)
      EXPECT_NE(message.find(s), std::string::npos) << "missing \"" << s << "\" in: " << message;
  }
}

TEST(SceneReader, ReadsGoodScene) {
  const dem::Scene scene = harness::parseScene(kGood, "scene.toml", ".");
  ASSERT_EQ(scene.particles.size(), 2u);
  EXPECT_DOUBLE_EQ(scene.particles[1].position.z, 0.006);
  EXPECT_DOUBLE_EQ(scene.particles[0].radius, 0.001);
  EXPECT_TRUE(scene.domain.periodic[0] && scene.domain.periodic[1] && !scene.domain.periodic[2]);
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_DOUBLE_EQ(scene.materials[0].poissonRatio, 0.3);
  EXPECT_DOUBLE_EQ(scene.materials[0].slidingFriction, 0.5);
  EXPECT_TRUE(scene.effects.gravity && scene.effects.hertzMindlin && scene.effects.slidingFriction);
  EXPECT_FALSE(scene.effects.rollingFriction || scene.effects.vanDerWaals);
  ASSERT_EQ(scene.walls.size(), 1u);
  EXPECT_EQ(scene.walls[0].name, "floor");
  EXPECT_DOUBLE_EQ(*scene.run.rayleighFraction, 0.2);
  EXPECT_FALSE(scene.run.timeStep);
  EXPECT_DOUBLE_EQ(scene.run.outputInterval, 0.001);
  EXPECT_FALSE(harness::parseSceneFile(kGood, "scene.toml", ".").fluid);
  EXPECT_EQ(scene.sourceText, kGood);
}

TEST(SceneReader, UnknownKeySuggestsClosest) {
  const auto text = replaced(kGood, "poisson_ratio = 0.3", "poison_ratio = 0.3");
  expectError(text, {lineOf(text, "poison_ratio"),
                     "materials[0]",
                     "poison_ratio",
                     {"unknown key", "did you mean poisson_ratio?"}});
}

TEST(SceneReader, UnknownTopLevelTableSuggestsClosest) {
  const auto text = kGood + "\n[outptu]\ninterval = 1.0\n";
  expectError(text, {lineOf(text, "[outptu]"), "", "outptu", {"unknown key", "did you mean output?"}});
}

TEST(SceneReader, MissingKeyNamesItAndTheTable) {
  const auto text = replaced(kGood, "density = 2500.0\n", "");
  expectError(text,
              {lineOf(text, "[[materials]]"), "materials[0]", "", {"missing key density", "0 < density"}});
}

TEST(SceneReader, WrongType) {
  const auto text = replaced(kGood, "young_modulus = 1e7", "young_modulus = \"1e7\"");
  expectError(
      text,
      {lineOf(text, "young_modulus"), "materials[0]", "young_modulus", {"expected a number, got a string"}});
}

TEST(SceneReader, PoissonRatioOutOfRange) {
  const auto text = replaced(kGood, "poisson_ratio = 0.3", "poisson_ratio = 0.6");
  expectError(text, {lineOf(text, "poisson_ratio"),
                     "materials[0]",
                     "poisson_ratio",
                     {"0.6 is out of range", "0 < poisson_ratio < 0.5"}});
}

TEST(SceneReader, RestitutionOutOfRange) {
  const auto text = replaced(kGood, "restitution = 0.5", "restitution = 1.2");
  expectError(
      text,
      {lineOf(text, "restitution"), "materials[0]", "restitution", {"out of range", "0 < restitution <= 1"}});
}

TEST(SceneReader, NonPositiveRadius) {
  const auto text = replaced(kGood, "radius = 0.001", "radius = 0.0");
  expectError(text, {lineOf(text, "radius = 0.0"), "particles[0]", "radius", {"0 < radius"}});
}

TEST(SceneReader, OverlappingParticles) {
  const auto text = replaced(kGood, "[0.005, 0.005, 0.006]", "[0.005, 0.005, 0.0035]");
  expectError(text, {lineOf(text, "positions"),
                     "particles[0]",
                     "positions",
                     {"particle 0", "overlaps particle 1", "overlap_tolerance"}});
}

TEST(SceneReader, OverlapAcrossPeriodicBoundary) {
  auto text = replaced(kGood, "[0.005, 0.005, 0.002], [0.005, 0.005, 0.006]",
                       "[0.0005, 0.005, 0.002], [0.0095, 0.005, 0.002]");
  text = replaced(text, "radius = 0.001", "radius = 0.0009");
  expectError(text, {lineOf(text, "positions"), "particles[0]", "positions", {"overlaps particle 1"}});
}

TEST(SceneReader, ParticleOutsideDomain) {
  const auto text = replaced(kGood, "[0.005, 0.005, 0.006]", "[0.005, 0.005, 0.0195]");
  expectError(text, {lineOf(text, "positions"),
                     "particles[0]",
                     "positions",
                     {"particle 1", "outside the domain along z", "from 0 to 0.02"}});
}

TEST(SceneReader, ParticleBehindWall) {
  auto text = replaced(kGood, "point = [0.0, 0.0, 0.0]", "point = [0.0, 0.0, 0.0025]");
  expectError(text,
              {lineOf(text, "positions"), "particles[0]", "positions", {"particle 0", "wall \"floor\""}});
}

TEST(SceneReader, ParametersForAnEffectNotListedNameTheEffect) {
  const auto text = kGood + "\n[van_der_waals]\nhamaker = 6.5e-21\n";
  expectError(text,
              {lineOf(text, "[van_der_waals]"), "van_der_waals", "", {"not listed", "\"van_der_waals\"]"}});
}

TEST(SceneReader, MaterialParameterOfAnEffectNotListed) {
  const auto text =
      replaced(kGood, "sliding_friction = 0.5", "sliding_friction = 0.5\nrolling_friction = 0.1");
  expectError(text, {lineOf(text, "rolling_friction ="),
                     "materials[0]",
                     "rolling_friction",
                     {"effect \"rolling_friction\"", "not listed", "add \"rolling_friction\" to effects"}});
}

TEST(SceneReader, UnknownEffectListsAllowed) {
  const auto text = replaced(kGood, "\"sliding_friction\"]", "\"sliding_fricton\"]");
  expectError(text,
              {lineOf(text, "effects ="),
               "",
               "effects",
               {"\"sliding_fricton\" is not allowed", "did you mean \"sliding_friction\"", "van_der_waals"}});
}

TEST(SceneReader, UnknownFluidModelListsAllowed) {
  const auto text = kGood + "\n[fluid]\nmodel = \"cfd\"\n";
  expectError(text,
              {lineOf(text, "model = \"cfd\""), "fluid", "model", {"\"cfd\" is not allowed", "\"none\""}});
}

TEST(SceneReader, FluidOverrideNotInBuild) {
  harness::SceneReadOptions options;
  options.fluidOverride = "nosuchmodel";
  try {
    harness::parseScene(kGood, "scene.toml", ".", options);
    FAIL() << "no error";
  } catch (const harness::SceneError& e) {
    EXPECT_EQ(e.table(), "fluid");
    EXPECT_NE(std::string(e.what()).find("allowed: \"none\""), std::string::npos) << e.what();
  }
}

TEST(SceneReader, TimeStepAndRayleighFractionAreExclusive) {
  const auto both = replaced(kGood, "rayleigh_fraction = 0.2", "rayleigh_fraction = 0.2\ntime_step = 1e-6");
  expectError(both, {lineOf(both, "time_step"), "run", "time_step", {"not both"}});
  const auto neither = replaced(kGood, "rayleigh_fraction = 0.2\n", "");
  expectError(neither, {lineOf(neither, "[run]"), "run", "", {"rayleigh_fraction", "time_step"}});
}

TEST(SceneReader, UnknownParticleSourceListsAllowed) {
  const auto text = replaced(kGood, "source = \"list\"", "source = \"lattise\"");
  expectError(text,
              {lineOf(text, "source ="), "particles[0]", "source", {"did you mean \"lattice\"", "\"csv\""}});
}

TEST(SceneReader, MissingTableIsNamed) {
  const auto text = replaced(kGood, "[run]\nduration = 0.01\nrayleigh_fraction = 0.2\n", "");
  expectError(text, {1, "", "", {"missing table [run]"}});
}

TEST(SceneReader, DomainHiBelowLo) {
  const auto text = replaced(kGood, "hi = [0.01, 0.01, 0.02]", "hi = [0.01, -0.01, 0.02]");
  expectError(text, {lineOf(text, "hi = "), "domain", "hi", {"hi.y", "greater than lo.y"}});
}

TEST(SceneReader, TomlSyntaxErrorHasLine) {
  const auto text = replaced(kGood, "duration = 0.01", "duration = = 0.01");
  try {
    harness::parseScene(text, "scene.toml", ".");
    FAIL() << "no error";
  } catch (const harness::SceneError& e) {
    EXPECT_EQ(e.line(), lineOf(text, "duration = ="));
    EXPECT_NE(std::string(e.what()).find("TOML syntax error"), std::string::npos);
  }
}

TEST(SceneReader, LatticeSource) {
  auto text =
      replaced(kGood, "source = \"list\"\npositions = [[0.005, 0.005, 0.002], [0.005, 0.005, 0.006]]\n",
               "source = \"lattice\"\nlattice = \"fcc\"\ncells = [2, 2, 1]\ncell_size = 0.005\n"
               "origin = [0.0, 0.0, 0.0015]\n");
  text = replaced(text, "hi = [0.01, 0.01, 0.02]", "hi = [0.01, 0.01, 0.02]");
  const dem::Scene scene = harness::parseScene(text, "scene.toml", ".");
  EXPECT_EQ(scene.particles.size(), 16u); // 4 spheres per FCC cell, 2 x 2 x 1 cells
}

} // namespace

namespace {

TEST(SceneReader, FluidModelNeedsItsTable) {
  const auto text = kGood + "\n[fluid]\nmodel = \"lbm\"\nviscosity = 1.8e-5\ndensity = 1.2\n";
  expectError(text, {1, "", "", {"fluid model \"lbm\" needs its table [lbm]"}});
}

TEST(SceneReader, FluidModelTableKeysAreChecked) {
  const auto text = kGood + "\n[fluid]\nmodel = \"lbm\"\nviscosity = 1.8e-5\ndensity = 1.2\n"
                            "[lbm]\nexpected_speed = 0.01\ntau = 7.0\n";
  expectError(text, {lineOf(text, "tau = 7.0"), "lbm", "tau", {"0.5 < tau <= 5"}});
  const auto other = kGood + "\n[pnm]\nfluid_time_step = 1e-4\nconductnce = \"x\"\n";
  expectError(other, {lineOf(other, "conductnce"), "pnm", "conductnce", {"did you mean conductance?"}});
}

TEST(SceneReader, FluidOverrideSelectsTheModel) {
  const auto text = kGood + "\n[fluid]\nviscosity = 1.8e-5\ndensity = 1.2\n[lbm]\nexpected_speed = 0.01\n"
                            "resolution = 8\n";
  EXPECT_FALSE(harness::parseSceneFile(text, "scene.toml", ".").fluid);
  harness::SceneReadOptions options;
  options.fluidOverride = "lbm";
  const harness::SceneFile file = harness::parseSceneFile(text, "scene.toml", ".", options);
  ASSERT_TRUE(file.fluid);
  EXPECT_EQ(file.fluid->model, "lbm");
  const auto& config = std::any_cast<const lbm::LbmFluidConfig&>(file.fluid->config);
  EXPECT_DOUBLE_EQ(config.options.resolution, 8.0);
  EXPECT_DOUBLE_EQ(config.expectedSpeed, 0.01);
  EXPECT_DOUBLE_EQ(file.fluid->viscosity, 1.8e-5);
}

} // namespace

namespace {

const std::string kSources = R"(effects = ["gravity", "hertz_mindlin"]
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.01, 0.01, 0.03]
periodic = ["x", "y"]
[[materials]]
name = "glass"
density = 2500.0
young_modulus = 1e7
poisson_ratio = 0.3
restitution = 0.5
[run]
duration = 0.01
time_step = 1e-5
)";

TEST(SceneReader, DepositionSourceInsertsLooselyAndSetsSettling) {
  const auto text = kSources + "[[particles]]\nsource = \"deposition\"\nradius = 5e-4\ncount = 100\n"
                               "solid_fraction = 0.2\nseed = 3\nsettle_time = 0.05\n";
  const harness::SceneFile file = harness::parseSceneFile(text, "scene.toml", ".");
  const dem::Scene& scene = file.scene;
  ASSERT_TRUE(file.settling);
  EXPECT_DOUBLE_EQ(file.settling->duration, 0.05);
  // The insertion layer is sized for 100 spheres at solid fraction 0.2: the generator fills it
  // to that fraction, so the count is 100 up to rounding of the layer.
  EXPECT_NEAR(static_cast<double>(scene.particles.size()), 100.0, 3.0);
  double top = 0.0;
  for (const auto& p : scene.particles)
    top = std::max(top, p.position.z + p.radius);
  const double layer = 100 * 4.0 / 3.0 * M_PI * std::pow(5e-4, 3) / (0.2 * 1e-4);
  EXPECT_LE(top, layer * 1.0001);
}

TEST(SceneReader, DepositionNeedsGravity) {
  auto text =
      replaced(kSources, "effects = [\"gravity\", \"hertz_mindlin\"]", "effects = [\"hertz_mindlin\"]");
  text += "[[particles]]\nsource = \"deposition\"\nradius = 5e-4\nseed = 3\n";
  expectError(
      text,
      {lineOf(text, "source = \"deposition\""), "particles[0]", "source", {"needs effect \"gravity\""}});
}

TEST(SceneReader, RandomSourceReachesTargetPorosity) {
  const auto text = kSources + "[[particles]]\nsource = \"random\"\nporosity = 0.7\nradius = 1e-3\nseed = 5\n"
                               "lo = [0.0, 0.0, 0.0]\nhi = [0.01, 0.01, 0.01]\n";
  const dem::Scene scene = harness::parseScene(text, "scene.toml", ".");
  double solid = 0.0;
  for (const auto& p : scene.particles)
    solid += 4.0 / 3.0 * M_PI * std::pow(p.radius, 3);
  EXPECT_NEAR(1.0 - solid / 1e-6, 0.7, 1e-9); // the generator scales radii to the exact solid volume
}

TEST(SceneReader, CsvSourceResolvesRelativeToTheScene) {
  const auto dir = std::filesystem::temp_directory_path() / ("porebench_csv_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bed.csv") << "x,y,z,r\n0.002,0.002,0.002,0.001\n0.006,0.006,0.002,0.001\n";
  const auto text = kSources + "[[particles]]\nsource = \"csv\"\nfile = \"bed.csv\"\nfixed = true\n";
  const dem::Scene scene = harness::parseScene(text, "scene.toml", dir);
  ASSERT_EQ(scene.particles.size(), 2u);
  EXPECT_TRUE(scene.particles[1].fixed);
  EXPECT_DOUBLE_EQ(scene.particles[1].position.x, 0.006);
  const auto missing = kSources + "[[particles]]\nsource = \"csv\"\nfile = \"nothere.csv\"\n";
  expectError(missing, {lineOf(missing, "file = "), "particles[0]", "file", {"nothere.csv"}});
  std::filesystem::remove_all(dir);
}

} // namespace
