// Integrator: the velocity-Verlet loops (design in Integrator.hpp).
#include "dem/Integrator.hpp"

#include "dem/InstabilityError.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace dem {

namespace {

// Cold path: name the first particle whose state is not finite.
[[noreturn]] void throwNonFiniteState(const ParticleStore& store, std::size_t step) {
  for (std::size_t i = 0; i < store.size(); ++i) {
    const char* what = nullptr;
    if (!std::isfinite(norm2(store.position[i])))
      what = "position";
    else if (!std::isfinite(norm2(store.velocity[i])))
      what = "velocity";
    else if (!std::isfinite(norm2(store.angularVelocity[i])))
      what = "angular velocity";
    else if (!std::isfinite(norm2(store.force[i])) || !std::isfinite(norm2(store.torque[i])))
      what = "force";
    if (what) {
      std::ostringstream msg;
      msg << "step " << step << ": particle " << store.sceneIndex[i] << " " << what
          << " is not finite (NaN or inf): reduce run.rayleigh_fraction (or run.time_step), or check the "
             "external (fluid) force and the van der Waals min_separation";
      throw InstabilityError(msg.str(), step, store.sceneIndex[i]);
    }
  }
  throw InstabilityError("step " + std::to_string(step) + ": the state is not finite", step, 0);
}

// The kick-drift loop over [begin, end) as a free function of plain pointers and values: inside
// the OpenMP lambda, GCC kept the loop's temporaries on the stack (a store and reload per
// particle, measured with perf: the integration stage took twice the time of the same loop in the
// engine before the split).
struct KickDriftArrays {
  Vec3* x;
  Vec3* v;
  Vec3* w;
  Vec3* f;
  Vec3* t;
  const Vec3* xBuild;
  const double* inverseMass;
  const double* inverseInertia;
  const double* mass;
  const std::uint32_t* ids;
  const Vec3* externalForce;
  const Vec3* externalTorque;
};

struct KickDriftSums {
  double maxDisplacement2 = 0.0;
  double finiteCheck = 0.0;
};

template <bool Gravity_T, bool External_T>
KickDriftSums kickDriftRange(const KickDriftArrays& a, double dt, Vec3 g, std::size_t begin,
                             std::size_t end) {
  const double h = 0.5 * dt;
  Vec3* __restrict xs = a.x;
  Vec3* __restrict vs = a.v;
  Vec3* __restrict ws = a.w;
  Vec3* __restrict fs = a.f;
  Vec3* __restrict ts = a.t;
  double localMax = 0.0, localCheck = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 vi = vs[i] + fs[i] * (a.inverseMass[i] * h);
    const Vec3 wi = ws[i] + ts[i] * (a.inverseInertia[i] * h);
    const Vec3 xi = xs[i] + vi * dt;
    vs[i] = vi;
    ws[i] = wi;
    xs[i] = xi;
    const double d2 = norm2(xi - a.xBuild[i]);
    localMax = std::max(localMax, d2);
    localCheck += d2 + norm2(wi);
    Vec3 fi{}, ti{};
    if constexpr (Gravity_T)
      fi = g * a.mass[i];
    if constexpr (External_T) {
      fi += a.externalForce[a.ids[i]];
      ti = a.externalTorque[a.ids[i]];
    }
    fs[i] = fi;
    ts[i] = ti;
  }
  return {localMax, localCheck};
}

} // namespace

Integrator::Integrator(double timeStep, int threads, std::optional<Vec3> gravity)
    : dt_(timeStep), threads_(threads), hasGravity_(gravity.has_value()), gravity_(gravity.value_or(Vec3{})),
      maxDisplacement2_(threads, 0.0), finiteCheck_(threads, 0.0) {
  chooseBodyForces(false);
}

void Integrator::chooseBodyForces(bool externalLoads) {
  static constexpr KickDriftFn variants[4] = {
      &Integrator::kickDriftWith<false, false>, &Integrator::kickDriftWith<false, true>,
      &Integrator::kickDriftWith<true, false>, &Integrator::kickDriftWith<true, true>};
  kickDrift_ = variants[(hasGravity_ ? 2 : 0) + (externalLoads ? 1 : 0)];
}

void Integrator::setBodyForces(ParticleStore& store) const {
  const bool external = store.hasExternalLoads();
  for (std::size_t i = 0; i < store.size(); ++i) {
    store.force[i] = hasGravity_ ? gravity_ * store.mass[i] : Vec3{};
    store.torque[i] = Vec3{};
    if (external) {
      store.force[i] += store.externalForce[store.sceneIndex[i]];
      store.torque[i] += store.externalTorque[store.sceneIndex[i]];
    }
  }
}

template <bool Gravity_T, bool External_T>
double Integrator::kickDriftWith(ParticleStore& store, const Vec3* positionsAtBuild, std::size_t step) {
  maxDisplacement2_.fill(0.0);
  finiteCheck_.fill(0.0);
  KickDriftArrays a{store.position.data(),    store.velocity.data(),       store.angularVelocity.data(),
                    store.force.data(),       store.torque.data(),         positionsAtBuild,
                    store.inverseMass.data(), store.inverseInertia.data(), store.mass.data(),
                    store.sceneIndex.data(),  store.externalForce.data(),  store.externalTorque.data()};
  const double dt = dt_;
  const Vec3 g = gravity_;
  forEachRange(threads_, store.size(), [&](std::size_t th, std::size_t begin, std::size_t end) {
    const KickDriftSums sums = kickDriftRange<Gravity_T, External_T>(a, dt, g, begin, end);
    maxDisplacement2_[th] = sums.maxDisplacement2;
    finiteCheck_[th] = sums.finiteCheck;
  });
  double maxDisplacement2 = 0.0, total = 0.0;
  for (std::size_t th = 0; th < static_cast<std::size_t>(threads_); ++th) {
    maxDisplacement2 = std::max(maxDisplacement2, maxDisplacement2_[th]);
    total += finiteCheck_[th];
  }
  if (!std::isfinite(total))
    throwNonFiniteState(store, step);
  return maxDisplacement2;
}

void Integrator::kick(ParticleStore& store) {
  forEachRange(threads_, store.size(), [&](std::size_t, std::size_t begin, std::size_t end) {
    const double h = 0.5 * dt_;
    Vec3* vs = store.velocity.data();
    Vec3* ws = store.angularVelocity.data();
    const Vec3* fs = store.force.data();
    const Vec3* ts = store.torque.data();
    const double* im = store.inverseMass.data();
    const double* ii = store.inverseInertia.data();
    for (std::size_t i = begin; i < end; ++i) {
      vs[i] += fs[i] * (im[i] * h);
      ws[i] += ts[i] * (ii[i] * h);
    }
  });
}

} // namespace dem
