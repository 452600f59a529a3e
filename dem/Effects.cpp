// Effects: the effect table and the rows of the scene structs (design in Effects.hpp).
#include "dem/Effects.hpp"

#include <cstdio>

namespace dem {

const ParamTable<Material>& materialParams() {
  static const ParamTable<Material> table{{
      {.key = "name",
       .field = field<&Material::name>(),
       .doc = "unique; particles and walls refer to it",
       .required = true},
      {.key = "density",
       .field = field<&Material::density>(),
       .range = ParamRange::positive(),
       .unit = "kg/m^3",
       .doc = "solid density",
       .required = true},
      {.key = "young_modulus",
       .field = field<&Material::youngModulus>(),
       .range = ParamRange::positive(),
       .unit = "Pa",
       .doc = "Young's modulus E",
       .required = true},
      {.key = "poisson_ratio",
       .field = field<&Material::poissonRatio>(),
       .range = ParamRange::open(0.0, 0.5),
       .unit = "-",
       .doc = "Poisson's ratio",
       .required = true},
  }};
  return table;
}

const ParamTable<Domain>& domainParams() {
  static const ParamTable<Domain> table{
      {
          {.key = "lo",
           .field = field<&Domain::box, &Box::lo>(),
           .unit = "m",
           .doc = "lower corner",
           .required = true},
          {.key = "hi",
           .field = field<&Domain::box, &Box::hi>(),
           .unit = "m",
           .doc = "upper corner, above lo on every axis",
           .required = true},
          {.key = "periodic",
           .field = field<&Domain::periodic>(),
           .doc = "periodic axes; along a periodic axis the centre must be inside, else the whole sphere"},
      },
      [](const Domain& d) -> std::optional<ParamProblem> {
        static const char* axes[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k)
          if (!(d.box.hi[k] > d.box.lo[k])) {
            char text[160];
            std::snprintf(text, sizeof text, "hi.%s = %g must be greater than lo.%s = %g", axes[k],
                          d.box.hi[k], axes[k], d.box.lo[k]);
            return ParamProblem{"hi", text};
          }
        return std::nullopt;
      }};
  return table;
}

const ParamTable<RunControl>& runParams() {
  static const ParamTable<RunControl> table{
      {
          {.key = "duration",
           .field = field<&RunControl::duration>(),
           .range = ParamRange::positive(),
           .unit = "s",
           .doc = "simulated time of the run",
           .required = true},
          {.key = "rayleigh_fraction",
           .field = field<&RunControl::rayleighFraction>(),
           .range = ParamRange::openClosed(0.0, 1.0),
           .unit = "-",
           .doc =
               "time step as a fraction of the Rayleigh step of the smallest sphere (give this or time_step)",
           .citation = "paper: 0.2"},
          {.key = "time_step",
           .field = field<&RunControl::timeStep>(),
           .range = ParamRange::positive(),
           .unit = "s",
           .doc = "time step (give this or rayleigh_fraction)"},
      },
      [](const RunControl& r) -> std::optional<ParamProblem> {
        if (r.rayleighFraction && r.timeStep)
          return ParamProblem{"time_step", "give rayleigh_fraction or time_step, not both"};
        if (!r.rayleighFraction && !r.timeStep)
          return ParamProblem{"",
                              "missing key rayleigh_fraction (fraction of the Rayleigh step, 0 < f <= 1) or "
                              "time_step (s)"};
        return std::nullopt;
      }};
  return table;
}

const ParamTable<RunControl>& outputIntervalParams() {
  static const ParamTable<RunControl> table{{
      {.key = "interval",
       .field = field<&RunControl::outputInterval>(),
       .range = ParamRange::nonNegative(),
       .unit = "s",
       .doc = "simulated time between samples in result.h5; 0: the final state only"},
  }};
  return table;
}

const ParamTable<GravityEffect>& gravityParams() {
  static const ParamTable<GravityEffect> table{{
      {.key = "acceleration",
       .field = field<&GravityEffect::acceleration>(),
       .unit = "m/s^2",
       .doc = "gravitational acceleration"},
  }};
  return table;
}

const ParamTable<VanDerWaalsEffect>& vanDerWaalsParams() {
  static const ParamTable<VanDerWaalsEffect> table{
      {
          {.key = "hamaker",
           .field = field<&VanDerWaalsEffect::hamaker>(),
           .range = ParamRange::positive(),
           .unit = "J",
           .doc = "Hamaker constant H_a",
           .citation = "paper Eq. 3",
           .required = true},
          {.key = "min_separation",
           .field = field<&VanDerWaalsEffect::minSeparation>(),
           .range = ParamRange::positive(),
           .unit = "m",
           .doc = "h_min: the separation used at and below contact",
           .citation = "paper Eq. 3"},
          {.key = "cutoff",
           .field = field<&VanDerWaalsEffect::cutoff>(),
           .range = ParamRange::positive(),
           .unit = "m",
           .doc = "separation beyond which the force is zero"},
      },
      [](const VanDerWaalsEffect& v) -> std::optional<ParamProblem> {
        if (v.cutoff > v.minSeparation)
          return std::nullopt;
        char text[160];
        std::snprintf(text, sizeof text, "%g m must be greater than min_separation = %g m", v.cutoff,
                      v.minSeparation);
        return ParamProblem{"cutoff", text};
      }};
  return table;
}

const std::vector<EffectRow>& effectTable() {
  static const std::vector<EffectRow> rows = {
      {.name = "gravity",
       .doc = "body force m g on every particle",
       .table = EffectTable::Optional,
       .tableDocs = [] { return describeParams(gravityParams()); },
       .activate =
           [](Effects& e, const ParamSource* t) {
             e.gravity.emplace();
             if (t)
               readParams(gravityParams(), *t, *e.gravity);
           },
       .isActive = [](const Effects& e) { return e.gravity.has_value(); }},
      {.name = "hertz_mindlin",
       .doc = "Hertz normal contact with damping from the restitution, same law on walls",
       .citation = "Johnson 1985 Eq. 4.22; damping Tsuji, Tanaka, Ishida 1992",
       .materialKeys = {{
           {.key = "restitution",
            .field = field<&Material::restitution>(),
            .range = ParamRange::openClosed(0.0, 1.0),
            .unit = "-",
            .doc = "normal coefficient of restitution e",
            .required = true},
       }},
       .activate = [](Effects& e, const ParamSource*) { e.hertzMindlin.emplace(); },
       .isActive = [](const Effects& e) { return e.hertzMindlin.has_value(); }},
      {.name = "sliding_friction",
       .doc = "Mindlin tangential spring with a Coulomb limit",
       .citation = "Mindlin & Deresiewicz 1953",
       .needs = {"hertz_mindlin"},
       .needsReason = "it acts through the contact model",
       .materialKeys = {{
           {.key = "sliding_friction",
            .field = field<&Material::slidingFriction>(),
            .range = ParamRange::nonNegative(),
            .unit = "-",
            .doc = "sliding friction coefficient mu_s",
            .required = true},
       }},
       .activate = [](Effects& e, const ParamSource*) { e.slidingFriction.emplace(); },
       .isActive = [](const Effects& e) { return e.slidingFriction.has_value(); }},
      {.name = "rolling_friction",
       .doc = "constant-torque rolling resistance, torque mu_r R* F_n against the rolling velocity",
       .needs = {"hertz_mindlin", "sliding_friction"},
       .needsReason = "it acts at contacts, and rolling needs tangential grip",
       .materialKeys = {{
           {.key = "rolling_friction",
            .field = field<&Material::rollingFriction>(),
            .range = ParamRange::nonNegative(),
            .unit = "-",
            .doc = "rolling friction coefficient mu_r",
            .required = true},
       }},
       .activate = [](Effects& e, const ParamSource*) { e.rollingFriction.emplace(); },
       .isActive = [](const Effects& e) { return e.rollingFriction.has_value(); }},
      {.name = "van_der_waals",
       .doc = "Hamaker cohesion between spheres",
       .citation = "paper Eq. 3 (Hamaker 1937)",
       .needs = {"hertz_mindlin"},
       .needsReason = "it acts through the contact model",
       .table = EffectTable::Required,
       .tableDocs = [] { return describeParams(vanDerWaalsParams()); },
       .activate =
           [](Effects& e, const ParamSource* t) {
             e.vanDerWaals.emplace();
             readParams(vanDerWaalsParams(), *t, *e.vanDerWaals);
           },
       .isActive = [](const Effects& e) { return e.vanDerWaals.has_value(); }},
  };
  return rows;
}

const EffectRow* findEffect(const std::string& name) {
  for (const auto& row : effectTable())
    if (row.name == name)
      return &row;
  return nullptr;
}

std::vector<std::string> effectNames() {
  std::vector<std::string> names;
  for (const auto& row : effectTable())
    names.push_back(row.name);
  return names;
}

std::vector<std::string> Effects::names() const {
  std::vector<std::string> out;
  for (const auto& row : effectTable())
    if (row.isActive(*this))
      out.push_back(row.name);
  return out;
}

} // namespace dem
