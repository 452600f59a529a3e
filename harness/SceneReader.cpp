// SceneReader: see SceneReader.hpp; the schema is documented in cases/README.md.
#include "harness/SceneReader.hpp"

#include "dem/PackingGenerator.hpp"
#include "dem/PackingIo.hpp"
#include "harness/FluidRegistry.hpp"
#include "harness/TomlTable.hpp"

#include <fmt/format.h>
#include <toml.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <unordered_map>

namespace harness {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kSources = {"list", "csv", "lattice", "random", "deposition"};
const std::vector<std::string> kAxes = {"x", "y", "z"};

// Where each particle came from, for messages about it.
struct Origin {
  std::string table;
  int line = 0;
  std::string key;
  std::size_t indexInSource = 0;
};

class Reader {
public:
  Reader(std::string file, fs::path baseDir, SceneReadOptions options)
      : file_(std::move(file)), baseDir_(std::move(baseDir)), options_(std::move(options)) {}

  dem::Scene read(const toml::value& rootValue, const std::string& text) {
    scene_.sourcePath = file_;
    scene_.sourceText = text;
    if (!rootValue.is_table())
      throw SceneError(file_, 1, "", "", "the scene is not a TOML table");
    const TomlTable root(rootValue, file_, "");
    for (const char* key : {"effects", "domain", "materials", "particles", "walls", "fluid", "run", "output"})
      root.declare(key);
    for (const auto& effect : knownEffects())
      root.declare(effect);
    for (const auto& entry : fluidModels())
      root.declare(entry.name);
    root.finish();

    readDomain(root);
    readEffects(root);
    readMaterials(root);
    readWalls(root);
    readParticles(root);
    readFluid(root);
    readRun(root);
    readOutput(root);
    checkParticles();
    return std::move(scene_);
  }

private:
  bool active(const std::string& effect) const {
    return std::find(effects_.begin(), effects_.end(), effect) != effects_.end();
  }

  TomlTable requiredTable(const TomlTable& root, const std::string& key, const std::string& what) const {
    if (auto t = root.optTable(key))
      return *t;
    root.fail("", "missing table [" + key + "] (" + what + ")");
  }

  void readDomain(const TomlTable& root) {
    const TomlTable t = requiredTable(root, "domain", "keys lo, hi, periodic");
    scene_.domain.box.lo = t.vec3("lo");
    scene_.domain.box.hi = t.vec3("hi");
    for (int k = 0; k < 3; ++k)
      if (!(scene_.domain.box.hi[k] > scene_.domain.box.lo[k]))
        t.fail("hi", fmt::format("hi.{0} = {1:g} must be greater than lo.{0} = {2:g}", kAxes[k],
                                 scene_.domain.box.hi[k], scene_.domain.box.lo[k]));
    if (t.has("periodic"))
      for (const auto& axis : t.stringList("periodic", kAxes))
        scene_.domain.periodic[std::find(kAxes.begin(), kAxes.end(), axis) - kAxes.begin()] = true;
    else
      t.declare("periodic");
    overlapTolerance_ = t.numberOr("overlap_tolerance", 0.01, NumberRange::closed(0.0, 0.5));
    t.finish();
  }

  void readEffects(const TomlTable& root) {
    effects_ = root.stringList("effects", knownEffects());
    for (const auto& name : knownEffects()) {
      auto table = root.optTable(name);
      if (table && !active(name))
        throw SceneError(file_, table->line(), name, "",
                         "parameters given for effect \"" + name +
                             "\", which is not listed; enable it: effects = [" + joinQuoted(effects_) +
                             (effects_.empty() ? "" : ", ") + "\"" + name + "\"], or remove the table");
      if (!active(name)) {
        if (table)
          table->finish();
        continue;
      }
      dem::Effects& e = scene_.effects;
      if (name == "gravity") {
        e.gravity = dem::GravityEffect{};
        if (table)
          e.gravity->acceleration = table->optVec3("acceleration").value_or(e.gravity->acceleration);
      } else if (name == "hertz_mindlin") {
        e.hertzMindlin = dem::HertzMindlinEffect{};
      } else if (name == "sliding_friction") {
        e.slidingFriction = dem::SlidingFrictionEffect{};
      } else if (name == "rolling_friction") {
        e.rollingFriction = dem::RollingFrictionEffect{};
      } else if (name == "van_der_waals") {
        if (!table)
          root.fail("", "effect \"van_der_waals\" is listed but its table [van_der_waals] is missing "
                        "(keys hamaker, min_separation, cutoff)");
        dem::VanDerWaalsEffect v;
        v.hamaker = table->number("hamaker", NumberRange::positive());
        v.minSeparation = table->numberOr("min_separation", v.minSeparation, NumberRange::positive());
        v.cutoff = table->numberOr("cutoff", v.cutoff, NumberRange::positive());
        if (!(v.cutoff > v.minSeparation))
          table->fail("cutoff", fmt::format("{:g} m must be greater than min_separation = {:g} m", v.cutoff,
                                            v.minSeparation));
        e.vanDerWaals = v;
      }
      if (table)
        table->finish();
    }
    for (const char* needsContact : {"sliding_friction", "rolling_friction", "van_der_waals"})
      if (active(needsContact) && !active("hertz_mindlin"))
        root.fail("effects", std::string("effect \"") + needsContact +
                                 "\" acts through the contact model; add \"hertz_mindlin\" to effects");
  }

  // A material key that belongs to an effect: required when the effect is listed, an error
  // naming the effect when it is not.
  double effectParameter(const TomlTable& t, const std::string& key, const std::string& effect,
                         const NumberRange& range) const {
    if (active(effect))
      return t.number(key, range);
    if (t.has(key))
      t.fail(key, "is a parameter of effect \"" + effect + "\", which is not listed; add \"" + effect +
                      "\" to effects or remove " + key);
    return 0.0;
  }

  void readMaterials(const TomlTable& root) {
    const auto tables = root.tableArray("materials");
    if (tables.empty())
      root.fail("",
                "missing [[materials]] (at least one material: name, density, young_modulus, poisson_ratio)");
    for (const auto& t : tables) {
      dem::Material m;
      m.name = t.string("name");
      for (const auto& other : scene_.materials)
        if (other.name == m.name)
          t.fail("name", "material \"" + m.name + "\" is defined twice");
      m.density = t.number("density", NumberRange::positive());
      m.youngModulus = t.number("young_modulus", NumberRange::positive());
      m.poissonRatio = t.number("poisson_ratio", NumberRange::open(0.0, 0.5));
      m.restitution = effectParameter(t, "restitution", "hertz_mindlin", NumberRange::openClosed(0.0, 1.0));
      m.slidingFriction =
          effectParameter(t, "sliding_friction", "sliding_friction", NumberRange::nonNegative());
      m.rollingFriction =
          effectParameter(t, "rolling_friction", "rolling_friction", NumberRange::nonNegative());
      t.finish();
      scene_.materials.push_back(m);
    }
  }

  int materialIndex(const TomlTable& t) const {
    std::vector<std::string> names;
    for (const auto& m : scene_.materials)
      names.push_back(m.name);
    if (!t.has("material")) {
      t.declare("material");
      if (names.size() == 1)
        return 0;
      t.missing("material", "(one of " + joinQuoted(names) + ")");
    }
    const std::string name = t.string("material", names);
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  }

  void readWalls(const TomlTable& root) {
    for (const auto& t : root.tableArray("walls")) {
      dem::PlaneWall w;
      w.name = t.optString("name").value_or(t.name());
      w.point = t.vec3("point");
      w.normal = t.vec3("normal");
      const double length = dem::norm(w.normal);
      if (!(length > 0.0))
        t.fail("normal", "must be a non-zero vector (the side particles are on)");
      w.normal = w.normal / length;
      w.material = materialIndex(t);
      t.finish();
      scene_.walls.push_back(w);
      wallLines_.push_back(t.line());
      wallTables_.push_back(t.name());
    }
  }

  // Region [lo, hi] of a source (default: the domain) and the periodicity a generator may use:
  // an axis is periodic only where the domain is and the region spans it.
  std::pair<dem::Box, std::array<bool, 3>> region(const TomlTable& t) const {
    dem::Box box{t.optVec3("lo").value_or(scene_.domain.box.lo),
                 t.optVec3("hi").value_or(scene_.domain.box.hi)};
    std::array<bool, 3> periodic{};
    for (int k = 0; k < 3; ++k) {
      if (!(box.hi[k] > box.lo[k]))
        t.fail("hi", fmt::format("region hi.{0} = {1:g} must be greater than lo.{0} = {2:g}", kAxes[k],
                                 box.hi[k], box.lo[k]));
      periodic[k] = scene_.domain.periodic[k] && box.lo[k] == scene_.domain.box.lo[k] &&
                    box.hi[k] == scene_.domain.box.hi[k];
    }
    return {box, periodic};
  }

  void addPacking(const TomlTable& t, const std::string& key, const dem::Packing& p, int material, bool fixed,
                  const dem::Vec3& velocity) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      dem::ParticleInit init;
      init.position = p.centre[i];
      init.radius = p.radius[i];
      init.material = material;
      init.fixed = fixed;
      init.velocity = velocity;
      scene_.particles.push_back(init);
      origins_.push_back({t.name(), t.line(key), key, i});
    }
  }

  void readParticles(const TomlTable& root) {
    const auto tables = root.tableArray("particles");
    if (tables.empty())
      root.fail("", "missing [[particles]] (at least one particle source: source = " + joinQuoted(kSources) +
                        ")");
    for (const auto& t : tables) {
      const std::string source = t.string("source", kSources);
      const int material = materialIndex(t);
      const bool fixed = t.booleanOr("fixed", false);
      if (source == "list")
        readList(t, material, fixed);
      else if (source == "csv")
        readCsv(t, material, fixed);
      else if (source == "lattice")
        readLattice(t, material, fixed);
      else if (source == "random")
        readRandom(t, material, fixed);
      else
        readDeposition(t, material, fixed);
      t.finish();
    }
  }

  void readList(const TomlTable& t, int material, bool fixed) {
    const auto positions = t.vec3List("positions");
    std::vector<double> radii;
    if (t.has("radii") == t.has("radius")) {
      t.declare("radius");
      t.declare("radii");
      t.fail(t.has("radius") ? "radii" : "",
             "give exactly one of radius (all particles) or radii (one each)");
    }
    if (t.has("radius"))
      radii.assign(positions.size(), t.number("radius", NumberRange::positive()));
    else
      radii = t.numberList("radii", NumberRange::positive());
    t.declare(t.has("radius") ? "radii" : "radius");
    if (radii.size() != positions.size())
      t.fail("radii", fmt::format("has {} entries but positions has {}", radii.size(), positions.size()));
    std::vector<dem::Vec3> velocities(positions.size()), spins(positions.size());
    for (auto [key, out] : {std::pair{"velocities", &velocities}, std::pair{"angular_velocities", &spins}}) {
      if (!t.has(key)) {
        t.declare(key);
        continue;
      }
      *out = t.vec3List(key);
      if (out->size() != positions.size())
        t.fail(key, fmt::format("has {} entries but positions has {}", out->size(), positions.size()));
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
      dem::ParticleInit init;
      init.position = positions[i];
      init.radius = radii[i];
      init.material = material;
      init.fixed = fixed;
      init.velocity = velocities[i];
      init.angularVelocity = spins[i];
      scene_.particles.push_back(init);
      origins_.push_back({t.name(), t.line("positions"), "positions", i});
    }
  }

  void readCsv(const TomlTable& t, int material, bool fixed) {
    const std::string name = t.string("file");
    const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : baseDir_ / name;
    dem::Packing p;
    try {
      p = dem::readPackingCsv(path.string(), scene_.domain.box, scene_.domain.periodic);
    } catch (const std::exception& e) {
      t.fail("file", std::string("cannot use this packing: ") + e.what() +
                         " (expected a CSV file with header x,y,z,r, SI)");
    }
    if (p.size() == 0)
      t.fail("file", path.string() + " holds no particles");
    addPacking(t, "file", p, material, fixed, t.optVec3("velocity").value_or(dem::Vec3{}));
  }

  void readLattice(const TomlTable& t, int material, bool fixed) {
    const std::string kind = t.string("lattice", {"sc", "bcc", "fcc"});
    const dem::Lattice lattice = kind == "sc"    ? dem::Lattice::SimpleCubic
                                 : kind == "bcc" ? dem::Lattice::BodyCentredCubic
                                                 : dem::Lattice::FaceCentredCubic;
    const double radius = t.number("radius", NumberRange::positive());
    const auto cellCounts = t.numberList("cells", NumberRange::closed(1.0, 1e4));
    std::array<int, 3> cells{};
    if (cellCounts.size() != 3)
      t.fail("cells", "expected 3 integers [nx, ny, nz]");
    for (int k = 0; k < 3; ++k) {
      if (cellCounts[k] != std::floor(cellCounts[k]))
        t.fail("cells", "expected 3 integers [nx, ny, nz]");
      cells[k] = static_cast<int>(cellCounts[k]);
    }
    if (t.has("cell_size") == t.has("solid_fraction")) {
      t.declare("cell_size");
      t.declare("solid_fraction");
      t.fail(t.has("cell_size") ? "solid_fraction" : "",
             "give exactly one of cell_size (m) or solid_fraction (sets the cell size)");
    }
    double cellSize = 0.0;
    try {
      if (t.has("cell_size")) {
        cellSize = t.number("cell_size", NumberRange::positive());
        t.declare("solid_fraction");
      } else {
        const double maxFraction = dem::maxSolidFraction(lattice);
        cellSize = dem::latticeCellSize(
            lattice, radius, t.number("solid_fraction", NumberRange::openClosed(0.0, maxFraction)));
        t.declare("cell_size");
      }
      const dem::Vec3 origin = t.optVec3("origin").value_or(scene_.domain.box.lo);
      addPacking(t, "lattice", dem::latticePacking(lattice, cells, radius, cellSize, origin), material, fixed,
                 t.optVec3("velocity").value_or(dem::Vec3{}));
    } catch (const std::invalid_argument& e) {
      t.fail("lattice", e.what());
    }
  }

  void readRandom(const TomlTable& t, int material, bool fixed) {
    const double porosity = t.number("porosity", NumberRange::open(0.0, 1.0));
    const double radius = t.number("radius", NumberRange::positive());
    const double spread = t.numberOr("radius_spread", 0.0, {0.0, 0.9, false, true});
    const auto seed = static_cast<std::uint64_t>(t.integer("seed", 0, std::numeric_limits<long long>::max()));
    const auto [box, periodic] = region(t);
    dem::RandomPackingOptions options;
    options.maxOverlapFraction = std::min(options.maxOverlapFraction, overlapTolerance_);
    try {
      addPacking(t, "porosity", dem::randomPacking(box, periodic, porosity, radius, spread, seed, options),
                 material, fixed, t.optVec3("velocity").value_or(dem::Vec3{}));
    } catch (const std::exception& e) {
      t.fail("porosity", e.what());
    }
  }

  void readDeposition(const TomlTable& t, int material, bool fixed) {
    if (!active("gravity"))
      t.fail("source", "gravity deposition needs effect \"gravity\"; add it to effects");
    const double radius = t.number("radius", NumberRange::positive());
    const double spread = t.numberOr("radius_spread", 0.0, {0.0, 0.9, false, true});
    const auto seed = static_cast<std::uint64_t>(t.integer("seed", 0, std::numeric_limits<long long>::max()));
    const double fraction = t.numberOr("solid_fraction", 0.25, NumberRange::openClosed(0.0, 0.5));
    auto [box, periodic] = region(t);
    if (auto count = t.optInteger("count", 1, 100'000'000)) {
      // Height of the insertion layer holding `count` spheres at `fraction`: the mean sphere
      // volume for radii uniform in R [1 - s, 1 + s] is (4/3) pi R^3 (1 + s^2).
      const double meanVolume = 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3) * (1.0 + spread * spread);
      const dem::Vec3 size = box.size();
      const double height = static_cast<double>(*count) * meanVolume / (fraction * size.x * size.y);
      if (height > size.z)
        t.fail("count",
               fmt::format("{} spheres at solid_fraction {:g} need an insertion height of {:g} m but the "
                           "region is {:g} m high; raise hi.z or solid_fraction, or lower count",
                           *count, fraction, height, size.z));
      box.hi.z = box.lo.z + height;
      periodic[2] = false;
    }
    const double settle = t.numberOr("settle_time", 0.0, NumberRange::nonNegative());
    try {
      addPacking(t, "source", dem::loosePacking(box, periodic, radius, spread, seed, fraction), material,
                 fixed, t.optVec3("velocity").value_or(dem::Vec3{}));
    } catch (const std::exception& e) {
      t.fail("solid_fraction", e.what());
    }
    if (settle > 0.0) {
      if (scene_.settling)
        t.fail("settle_time", "only one deposition source may have a settling stage");
      scene_.settling = dem::SettlingStage{settle};
    }
  }

  void readFluid(const TomlTable& root) {
    const auto table = root.optTable("fluid");
    const std::vector<std::string> allowed = fluidModelNames();
    std::string model = "none";
    if (table)
      model = table->optString("model", allowed).value_or("none");
    if (options_.fluidOverride) {
      model = *options_.fluidOverride;
      if (std::find(allowed.begin(), allowed.end(), model) == allowed.end())
        throw SceneError(file_, table ? table->line("model") : 1, "fluid", "model",
                         "--fluid " + model +
                             ": no such fluid model in this build; allowed: " + joinQuoted(allowed));
    }
    // Validate every registered model table present, so a scene with [pnm] and [lbm] is checked whole.
    for (const auto& entry : fluidModels()) {
      auto modelTable = root.optTable(entry.name);
      if (entry.name != model && !modelTable)
        continue;
      dem::FluidSettings settings;
      settings.model = entry.name;
      if (entry.name == model) {
        if (!table)
          root.fail("", "fluid model \"" + model + "\" needs a [fluid] table (viscosity, density)");
        settings.viscosity = table->number("viscosity", NumberRange::positive());
        settings.density = table->number("density", NumberRange::positive());
      }

      if (!modelTable)
        root.fail("", "fluid model \"" + model + "\" needs its table [" + model + "]; see cases/README.md");
      entry.read(*modelTable, settings);
      modelTable->finish();
      if (entry.name == model)
        scene_.fluid = settings;
    }
    if (table) {
      for (const char* key : {"viscosity", "density"})
        table->optNumber(key, NumberRange::positive());
      table->finish();
    }
  }

  void readRun(const TomlTable& root) {
    const TomlTable t = requiredTable(root, "run", "duration and rayleigh_fraction or time_step");
    scene_.run.duration = t.number("duration", NumberRange::positive());
    scene_.run.rayleighFraction = t.optNumber("rayleigh_fraction", NumberRange::openClosed(0.0, 1.0));
    scene_.run.timeStep = t.optNumber("time_step", NumberRange::positive());
    if (scene_.run.rayleighFraction && scene_.run.timeStep)
      t.fail("time_step", "give rayleigh_fraction or time_step, not both");
    if (!scene_.run.rayleighFraction && !scene_.run.timeStep)
      t.fail("",
             "missing key rayleigh_fraction (fraction of the Rayleigh step, 0 < f <= 1) or time_step (s)");
    t.finish();
  }

  void readOutput(const TomlTable& root) {
    if (auto t = root.optTable("output")) {
      scene_.run.outputInterval = t->numberOr("interval", 0.0, NumberRange::nonNegative());
      scene_.output.hdf5 = t->booleanOr("hdf5", true);
      scene_.output.csv = t->booleanOr("csv", true);
      t->finish();
    }
  }

  [[noreturn]] void failParticle(std::size_t i, const std::string& problem) const {
    const Origin& o = origins_[i];
    throw SceneError(file_, o.line, o.table, o.key,
                     fmt::format("particle {} (entry {} of this source): {}", i, o.indexInSource, problem));
  }

  void checkParticles() const {
    const auto& box = scene_.domain.box;
    const auto& periodic = scene_.domain.periodic;
    const double tol = overlapTolerance_;
    double maxRadius = 0.0;
    for (std::size_t i = 0; i < scene_.particles.size(); ++i) {
      const auto& p = scene_.particles[i];
      maxRadius = std::max(maxRadius, p.radius);
      for (int k = 0; k < 3; ++k) {
        const double x = p.position[k];
        const bool inside = periodic[k] ? (x >= box.lo[k] && x <= box.hi[k])
                                        : (x - p.radius >= box.lo[k] - tol * p.radius &&
                                           x + p.radius <= box.hi[k] + tol * p.radius);
        if (!inside)
          failParticle(i,
                       fmt::format("centre {0} = {1:g} m, radius {2:g} m lies outside the domain along {0} "
                                   "(allowed: {3} from {4:g} to {5:g} m{6})",
                                   kAxes[k], x, p.radius, periodic[k] ? "centre" : "the whole sphere",
                                   box.lo[k], box.hi[k], periodic[k] ? ", periodic" : ""));
      }
      for (std::size_t w = 0; w < scene_.walls.size(); ++w) {
        const auto& wall = scene_.walls[w];
        const double distance = dem::dot(p.position - wall.point, wall.normal);
        if (distance < p.radius * (1.0 - tol))
          failParticle(
              i, fmt::format("lies {:g} m from wall \"{}\" ({} line {}) with radius {:g} m: it must be on "
                             "the side the normal points to, no closer than its radius",
                             distance, wall.name, wallTables_[w], wallLines_[w], p.radius));
      }
    }
    checkOverlaps(2.0 * maxRadius);
  }

  // Linked cells of edge >= the largest diameter; minimum image along periodic axes.
  void checkOverlaps(double cellEdge) const {
    const auto& box = scene_.domain.box;
    const auto& periodic = scene_.domain.periodic;
    std::array<int, 3> n{};
    const dem::Vec3 size = box.size();
    for (int k = 0; k < 3; ++k)
      n[k] = std::clamp(static_cast<int>(size[k] / cellEdge), 1, 256);
    auto cellOf = [&](const dem::Vec3& x, int k) {
      return std::clamp(static_cast<int>((x[k] - box.lo[k]) / size[k] * n[k]), 0, n[k] - 1);
    };
    std::unordered_map<long long, std::vector<std::size_t>> cells;
    auto keyOf = [&](int a, int b, int c) { return (static_cast<long long>(a) * n[1] + b) * n[2] + c; };
    const auto& ps = scene_.particles;
    for (std::size_t i = 0; i < ps.size(); ++i)
      cells[keyOf(cellOf(ps[i].position, 0), cellOf(ps[i].position, 1), cellOf(ps[i].position, 2))].push_back(
          i);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const int c[3] = {cellOf(ps[i].position, 0), cellOf(ps[i].position, 1), cellOf(ps[i].position, 2)};
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            int m[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
            bool outside = false;
            for (int k = 0; k < 3; ++k) {
              if (m[k] >= 0 && m[k] < n[k])
                continue;
              if (periodic[k])
                m[k] = (m[k] + n[k]) % n[k]; // small n: a cell may be visited twice, which is harmless
              else
                outside = true;
            }
            if (outside)
              continue;
            const auto it = cells.find(keyOf(m[0], m[1], m[2]));
            if (it == cells.end())
              continue;
            for (std::size_t j : it->second) {
              if (j <= i)
                continue;
              dem::Vec3 d = ps[j].position - ps[i].position;
              for (int k = 0; k < 3; ++k)
                if (periodic[k])
                  d[k] -= size[k] * std::round(d[k] / size[k]);
              const double overlap = ps[i].radius + ps[j].radius - dem::norm(d);
              const double fraction = overlap / std::min(ps[i].radius, ps[j].radius);
              if (fraction > overlapTolerance_) {
                const Origin& oj = origins_[j];
                failParticle(
                    i, fmt::format("overlaps particle {} ({} line {}, entry {}) by {:.3g} of the smaller "
                                   "radius; allowed: up to overlap_tolerance = {:g} ([domain])",
                                   j, oj.table, oj.line, oj.indexInSource, fraction, overlapTolerance_));
              }
            }
          }
    }
  }

  std::string file_;
  fs::path baseDir_;
  SceneReadOptions options_;
  dem::Scene scene_;
  std::vector<std::string> effects_;
  double overlapTolerance_ = 0.01;
  std::vector<Origin> origins_;
  std::vector<int> wallLines_;
  std::vector<std::string> wallTables_;
};

} // namespace

const std::vector<std::string>& knownEffects() {
  static const std::vector<std::string> names = {"gravity", "hertz_mindlin", "sliding_friction",
                                                 "rolling_friction", "van_der_waals"};
  return names;
}

dem::Scene parseScene(const std::string& text, const std::string& sourceName, const fs::path& baseDir,
                      const SceneReadOptions& options) {
  toml::value root;
  try {
    std::istringstream in(text);
    root = toml::parse(in, sourceName);
  } catch (const toml::syntax_error& e) {
    const int line = static_cast<int>(e.location().line());
    throw SceneError(sourceName, line, "", "", std::string("TOML syntax error: ") + e.what());
  }
  return Reader(sourceName, baseDir, options).read(root, text);
}

dem::Scene readScene(const fs::path& file, const SceneReadOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw SceneError(file.string(), 0, "", "", "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), file.string(), file.parent_path(), options);
}

} // namespace harness
