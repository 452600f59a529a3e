// PermeabilityCases: see PermeabilityCases.hpp.
#include "harness/suites/PermeabilityCases.hpp"

#include "dem/PackingGenerator.hpp"
#include "dem/PackingIo.hpp"
#include "harness/Json.hpp"
#include "harness/Output.hpp"
#include "reference/kozeny_carman/kozeny_carman.hpp"
#include "reference/zick_homsy/zick_homsy.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <numbers>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace harness::permeability_cases {

namespace fs = std::filesystem;

namespace {

std::string slugOf(std::string s) {
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_')
      ch = ch == '.' ? 'p' : '_';
  return s;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tail(const std::string& text, std::size_t n) {
  return text.size() <= n ? text : "..." + text.substr(text.size() - n);
}

fs::path selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("cannot find the porebench executable (/proc/self/exe): " + ec.message());
  return p;
}

// Lens volume of two spheres whose centres are `dist` apart (0 if they do not overlap).
double lensVolume(double r1, double r2, double dist) {
  if (dist >= r1 + r2)
    return 0.0;
  const double d = dist, s = r1 + r2 - d;
  return std::numbers::pi * s * s * (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) * (r1 - r2)) / (12.0 * d);
}

// dem::randomPacking with the default overlap tolerance (1e-3 of the radius); near random close
// packing FIRE jams before reaching it (seed-dependent: porosity <= 0.40 with 27-64 spheres), and
// then the packing is accepted with overlaps up to kJammedOverlap of the radius. The overlap
// reached is reported with the case, and the porosity is corrected for the lens volumes.
constexpr double kJammedOverlap = 0.15;

dem::Packing jammedTolerantPacking(const dem::Box& box, double porosity, std::uint64_t seed,
                                   double& overlap) {
  dem::RandomPackingReport report;
  try {
    dem::Packing p =
        dem::randomPacking(box, {true, true, true}, porosity, 0.5 * kDiameter, 0.0, seed, {}, &report);
    overlap = report.maxOverlapFraction;
    return p;
  } catch (const std::runtime_error&) {
    dem::RandomPackingOptions relaxed;
    relaxed.maxOverlapFraction = kJammedOverlap;
    dem::Packing p =
        dem::randomPacking(box, {true, true, true}, porosity, 0.5 * kDiameter, 0.0, seed, relaxed, &report);
    overlap = report.maxOverlapFraction;
    return p;
  }
}

} // namespace

double overlapCorrectedPorosity(const dem::Packing& p) {
  double solid = 0.0;
  for (double r : p.radius)
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const dem::Vec3 L = p.box.size();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      dem::Vec3 d = p.centre[j] - p.centre[i];
      for (int k = 0; k < 3; ++k)
        if (p.periodic[k])
          d[k] -= L[k] * std::round(d[k] / L[k]);
      const double dist = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
      solid -= lensVolume(p.radius[i], p.radius[j], dist);
    }
  return 1.0 - solid / p.box.volume();
}

std::string familyName(Family f) {
  switch (f) {
  case Family::SimpleCubic:
    return "sc";
  case Family::FaceCentredCubic:
    return "fcc";
  case Family::Random:
    return "random";
  }
  return "?";
}

PackingCase latticeCase(Family family, double solidFraction) {
  if (family == Family::Random)
    throw std::invalid_argument("latticeCase: the family must be sc or fcc");
  const dem::Lattice lattice =
      family == Family::SimpleCubic ? dem::Lattice::SimpleCubic : dem::Lattice::FaceCentredCubic;
  PackingCase c;
  c.family = family;
  c.solidFraction = solidFraction;
  c.porosity = 1.0 - solidFraction;
  c.name = fmt::format("{} phi={:g}", familyName(family), solidFraction);
  c.slug = slugOf(c.name);
  const double r = 0.5 * kDiameter;
  c.packing = dem::latticePacking(lattice, {1, 1, 1}, r, dem::latticeCellSize(lattice, r, solidFraction));
  c.maxOverlapFraction = dem::maxOverlapFraction(c.packing);
  return c;
}

PackingCase randomCase(double porosity, std::uint64_t seed, int spheres) {
  if (spheres < 1)
    throw std::invalid_argument("randomCase: spheres must be >= 1");
  PackingCase c;
  c.family = Family::Random;
  c.solidFraction = 1.0 - porosity;
  c.seed = seed;
  c.name = fmt::format("random eps={:.2f} seed={}", porosity, seed);
  c.slug = slugOf(c.name);
  // Side so that exactly `spheres` spheres of diameter d give the porosity (the generator then
  // needs no radius rescaling: d stays kDiameter).
  const double side =
      std::cbrt(spheres * std::numbers::pi * kDiameter * kDiameter * kDiameter / (6.0 * (1.0 - porosity)));
  const dem::Box box{{0.0, 0.0, 0.0}, {side, side, side}};
  c.packing = jammedTolerantPacking(box, porosity, seed, c.maxOverlapFraction);
  c.porosity = overlapCorrectedPorosity(c.packing);
  return c;
}

PackingCase periodicCellCase(double sideInDiameters, double porosity, std::uint64_t seed) {
  PackingCase c;
  c.family = Family::Random;
  c.solidFraction = 1.0 - porosity;
  c.seed = seed;
  c.name = fmt::format("periodic cell {:g}d eps={:.2f}", sideInDiameters, porosity);
  c.slug = slugOf(c.name);
  const double side = sideInDiameters * kDiameter;
  const dem::Box box{{0.0, 0.0, 0.0}, {side, side, side}};
  dem::RandomPackingReport report;
  c.packing = dem::randomPacking(box, {true, true, true}, porosity, 0.5 * kDiameter, 0.0, seed, {}, &report);
  c.porosity = overlapCorrectedPorosity(c.packing);
  c.maxOverlapFraction = report.maxOverlapFraction;
  return c;
}

std::string MethodSpec::pnmLaw() const {
  return conductance + (poreMerge == "none" ? " unmerged" : "");
}

std::string MethodSpec::label() const {
  if (fluid == "pnm")
    return "pnm " + pnmLaw();
  std::string s = fmt::format("lbm {} N={:g}", boundary, resolution);
  if (collision != "trt")
    s += " " + collision;
  return s;
}

std::string MethodSpec::key() const {
  return slugOf(label());
}

double CaseRun::diagnostic(const std::string& name, double fallback) const {
  for (const auto& [k, v] : diagnostics)
    if (k == name)
      return v;
  return fallback;
}

ChildUsage runSelf(const std::vector<std::string>& arguments, const fs::path& stderrPath,
                   double timeoutSeconds) {
  std::vector<std::string> args = arguments;
  args.insert(args.begin(), selfExecutable().string());
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const Stopwatch clock(Stopwatch::Clocks::Wall); // the child's CPU time comes from wait4
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::runtime_error(fmt::format("cannot start {}: {}", args[0], std::strerror(rc)));
  int status = 0;
  rusage ru{};
  bool timedOut = false;
  for (;;) {
    const pid_t done = wait4(pid, &status, timeoutSeconds > 0.0 ? WNOHANG : 0, &ru);
    if (done == pid)
      break;
    if (done < 0 && errno != EINTR)
      throw std::runtime_error(fmt::format("wait4 on child {} failed: {}", pid, std::strerror(errno)));
    if (done == 0) {
      if (!timedOut && clock.wallSeconds() > timeoutSeconds) {
        kill(pid, SIGKILL);
        timedOut = true;
      }
      usleep(20000);
    }
  }
  ChildUsage u;
  u.timedOut = timedOut;
  u.wallSeconds = clock.wallSeconds();
  u.cpuSeconds =
      ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec + ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
  u.peakRssMb = static_cast<double>(ru.ru_maxrss) / 1024.0; // Linux: kilobytes
  if (WIFEXITED(status))
    u.exitStatus = WEXITSTATUS(status);
  else
    u.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return u;
}

CaseRun runIsolated(const PackingCase& c, const MethodSpec& m, const fs::path& workDir, int threads,
                    double timeoutSeconds) {
  fs::create_directories(workDir);
  const fs::path csv = workDir / (c.slug + ".csv");
  dem::writePackingCsv(csv.string(), c.packing);
  const std::string stem = c.slug + "-" + m.key();
  const fs::path json = workDir / (stem + ".json");
  const fs::path err = workDir / (stem + ".stderr");
  fs::remove(json);

  const dem::Box& b = c.packing.box;
  std::vector<std::string> args = {"permeability",
                                   "--packing",
                                   csv.string(),
                                   "--box",
                                   fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", b.lo.x,
                                               b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z),
                                   "--periodic",
                                   "x,y,z",
                                   "--axis",
                                   "z",
                                   "--fluid",
                                   m.fluid,
                                   "--json",
                                   json.string()};
  if (m.fluid == "pnm") {
    args.insert(args.end(), {"--conductance", m.conductance, "--pore-merge", m.poreMerge});
  } else {
    args.insert(args.end(), {"--resolution", fmt::format("{:g}", m.resolution), "--boundary", m.boundary,
                             "--collision", m.collision});
  }
  // The command refuses overlaps beyond --overlap-tolerance (default 0.01); a jammed packing carries
  // up to kJammedOverlap by construction, reported per case, so its own maximum is allowed.
  args.insert(args.end(),
              {"--overlap-tolerance",
               fmt::format("{:.6g}", std::min(0.5, std::max(0.01, 1.001 * c.maxOverlapFraction)))});
  if (threads > 0)
    args.insert(args.end(), {"--threads", std::to_string(threads)});
  const ChildUsage usage = runSelf(args, err, timeoutSeconds);
  CaseRun run;
  run.wallSeconds = usage.wallSeconds;
  run.cpuSeconds = usage.cpuSeconds;
  run.peakRssMb = usage.peakRssMb;
  if (usage.timedOut) {
    run.error =
        fmt::format("timed out: killed after {:.0f} s wall ({:.0f} s CPU); the suite's per-run limit is "
                    "{:.0f} s",
                    usage.wallSeconds, usage.cpuSeconds, timeoutSeconds);
    return run;
  }
  if (usage.exitStatus != 0) {
    run.error = (usage.exitStatus > 0 ? fmt::format("exit {}", usage.exitStatus)
                                      : fmt::format("killed by signal {}", usage.signal)) +
                ": " + tail(readText(err), 600);
    return run;
  }
  try {
    const Json j = Json::parse(readText(json));
    run.k_over_d2 = numberOrNaN(j.at("k_over_d2"));
    run.solverPorosity = numberOrNaN(j.at("porosity"));
    run.forceBalanceRelError = numberOrNaN(j.at("force_balance_rel_error"));
    run.solverWallSeconds = numberOrNaN(j.at("wall_s"));
    if (j.contains("component_wall_s"))
      for (const auto& [k, v] : j.at("component_wall_s").items())
        run.components.emplace_back(k, numberOrNaN(v));
    if (j.contains("diagnostics"))
      for (const auto& [k, v] : j.at("diagnostics").items())
        run.diagnostics.emplace_back(k, numberOrNaN(v));
    run.ok = std::isfinite(run.k_over_d2) && run.k_over_d2 > 0.0;
    if (!run.ok)
      run.error = fmt::format("non-positive or non-finite k/d^2 = {}", run.k_over_d2);
  } catch (const std::exception& e) {
    run.error = std::string("unreadable result JSON ") + json.string() + ": " + e.what();
  }
  return run;
}

double zickHomsyKOverD2(double solidFraction) {
  return reference::zick_homsy::permeabilityOverD2(solidFraction);
}

double kozenyCarmanKOverD2(double porosity) {
  return reference::kozeny_carman::permeabilityOverD2(porosity);
}

bool isZickHomsyNode(double solidFraction) {
  for (const auto& row : reference::zick_homsy::kSimpleCubic)
    if (std::abs(row.phi - solidFraction) < 2e-5)
      return true;
  return false;
}

std::string zickHomsySource(double solidFraction) {
  return std::string("Zick & Homsy 1982 J. Fluid Mech. 115:13, Table 2 SC") +
         (isZickHomsyNode(solidFraction) ? " (table row)" : " (interpolated, reference/zick_homsy dragK)") +
         ", k/d^2 = 1/(18 phi K)";
}

std::string kozenyCarmanSource() {
  return "Carman-Kozeny, k/d^2 = eps^3/(180 (1-eps)^2) (reference/kozeny_carman; Kozeny constant 5)";
}

} // namespace harness::permeability_cases
