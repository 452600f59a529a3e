// Scene overrides (harness/SceneOverrides.hpp, SceneReadOptions::overrides): a good override
// changes exactly the value it names, bit for bit; an override of a key the schema does not have,
// or of the wrong type, gives the reader's own error naming the override and the file's line;
// problems of the override itself (no such array entry, not a TOML literal) are SceneErrors too.
#include "harness/SceneOverrides.hpp"

#include "harness/SceneReader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace {

const std::string kScene = R"(effects = ["hertz_mindlin"]

[domain]
lo = [-0.01, -0.01, -0.01]
hi = [0.01, 0.01, 0.01]

[[materials]]
name = "glass"
density = 2500.0
young_modulus = 1e7
poisson_ratio = 0.3
restitution = 0.7

[[particles]]
source = "list"
positions = [[-0.0011, 0.0, 0.0], [0.0011, 0.0, 0.0]]
velocities = [[0.25, 0.0, 0.0], [-0.25, 0.0, 0.0]]
radius = 0.001

[run]
duration = 0.001
time_step = 1e-6
)";

int lineOf(const std::string& needle) {
  const auto at = kScene.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(kScene.begin(), kScene.begin() + static_cast<long>(at), '\n'));
}

dem::Scene read(const harness::SceneOverrideList& overrides) {
  harness::SceneReadOptions options;
  options.overrides = overrides;
  return harness::parseScene(kScene, "scene.toml", ".", options);
}

harness::SceneError readError(const harness::SceneOverrideList& overrides) {
  try {
    read(overrides);
  } catch (const harness::SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no SceneError";
  return harness::SceneError("", 0, "", "", "");
}

TEST(SceneOverrides, ReplaceValuesOfTablesArraysAndVectors) {
  const dem::Scene s = read({{"materials.0.restitution", "0.3"},
                             {"run.duration", "0.01"},
                             {"particles.0.velocities", "[[0.5, 0.0, 0.0], [-0.5, 0.0, 0.0]]"},
                             {"particles.0.positions.1", "[0.0012, 0.0, 0.0]"}});
  EXPECT_EQ(s.materials[0].restitution, 0.3);
  EXPECT_EQ(s.materials[0].density, 2500.0); // untouched
  EXPECT_EQ(s.run.duration, 0.01);
  EXPECT_EQ(s.particles[0].velocity.x, 0.5);
  EXPECT_EQ(s.particles[1].velocity.x, -0.5);
  EXPECT_EQ(s.particles[1].position.x, 0.0012);
  EXPECT_EQ(s.particles[0].position.x, -0.0011);
}

TEST(SceneOverrides, AddMissingKeysAndTablesThenTheLastOneWins) {
  harness::SceneReadOptions options;
  options.overrides = {{"domain.overlap_tolerance", "0.2"},
                       {"output.hdf5", "false"},
                       {"materials.0.restitution", "0.5"},
                       {"materials.0.restitution", "0.9"}};
  const harness::SceneFile f = harness::parseSceneFile(kScene, "scene.toml", ".", options);
  EXPECT_FALSE(f.output.hdf5);
  EXPECT_EQ(f.scene.materials[0].restitution, 0.9);
}

TEST(SceneOverrides, WithoutOverridesTheSceneTextIsTheFile) {
  EXPECT_EQ(read({}).sourceText, kScene);
  EXPECT_EQ(read({{"run.duration", "0.01"}}).sourceText, kScene + "\n# --set run.duration=0.01\n");
}

TEST(SceneOverrides, LiteralsReadBackAsTheSameDouble) {
  // Values a suite computes (a time step t_c/200, 0.1 x 3, 1.05 R) must reach the scene unchanged.
  for (const double v : {1.5e-3 / 200.0, 0.1 * 3.0, 1e-3 * 1.05, 1.0, 1e20, 5e-324}) {
    const std::string literal = harness::tomlLiteral(v);
    EXPECT_NE(literal.find_first_of(".en"), std::string::npos) << literal << " must be a TOML float";
    const dem::Scene s = read({{"run.time_step", literal}});
    EXPECT_EQ(*s.run.timeStep, v) << literal;
  }
  const dem::Scene s =
      read({{"particles.0.velocities",
             harness::tomlLiteral(std::vector<dem::Vec3>{{0.1 * 3.0, 0.0, 0.0}, {-0.1 * 3.0, 0.0, 0.0}})}});
  EXPECT_EQ(s.particles[0].velocity.x, 0.1 * 3.0);
  EXPECT_EQ(s.particles[1].velocity.x, -0.1 * 3.0);
}

TEST(SceneOverrides, UnknownKeyGivesTheReadersErrorNamingTheOverride) {
  const harness::SceneError e = readError({{"materials.0.restitutoin", "0.7"}});
  const std::string message = e.what();
  EXPECT_EQ(e.table(), "materials[0]");
  EXPECT_EQ(e.key(), "restitutoin");
  EXPECT_EQ(e.line(), lineOf("[[materials]]")) << message; // the table it was added to
  EXPECT_NE(message.find("--set materials.0.restitutoin=0.7: unknown key (did you mean restitution?)"),
            std::string::npos)
      << message;
}

TEST(SceneOverrides, UnknownTableNamesTheOverride) {
  const harness::SceneError e = readError({{"runn.duration", "1.0"}});
  EXPECT_EQ(e.table(), "");
  EXPECT_EQ(e.key(), "runn");
  EXPECT_NE(std::string(e.what()).find("--set runn.duration=1.0: unknown key (did you mean run?)"),
            std::string::npos)
      << e.what();
}

TEST(SceneOverrides, TypeErrorNamesTheOverrideAndTheReplacedLine) {
  const harness::SceneError e = readError({{"materials.0.restitution", "\"high\""}});
  EXPECT_EQ(e.key(), "restitution");
  EXPECT_EQ(e.line(), lineOf("restitution = 0.7"));
  EXPECT_NE(
      std::string(e.what()).find("--set materials.0.restitution=\"high\": expected a number, got a string"),
      std::string::npos)
      << e.what();
  const harness::SceneError range = readError({{"materials.0.restitution", "1.5"}});
  EXPECT_NE(std::string(range.what()).find("--set materials.0.restitution=1.5: 1.5 is out of range"),
            std::string::npos)
      << range.what();
}

TEST(SceneOverrides, ProblemsOfTheOverrideItself) {
  const auto says = [](const harness::SceneOverrideList& o, const std::string& text) {
    const std::string message = readError(o).what();
    EXPECT_NE(message.find(text), std::string::npos) << message;
  };
  says({{"materials.1.restitution", "0.5"}}, "there is no entry 1; materials has 1 entry");
  says({{"materials.restitution", "0.5"}}, "materials is an array; select an entry by its index");
  says({{"run.duration.value", "1.0"}}, "duration is a value, not a table");
  says({{"run.duration", "short"}}, "--set run.duration=short: the value is not a TOML literal");
  says({{"run.duration", "1.0\nx = 2"}}, "the value is not a TOML literal");
  says({{"run..duration", "1.0"}}, "an empty key in the path");
}

TEST(SceneOverrides, ErrorsNotAboutAnOverrideAreUnchanged) {
  harness::SceneReadOptions options;
  options.overrides = {{"run.duration", "0.01"}};
  std::string bad = kScene;
  bad.replace(bad.find("poisson_ratio"), 13, "poison_ratio");
  try {
    harness::parseScene(bad, "scene.toml", ".", options);
    FAIL() << "no SceneError";
  } catch (const harness::SceneError& e) {
    EXPECT_EQ(std::string(e.what()).find("--set"), std::string::npos) << e.what();
    EXPECT_EQ(e.key(), "poison_ratio");
  }
}

TEST(SceneOverrides, ParseAssignmentSplitsAtTheFirstEquals) {
  EXPECT_EQ(harness::parseAssignment("fluid.model=\"a=b\""),
            (std::pair<std::string, std::string>{"fluid.model", "\"a=b\""}));
  EXPECT_THROW(harness::parseAssignment("run.duration"), std::invalid_argument);
  EXPECT_THROW(harness::parseAssignment("=1"), std::invalid_argument);
}

} // namespace
