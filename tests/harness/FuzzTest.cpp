// Bounded fuzz test (issue 14, item 3): a fixed seed and a fixed corpus (scenes of every particle
// source, with a fluid model, and packing CSVs), mutated in-process (numbers replaced by nan, inf,
// 0, negative and huge values, lines deleted, duplicated and swapped, bytes flipped and inserted,
// truncation, keys inserted), 3000 scenes through the scene reader and 1500 packings (with
// mutated options) through the permeability command's input path. Each input must either be read
// or be refused with SceneError or std::invalid_argument (what the commands turn into exit code
// 2); any other exception, a crash (and, in the sanitize build, any ASan/UBSan report) fails, and
// so does an input that takes more than 10 s (a hang). The first failing input is written to the
// test's scratch folder for reproduction. The reader's particle limit is lowered to 5000 so that a
// mutated radius cannot make one input slow.
#include "harness/PermeabilityInput.hpp"
#include "harness/SceneReader.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char* const kCorpus[] = {
    R"(effects = ["gravity", "hertz_mindlin", "sliding_friction"]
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
velocities = [[0.0, 0.0, 0.1], [0.0, 0.0, -0.1]]
radius = 0.001
[gravity]
acceleration = [0.0, 0.0, -9.81]
[run]
duration = 0.01
rayleigh_fraction = 0.2
[output]
interval = 0.001
hdf5 = false
)",
    R"(effects = ["hertz_mindlin"]
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.01, 0.01, 0.01]
periodic = ["x", "y", "z"]
overlap_tolerance = 0.02
[[materials]]
name = "glass"
density = 2500.0
young_modulus = 1.0e7
poisson_ratio = 0.3
restitution = 0.7
[[particles]]
source = "lattice"
lattice = "fcc"
radius = 0.001
cells = [2, 2, 2]
solid_fraction = 0.3
[run]
duration = 0.001
time_step = 1e-6
)",
    R"(effects = ["hertz_mindlin"]
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.008, 0.008, 0.008]
periodic = ["x", "y"]
[[materials]]
name = "a"
density = 2500.0
young_modulus = 1.0e7
poisson_ratio = 0.3
restitution = 0.7
[[materials]]
name = "b"
density = 1000.0
young_modulus = 1.0e6
poisson_ratio = 0.2
restitution = 0.9
[[particles]]
source = "random"
material = "b"
porosity = 0.8
radius = 0.001
radius_spread = 0.1
seed = 3
lo = [0.0, 0.0, 0.0]
hi = [0.008, 0.008, 0.004]
[[particles]]
source = "csv"
material = "a"
file = "bed.csv"
fixed = true
[run]
duration = 0.001
rayleigh_fraction = 0.2
)",
    R"(effects = ["gravity", "hertz_mindlin", "van_der_waals"]
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.006, 0.006, 0.012]
periodic = ["x", "y"]
[[materials]]
name = "glass"
density = 2500.0
young_modulus = 1.0e7
poisson_ratio = 0.25
restitution = 0.9
[[walls]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[particles]]
source = "deposition"
radius = 0.0005
radius_spread = 0.05
seed = 9
count = 40
solid_fraction = 0.2
[van_der_waals]
hamaker = 6.5e-21
min_separation = 1e-9
cutoff = 1e-6
[run]
duration = 0.001
rayleigh_fraction = 0.2
)",
    R"(effects = ["gravity", "hertz_mindlin"]
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.004, 0.004, 0.012]
periodic = ["x", "y"]
[[materials]]
name = "glass"
density = 2500.0
young_modulus = 1.0e7
poisson_ratio = 0.25
restitution = 0.9
[[walls]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[particles]]
source = "lattice"
lattice = "sc"
radius = 0.001
cells = [1, 1, 2]
cell_size = 0.004
fixed = true
[fluid]
model = "pnm"
viscosity = 1.8e-5
density = 1.2
[pnm]
pressure_drop = 10.0
fluid_time_step = 1e-4
[lbm]
resolution = 6
expected_speed = 0.01
[run]
duration = 0.001
rayleigh_fraction = 0.2
)",
};

const char* const kCsv = "x,y,z,r\n"
                         "0.002,0.002,0.006,0.001\n"
                         "0.006,0.002,0.006,0.001\n"
                         "0.002,0.006,0.006,0.001\n"
                         "0.006,0.006,0.006,0.001\n";

const std::vector<std::string> kValues = {
    "nan",          "inf",  "-inf",     "-1", "0",      "-0.0", "1e308", "1e-308", "1e300", "3",
    "123456789012", "0x10", "\"text\"", "[]", "[1, 2]", "true", "1e9",   "-1e-3",  "1e-9",  "{a = 1}"};
const std::vector<std::string> kLines = {"periodic = [\"x\"]",
                                         "overlap_tolerance = 0.5",
                                         "cells = [10000, 10000, 10000]",
                                         "radius = 1e-9",
                                         "[[particles]]",
                                         "source = \"list\"",
                                         "positions = [[0, 0, 0]]",
                                         "[[walls]]",
                                         "model = \"lbm\"",
                                         "[fluid]",
                                         "material = \"nosuch\"",
                                         "file = \"bed.csv\"",
                                         "file = \"/dev/null\"",
                                         "file = \"..\"",
                                         "porosity = 0.999",
                                         "count = 100000000",
                                         "settle_time = 1e9",
                                         "[[materials]]",
                                         "name = \"glass\"",
                                         "effects = []",
                                         "lo = [1, 1, 1]",
                                         "hi = [0, 0, 0]",
                                         "normal = [0, 0, 0]",
                                         "solid_fraction = 0.74",
                                         "duration = 1e300",
                                         "resolution = 1e9",
                                         "interval = -1"};

class Mutator {
public:
  explicit Mutator(unsigned seed) : random_(seed) {}

  std::string mutate(std::string text, bool csv) {
    const int rounds = 1 + pick(3);
    for (int r = 0; r < rounds; ++r) {
      auto lines = split(text);
      switch (pick(csv ? 8 : 9)) {
      case 0: // a number replaced
        text = replaceNumber(text);
        break;
      case 1:
        if (!lines.empty())
          lines.erase(lines.begin() + pick(lines.size()));
        text = join(lines);
        break;
      case 2:
        if (!lines.empty()) {
          const std::size_t i = pick(lines.size());
          lines.insert(lines.begin() + i, lines[i]);
        }
        text = join(lines);
        break;
      case 3:
        if (lines.size() > 1)
          std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
        text = join(lines);
        break;
      case 4: // a byte flipped
        if (!text.empty())
          text[pick(text.size())] = static_cast<char>(pick(256));
        break;
      case 5: // a byte inserted, syntax characters and NUL favoured
        text.insert(text.begin() + static_cast<long>(pick(text.size() + 1)),
                    std::string("[]\"=,.\n\0#{}'\\e-", 16)[pick(16)]);
        break;
      case 6:
        text.resize(pick(text.size() + 1));
        break;
      case 7: // a number replaced by a number of the same kind, far off
        text = replaceNumber(text, true);
        break;
      default:
        lines.insert(lines.begin() + static_cast<long>(pick(lines.size() + 1)), kLines[pick(kLines.size())]);
        text = join(lines);
        break;
      }
    }
    return text;
  }

  std::size_t pick(std::size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random_);
  }

private:
  static std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
      lines.push_back(text.substr(start, end - start));
    if (start < text.size())
      lines.push_back(text.substr(start));
    return lines;
  }
  static std::string join(const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& l : lines)
      text += l + "\n";
    return text;
  }
  std::string replaceNumber(const std::string& text, bool numeric = false) {
    std::vector<std::pair<std::size_t, std::size_t>> spans; // [begin, end) of each number
    for (std::size_t i = 0; i < text.size();) {
      if (std::isdigit(static_cast<unsigned char>(text[i]))) {
        std::size_t j = i;
        while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.' ||
                                   ((text[j] == '-' || text[j] == '+') && (text[j - 1] == 'e'))))
          ++j;
        spans.emplace_back(i, j);
        i = j;
      } else {
        ++i;
      }
    }
    if (spans.empty())
      return text;
    const auto [b, e] = spans[pick(spans.size())];
    static const std::vector<std::string> numbers = {"0", "1", "-1", "1e-12", "1e12", "0.5", "2", "1e6"};
    const std::string value = numeric ? numbers[pick(numbers.size())] : kValues[pick(kValues.size())];
    return text.substr(0, b) + value + text.substr(e);
  }

  std::mt19937 random_;
};

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("porebench_fuzz_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bed.csv") << kCsv;
  return dir;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

constexpr double kHang = 10.0; // s per input

TEST(Fuzz, MutatedScenesAreReadOrRefusedWithSceneError) {
  const fs::path dir = scratch();
  Mutator m(14);
  harness::SceneReadOptions options;
  options.maxParticles = 5000;
  int read = 0, refused = 0;
  double slowest = 0.0;
  for (const char* seed : kCorpus) // the corpus itself must be read (the control)
    EXPECT_NO_THROW(harness::parseSceneFile(seed, "fuzz.toml", dir, options)) << seed;
  for (int k = 0; k < 3000; ++k) {
    const std::string text = m.mutate(kCorpus[m.pick(std::size(kCorpus))], false);
    const auto start = std::chrono::steady_clock::now();
    std::string failure;
    try {
      harness::parseSceneFile(text, "fuzz.toml", dir, options);
      ++read;
    } catch (const harness::SceneError&) {
      ++refused;
    } catch (const std::invalid_argument&) {
      ++refused;
    } catch (const std::exception& e) {
      failure = std::string("unexpected exception: ") + e.what();
    }
    const double took = seconds(start);
    slowest = std::max(slowest, took);
    if (took > kHang)
      failure = "took " + std::to_string(took) + " s";
    if (!failure.empty()) {
      std::ofstream(dir / "failing.toml") << text;
      FAIL() << "input " << k << ": " << failure << "; the input is " << (dir / "failing.toml") << ":\n"
             << text;
    }
  }
  std::cout << "[ fuzz ] 3000 mutated scenes: " << read << " read, " << refused << " refused; slowest "
            << slowest << " s\n";
  EXPECT_GT(refused, 1000); // the mutations do break most inputs: the test exercises the checks
  EXPECT_GT(read, 50);      // and some survive, so the reader's success path is fuzzed too
  fs::remove_all(dir);
}

TEST(Fuzz, MutatedPackingsAndOptionsAreReadOrRefused) {
  const fs::path dir = scratch();
  Mutator m(1414);
  const std::vector<std::string> boxes = {"0,0,0,0.008,0.008,0.008",
                                          "0,0,0,0.008,0.008,0.012",
                                          "0,0,0,0.008,0.008",
                                          "0,0,0,nan,1,1",
                                          "1,1,1,0,0,0",
                                          "0,0,0,1e300,1e300,1e300",
                                          "-0.001,0,0,0.008,0.008,0.008"};
  const std::vector<std::string> periodics = {"", "x,y", "x,y,z", "z", "w", "x,,y", ","};
  const std::vector<std::string> settings = {"conductance=1",
                                             "resolution=12",
                                             "resolution=1e9",
                                             "boundary=\"ladd\"",
                                             "nosuch=1",
                                             "tau=nan",
                                             "=",
                                             "x"};
  int read = 0, refused = 0;
  double slowest = 0.0;
  for (int k = 0; k < 1500; ++k) {
    harness::PermeabilityCommandOptions o;
    o.packing = dir / "fuzz.csv";
    const bool mutateCsv = m.pick(4) != 0;
    const std::string csv = mutateCsv ? m.mutate(kCsv, true) : kCsv;
    std::ofstream(o.packing, std::ios::binary) << csv;
    o.box = boxes[m.pick(boxes.size())];
    o.periodic = periodics[m.pick(periodics.size())];
    o.axis = std::string("xyzw").substr(m.pick(4), 1);
    o.fluid = m.pick(2) ? "pnm" : "lbm";
    if (m.pick(2))
      o.settings.push_back(settings[m.pick(settings.size())]);
    o.overlapTolerance = std::vector<double>{0.01, 0.0, 0.5, -1.0, 2.0}[m.pick(5)];
    const auto start = std::chrono::steady_clock::now();
    std::string failure;
    try {
      harness::readPermeabilityInput(o);
      ++read;
    } catch (const harness::SceneError&) {
      ++refused;
    } catch (const std::invalid_argument&) {
      ++refused;
    } catch (const std::exception& e) {
      failure = std::string("unexpected exception: ") + e.what();
    }
    const double took = seconds(start);
    slowest = std::max(slowest, took);
    if (took > kHang)
      failure = "took " + std::to_string(took) + " s";
    if (!failure.empty()) {
      std::ofstream(dir / "failing.csv") << csv;
      FAIL() << "input " << k << ": " << failure << "; box " << o.box << ", periodic " << o.periodic
             << ", axis " << o.axis << ", fluid " << o.fluid << "; the CSV is " << (dir / "failing.csv")
             << ":\n"
             << csv;
    }
  }
  std::cout << "[ fuzz ] 1500 mutated packings and options: " << read << " read, " << refused
            << " refused; slowest " << slowest << " s\n";
  EXPECT_GT(refused, 500);
  EXPECT_GT(read, 20);
  fs::remove_all(dir);
}

} // namespace
