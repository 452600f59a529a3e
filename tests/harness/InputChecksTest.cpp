// Every input checked where it enters (issue 14, item 1): the packing CSV and the options of
// `porebench permeability` run through the real binary (exit code 2, the message names the file and
// line or the option and what is allowed, the output folder stays empty), and the same particle
// checks on a scene's list, a scene's CSV and its generated packings through the reader.
#include "harness/LatticeMemory.hpp"
#include "harness/Output.hpp"
#include "harness/SceneReader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("porebench_input_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  return dir;
}

struct Result {
  int exitCode;
  std::string output;
};

Result porebench(const std::string& args, const fs::path& dir) {
  const fs::path log = dir / "console.txt";
  const std::string command = std::string(POREBENCH_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// Four 1 mm spheres in a 1 cm box, well apart.
const std::string kGoodCsv = "x,y,z,r\n"
                             "0.0025,0.0025,0.0025,0.001\n"
                             "0.0075,0.0025,0.0025,0.001\n"
                             "0.0025,0.0075,0.0075,0.001\n"
                             "0.0075,0.0075,0.0075,0.001\n";

struct BadPermeability {
  const char* what;
  std::string csv;     // the packing file's text
  std::string options; // after --packing FILE
  std::string says;    // part of the message; "FILE" stands for the packing's path
};

std::string withPath(std::string text, const std::string& path) {
  for (auto at = text.find("FILE"); at != std::string::npos; at = text.find("FILE", at + path.size()))
    text.replace(at, 4, path);
  return text;
}

// Runs `porebench <command> --packing <the case's CSV> <options> <extra> --json out/<json>` and checks
// what every refused input must give: exit 2, the expected message (FILE replaced by the CSV's path),
// and an output folder left empty. Shared by the permeability and the drag command.
void expectRefusedAndNothingWritten(const std::string& command, const BadPermeability& bad,
                                    const std::string& scratchName, const std::string& extra,
                                    const std::string& json) {
  const fs::path dir = scratch(scratchName);
  const fs::path csv = dir / "bed.csv";
  std::ofstream(csv, std::ios::binary) << bad.csv;
  const Result r = porebench(command + " --packing " + csv.string() + " " + bad.options + extra + " --json " +
                                 (dir / "out" / json).string(),
                             dir);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  const std::string says = withPath(bad.says, csv.string());
  EXPECT_NE(r.output.find(says), std::string::npos) << "expected \"" << says << "\" in: " << r.output;
  EXPECT_TRUE(fs::is_empty(dir / "out")) << "a refused input must write nothing";
  fs::remove_all(dir);
}

class PermeabilityBadInput : public ::testing::TestWithParam<BadPermeability> {};

TEST_P(PermeabilityBadInput, ExitsTwoNamesFileLineOrOptionAndWritesNothing) {
  expectRefusedAndNothingWritten("permeability", GetParam(), GetParam().what, "", "k.json");
}

const std::string kBox = "--box 0,0,0,0.01,0.01,0.01";

INSTANTIATE_TEST_SUITE_P(
    Inputs, PermeabilityBadInput,
    ::testing::Values(
        BadPermeability{"nan_coordinate", "x,y,z,r\n0.005,nan,0.005,0.001\n", kBox,
                        "FILE:2: column 2 (y): 'nan' is not finite; allowed: a finite decimal number"},
        BadPermeability{"inf_radius", "x,y,z,r\n0.005,0.005,0.005,inf\n", kBox,
                        "FILE:2: column 4 (r): 'inf' is not finite"},
        BadPermeability{"negative_radius", kGoodCsv + "0.005,0.005,0.005,-0.001\n", kBox,
                        "FILE:6: column 4 (r): radius -0.001 is not positive; allowed: r > 0"},
        BadPermeability{"zero_radius", "x,y,z,r\n0.005,0.005,0.005,0\n", kBox,
                        "FILE:2: column 4 (r): radius 0 is not positive"},
        BadPermeability{"not_a_number", "x,y,z,r\n0.005,0.005,five,0.001\n", kBox,
                        "FILE:2: column 3 (z): 'five' is not a number"},
        BadPermeability{"missing_column", "x,y,z,r\n0.005,0.005,0.005\n", kBox,
                        "FILE:2: column 4 (r): missing; found 3 columns, allowed: exactly 4 (x,y,z,r)"},
        BadPermeability{"extra_column", "x,y,z,r\n0.005,0.005,0.005,0.001,7\n", kBox,
                        "FILE:2: column 5: more than 4 columns"},
        BadPermeability{"wrong_header", "x,y,r\n0.005,0.005,0.001\n", kBox,
                        "FILE:1: expected the header 'x,y,z,r'"},
        BadPermeability{"empty_file", "", kBox, "FILE:0: empty file"},
        BadPermeability{"header_only", "x,y,z,r\n", kBox, "FILE:1: no spheres after the header"},
        BadPermeability{"not_text", std::string("x,y,z,r\n0.005,0.0\0\x01\x02", 20) + ",0.001\n", kBox,
                        "FILE:2: column 10: byte 0x00: not a text file"},
        BadPermeability{"outside_box", kGoodCsv + "0.005,0.005,0.0095,0.001\n", kBox,
                        "FILE:6: [x,y,z,r] z: sphere 4: centre z = 0.0095 m, radius 0.001 m lies outside"},
        BadPermeability{"duplicate", kGoodCsv + "0.0075,0.0025,0.0025,0.001\n", kBox,
                        "FILE:6: [x,y,z,r]: sphere 4: is a duplicate of particle 1 (FILE line 3)"},
        BadPermeability{"overlap", kGoodCsv + "0.0075,0.0025,0.004,0.001\n", kBox,
                        "FILE:3: [x,y,z,r]: sphere 1: overlaps particle 4 (FILE line 6) by 0.5 of the "
                        "smaller radius; allowed: up to --overlap-tolerance = 0.01"},
        BadPermeability{
            "overlap_periodic_image", "x,y,z,r\n0.0005,0.005,0.005,0.001\n0.0095,0.005,0.005,0.001\n",
            kBox + " --periodic x", "overlaps particle 1 (FILE line 3) by 1 of the smaller radius"},
        BadPermeability{"box_lo_above_hi", kGoodCsv, "--box 0,0,0.01,0.01,0.01,0",
                        "--box: z1 = 0 m is not above z0 = 0.01 m"},
        BadPermeability{"box_not_finite", kGoodCsv, "--box 0,0,0,0.01,inf,0.01",
                        "--box: \"inf\" (number 5) is not a finite number"},
        BadPermeability{"box_five_numbers", kGoodCsv, "--box 0,0,0,0.01,0.01", "--box wants 6"},
        BadPermeability{"unknown_periodic_axis", kGoodCsv, kBox + " --periodic x,w",
                        "--periodic: \"w\" is not an axis; allowed: x, y, z"},
        BadPermeability{"unknown_flow_axis", kGoodCsv, kBox + " --axis w", "--axis"},
        BadPermeability{"periodic_does_not_tile",
                        "x,y,z,r\n0.0025,0.0025,0.001,0.001\n0.0075,0.0075,0.001,0.001\n",
                        kBox + " --periodic z",
                        "--periodic z: FILE: the packing does not tile the box along "
                        "periodic axis z"},
        BadPermeability{"lattice_larger_than_memory", kGoodCsv, kBox + " --fluid lbm --resolution 1e5",
                        "--resolution 100000: the LBM lattice would need about"},
        BadPermeability{"unknown_setting", kGoodCsv, kBox + " --set conductanse=1", "conductanse"},
        BadPermeability{"bad_tolerance", kGoodCsv, kBox + " --overlap-tolerance 0.7",
                        "--overlap-tolerance 0.7: allowed: 0 <= tolerance <= 0.5"}),
    [](const ::testing::TestParamInfo<BadPermeability>& info) { return std::string(info.param.what); });

TEST(PermeabilityInput, TheGoodPackingRunsAndWritesItsJson) {
  // The control: the same four spheres, options and folder give exit 0 and k.json, so the refusals
  // above come from what each case breaks.
  const fs::path dir = scratch("good");
  std::ofstream(dir / "bed.csv") << kGoodCsv;
  const Result r = porebench("permeability --packing " + (dir / "bed.csv").string() + " " + kBox +
                                 " --threads 1 --json " + (dir / "out" / "k.json").string(),
                             dir);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "k.json")) << r.output;
  fs::remove_all(dir);
}

// --- `porebench drag` and `porebench umb`: the same list, as a new user would try it ----------------

// Eight 4 mm spheres on a simple-cubic lattice that tiles the 1 cm box (drag is periodic on x, y, z
// by default).
const std::string kTilingCsv = [] {
  std::string csv = "x,y,z,r\n";
  for (const char* x : {"0.0025", "0.0075"})
    for (const char* y : {"0.0025", "0.0075"})
      for (const char* z : {"0.0025", "0.0075"})
        csv += std::string(x) + "," + y + "," + z + ",0.002\n";
  return csv;
}();

class DragBadInput : public ::testing::TestWithParam<BadPermeability> {};

TEST_P(DragBadInput, ExitsTwoNamesFileLineOrOptionAndWritesNothing) {
  expectRefusedAndNothingWritten("drag", GetParam(), "drag_" + std::string(GetParam().what), " --threads 1",
                                 "drag.json");
}

const std::string kDragBox = "--box 0,0,0,0.01,0.01,0.01 --reynolds 1";

INSTANTIATE_TEST_SUITE_P(
    Inputs, DragBadInput,
    ::testing::Values(
        BadPermeability{"box_lo_not_below_hi", kTilingCsv, "--box 0.01,0,0,0.01,0.01,0.01 --reynolds 1",
                        "--box: x1 = 0.01 m is not above x0 = 0.01 m"},
        BadPermeability{"unknown_periodic_axis", kTilingCsv, kDragBox + " --periodic x,w",
                        "--periodic: \"w\" is not an axis; allowed: x, y, z"},
        BadPermeability{"unknown_flow_axis", kTilingCsv, kDragBox + " --axis w", "--axis"},
        BadPermeability{"periodic_does_not_tile", kGoodCsv, kDragBox,
                        "FILE: the packing does not tile the box along periodic axis"},
        BadPermeability{"lattice_larger_than_memory", kTilingCsv, kDragBox + " --fluid lbm --resolution 1e5",
                        "--resolution 100000: the LBM lattice would need about"},
        BadPermeability{"empty_file", "", kDragBox, "FILE:0: empty file"},
        BadPermeability{"not_text", std::string("x,y,z,r\n0.0025,0.0025,\0\x02,0.002\n", 31), kDragBox,
                        "not a text file"},
        BadPermeability{"missing_column", "x,y,z\n0.0025,0.0025,0.0025\n", kDragBox,
                        "FILE:1: expected the header 'x,y,z,r'"},
        BadPermeability{"reynolds_not_finite", kTilingCsv, "--box 0,0,0,0.01,0.01,0.01 --reynolds nan",
                        "--reynolds: allowed: 0 < Re <= 1000"}),
    [](const ::testing::TestParamInfo<BadPermeability>& info) { return std::string(info.param.what); });

TEST(UmbBadInput, NonFiniteOrOverflowingValuesExitTwo) {
  const fs::path dir = scratch("umb");
  const std::string good = "umb --hamaker 6.5e-21 --diameter 96e-6 --density 2460 --porosity 0.462";
  EXPECT_EQ(porebench(good, dir).exitCode, 0) << "the control (paper Table 2 case 5)";
  const Result inf = porebench("umb --hamaker inf --diameter 96e-6 --density 2460 --porosity 0.462", dir);
  EXPECT_EQ(inf.exitCode, 2) << inf.output;
  EXPECT_NE(inf.output.find("--hamaker must be a finite positive number (got inf)"), std::string::npos)
      << inf.output;
  const Result nan = porebench("umb --hamaker 6.5e-21 --diameter 96e-6 --density 2460 --porosity nan", dir);
  EXPECT_EQ(nan.exitCode, 2) << nan.output;
  EXPECT_NE(nan.output.find("--porosity nan is outside the range"), std::string::npos) << nan.output;
  const Result huge =
      porebench("umb --hamaker 6.5e-21 --diameter 1e300 --density 1e300 --porosity 0.462 --json " +
                    (dir / "out" / "u.json").string(),
                dir);
  EXPECT_EQ(huge.exitCode, 2) << huge.output;
  EXPECT_NE(huge.output.find("the inputs make u_mb_m_s"), std::string::npos) << huge.output;
  EXPECT_TRUE(fs::is_empty(dir / "out"));
  fs::remove_all(dir);
}

// --- the same checks on a scene's particle sources (through the reader) -------------------------

const std::string kScene = R"(effects = ["hertz_mindlin"]
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.01, 0.01, 0.01]
[[materials]]
name = "glass"
density = 2500.0
young_modulus = 1.0e7
poisson_ratio = 0.3
restitution = 0.7
[[particles]]
SOURCE
[run]
duration = 0.001
rayleigh_fraction = 0.2
)";

std::string sceneWith(const std::string& source) {
  std::string s = kScene;
  return s.replace(s.find("SOURCE"), 6, source);
}

std::string readerError(const std::string& text, const fs::path& dir, std::size_t maxParticles = 10'000'000) {
  harness::SceneReadOptions options;
  options.maxParticles = maxParticles;
  try {
    harness::parseSceneFile(text, "s.toml", dir, options);
  } catch (const harness::SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneParticles, NonFiniteListPositionNamesTheEntry) {
  const std::string m =
      readerError(sceneWith("source = \"list\"\npositions = [[0.005, nan, 0.005]]\nradius = 0.001"), ".");
  EXPECT_NE(m.find("s.toml:13: [particles[0]] positions: particle 0 (entry 0 of this source): centre y = nan "
                   "is not finite"),
            std::string::npos)
      << m;
}

TEST(SceneParticles, DuplicateListEntriesAreRefusedAsDuplicates) {
  const std::string m = readerError(
      sceneWith("source = \"list\"\npositions = [[0.005, 0.005, 0.005], [0.005, 0.005, 0.005]]\nradius = "
                "0.001"),
      ".");
  EXPECT_NE(m.find("particle 1 (entry 1 of this source): is a duplicate of particle 0"), std::string::npos)
      << m;
}

TEST(SceneParticles, CsvRowProblemsNameTheSceneEntryAndTheCsvLine) {
  const fs::path dir = scratch("scene_csv");
  std::ofstream(dir / "bed.csv") << kGoodCsv << "0.005,0.005,0.0095,0.001\n";
  const std::string outside = readerError(sceneWith("source = \"csv\"\nfile = \"bed.csv\""), dir);
  EXPECT_NE(outside.find("s.toml:13: [particles[0]] file: particle 4 (" + (dir / "bed.csv").string() +
                         " line 6, column z): centre z = 0.0095 m"),
            std::string::npos)
      << outside;
  std::ofstream(dir / "bed.csv") << "x,y,z,r\n0.005,0.005,-inf,0.001\n";
  const std::string inf = readerError(sceneWith("source = \"csv\"\nfile = \"bed.csv\""), dir);
  EXPECT_NE(inf.find("s.toml:13: [particles[0]] file: cannot use this packing: " +
                     (dir / "bed.csv").string() + ":2: column 3 (z): '-inf' is not finite"),
            std::string::npos)
      << inf;
  fs::remove_all(dir);
}

TEST(SceneParticles, AGeneratedSourceBeyondTheParticleLimitIsRefusedBeforeItIsGenerated) {
  const std::string lattice = readerError(
      sceneWith("source = \"lattice\"\nlattice = \"fcc\"\nradius = 1e-9\ncells = [10000, 10000, 10000]\n"
                "cell_size = 1e-6"),
      ".");
  EXPECT_NE(lattice.find("[particles[0]] cells: this source makes 4e+12 particles"), std::string::npos)
      << lattice;
  EXPECT_NE(lattice.find("allowed: at most 10000000 particles"), std::string::npos) << lattice;
  const std::string random =
      readerError(sceneWith("source = \"random\"\nporosity = 0.5\nradius = 1e-5\nseed = 1"), ".");
  EXPECT_NE(random.find("[particles[0]] radius: this source makes 1.19e+08 particles"), std::string::npos)
      << random;
  // The same source under the limit is read (the control).
  EXPECT_EQ(readerError(sceneWith("source = \"random\"\nporosity = 0.7\nradius = 1e-3\nseed = 1"), "."),
            "no error");
}

TEST(SceneParticles, ARandomSourceGapAboveRandomClosePackingIsRefusedNamingTheKey) {
  // 0.5 (1 + 0.2/2)^3 = 0.666 of the inflated spheres: above 0.64, refused before any relaxation.
  const std::string wide = readerError(
      sceneWith("source = \"random\"\nporosity = 0.5\nradius = 1e-3\nseed = 1\nmin_gap = 0.2"), ".");
  EXPECT_NE(wide.find("[particles[0]] min_gap: a gap of 0.2 mean radii at porosity 0.5"), std::string::npos)
      << wide;
  EXPECT_NE(wide.find("allowed: (1 - porosity)(1 + min_gap/2)^3 <= 0.64"), std::string::npos) << wide;
  // The control: a gap the relaxation can open is read (0.4 x 1.06^3 = 0.48 with this box's walls).
  EXPECT_EQ(
      readerError(sceneWith("source = \"random\"\nporosity = 0.6\nradius = 1e-3\nseed = 1\nmin_gap = 0.12"),
                  "."),
      "no error");
}

// --- the memory a lattice needs (harness/LatticeMemory.hpp), for permeability and run -------------

TEST(LatticeMemory, TheEstimateCountsCellsAndTheAllowedResolutionFits) {
  // A 1 cm cube, 1 mm spheres, 10 cells per diameter: 100 cells per side, + 2 boundary layers on
  // each non-periodic axis; 19 doubles (one in-place lattice) + 16 B per cell.
  const dem::Box box{{0.0, 0.0, 0.0}, {0.01, 0.01, 0.01}};
  ASSERT_EQ(harness::populationLattices(), 1.0) << "the harness's LBM solver streams in place";
  const double perCell = 19.0 * 8.0 + 16.0;
  EXPECT_DOUBLE_EQ(harness::lbmLatticeBytes(box, {true, true, true}, 1e-3, 10.0, false), 1e6 * perCell);
  EXPECT_DOUBLE_EQ(harness::lbmLatticeBytes(box, {true, true, false}, 1e-3, 10.0, false),
                   1e4 * 102.0 * perCell);
  EXPECT_DOUBLE_EQ(harness::lbmLatticeBytes(box, {true, true, true}, 1e-3, 10.0, true),
                   1e6 * (19.0 * 4.0 + 16.0));
  // An absurd resolution is a huge number, not an overflow.
  EXPECT_GT(harness::lbmLatticeBytes(box, {false, false, false}, 1e-3, 1e7, false), 1e20);

  const double memory = 16.0 * 1073741824.0;
  EXPECT_EQ(harness::latticeMemoryProblem("--resolution 10", 10.0, 0.9 * memory, memory), "");
  EXPECT_EQ(harness::latticeMemoryProblem("--resolution 10", 10.0, 1e30, 0.0), "")
      << "unknown memory: no check";
  const double big = harness::lbmLatticeBytes(box, {true, true, true}, 1e-3, 1000.0, false);
  const std::string problem = harness::latticeMemoryProblem("--resolution 1000", 1000.0, big, memory);
  EXPECT_NE(problem.find("--resolution 1000: the LBM lattice would need about"), std::string::npos)
      << problem;
  EXPECT_NE(problem.find("(16 GiB)"), std::string::npos) << problem;
  // The resolution it allows does fit (within one cell per side of rounding).
  const auto at = problem.find("up to about ");
  ASSERT_NE(at, std::string::npos) << problem;
  const double allowed = std::stod(problem.substr(at + 12));
  EXPECT_LE(harness::lbmLatticeBytes(box, {true, true, true}, 1e-3, 0.99 * allowed, false), 0.9 * memory);
  EXPECT_GT(harness::lbmLatticeBytes(box, {true, true, true}, 1e-3, 1.01 * allowed, false), 0.9 * memory);
}

TEST(LatticeMemory, RunRefusesACoupledLatticeLargerThanMemoryFromTheFileOrFromSet) {
  // The smallest [lbm] scene (cases/fluid/lbm_sphere_array.toml) at 1e5 cells per diameter: exit 2,
  // the key and where it came from, nothing written. At its own resolution it runs
  // (CaseRuns.LbmSphereArrayPermeability, the control).
  const fs::path dir = scratch("lbm_memory");
  const fs::path scene = harness::sourceDir() / "cases" / "fluid" / "lbm_sphere_array.toml";
  const Result set = porebench(
      "run " + scene.string() + " --set lbm.resolution=1e5 --out " + (dir / "out" / "run").string(), dir);
  EXPECT_EQ(set.exitCode, 2) << set.output;
  EXPECT_NE(set.output.find(scene.string() + ":0: [lbm] resolution: 100000 cells per diameter (from --set "
                                             "lbm.resolution): the LBM lattice would need about"),
            std::string::npos)
      << set.output;
  EXPECT_NE(set.output.find("allowed: a resolution up to about"), std::string::npos) << set.output;
  EXPECT_TRUE(fs::is_empty(dir / "out")) << set.output;
  fs::remove_all(dir);
}

} // namespace
