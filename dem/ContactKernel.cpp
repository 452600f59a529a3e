// ContactKernel: the pair and wall contact loops and the contact history (design in
// ContactKernel.hpp; the laws in dem/contact/).
#include "dem/ContactKernel.hpp"

#include "dem/InstabilityError.hpp"
#include "dem/contact/HertzNormal.hpp"
#include "dem/contact/MindlinTangential.hpp"
#include "dem/contact/RollingResistance.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

namespace dem {

namespace {

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * fraction << "%";
  return s.str();
}

} // namespace

template <std::size_t... Laws_T> constexpr auto ContactKernel::pairPassTable(std::index_sequence<Laws_T...>) {
  return std::array<PairPassFn, sizeof...(Laws_T)>{
      &ContactKernel::pairPass<static_cast<unsigned>(Laws_T)>...};
}

template <std::size_t... Laws_T> constexpr auto ContactKernel::wallPassTable(std::index_sequence<Laws_T...>) {
  return std::array<WallPassFn, sizeof...(Laws_T)>{
      &ContactKernel::wallPass<static_cast<unsigned>(Laws_T)>...};
}

ContactKernel::ContactKernel(const Scene& scene, double timeStep, int threads, ParticleStore& store)
    : dt_(timeStep), threads_(threads), materialCount_(static_cast<int>(scene.materials.size())),
      wallContacts_(threads, 0), wallWorst_(threads, 0.0),
      maxOverlap_(-std::numeric_limits<double>::infinity()) {
  const Effects& e = scene.effects;
  for (int a = 0; a < materialCount_; ++a)
    for (int b = 0; b < materialCount_; ++b)
      pairTable_.push_back(makeMaterialPair(scene.materials[static_cast<std::size_t>(a)],
                                            scene.materials[static_cast<std::size_t>(b)]));
  for (const PlaneWall& wall : scene.walls) {
    wallPoint_.push_back(wall.point);
    wallNormal_.push_back(wall.normal / norm(wall.normal));
    wallName_.push_back(wall.name);
    for (int m = 0; m < materialCount_; ++m)
      wallTable_.push_back(makeMaterialPair(scene.materials[static_cast<std::size_t>(wall.material)],
                                            scene.materials[static_cast<std::size_t>(m)]));
  }
  if (e.vanDerWaals) {
    vanDerWaals_ = {e.vanDerWaals->hamaker, e.vanDerWaals->minSeparation, e.vanDerWaals->cutoff};
    reachExtra_ = vanDerWaals_.cutoff;
  }
  keepHistory_ = e.slidingFriction.has_value();
  if (keepHistory_ && !scene.walls.empty())
    store.enableWallSprings(scene.walls.size());

  // The kernel composition: one bit per optional law, one instantiation per mask, chosen here once.
  unsigned laws = 0;
  if (e.slidingFriction)
    laws |= kSlidingFriction;
  if (e.rollingFriction)
    laws |= kRollingFriction;
  if (e.vanDerWaals)
    laws |= kVanDerWaals;
  static constexpr auto pairPasses = pairPassTable(std::make_index_sequence<1u << kContactLawCount>{});
  static constexpr auto wallPasses = wallPassTable(std::make_index_sequence<1u << kContactLawCount>{});
  const bool contact = e.hertzMindlin.has_value();
  pairPass_ = contact ? pairPasses[laws] : nullptr;
  wallPass_ = contact && !scene.walls.empty() ? wallPasses[laws] : nullptr;

  if (threads_ > 1) {
    bufferForce_.assign(static_cast<std::size_t>(threads_ - 1), std::vector<Vec3>(store.size()));
    bufferTorque_.assign(static_cast<std::size_t>(threads_ - 1), std::vector<Vec3>(store.size()));
  }
}

void ContactKernel::adoptList(const NeighbourList& list, const ParticleStore& store) {
  const std::size_t n = store.size();
  const std::vector<std::uint32_t>& start = list.start();
  const std::vector<std::uint32_t>& neighbour = list.neighbour();
  if (keepHistory_) {
    // Carry the tangential springs over: a pair may now be listed under the other particle
    // (then the spring, defined as the displacement of j relative to i, changes sign).
    std::swap(spring_, previousSpring_);
    std::swap(touching_, previousTouching_);
    spring_.assign(neighbour.size(), Vec3{});
    touching_.assign(neighbour.size(), 0);
    const std::vector<std::uint32_t>& oldStart = list.previousStart();
    const std::vector<std::uint32_t>& oldNeighbour = list.previousNeighbour();
    const std::vector<int>& oldSlot = list.oldSlot();
    if (!oldStart.empty()) {
      const auto findOld = [&](std::uint32_t a, std::uint32_t b, Vec3& out) {
        for (std::uint32_t k = oldStart[a]; k < oldStart[a + 1]; ++k)
          if (oldNeighbour[k] == b) {
            out = previousSpring_[k];
            return previousTouching_[k] != 0;
          }
        return false;
      };
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t oi = static_cast<std::uint32_t>(oldSlot[i]);
        for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
          const std::uint32_t oj = static_cast<std::uint32_t>(oldSlot[neighbour[k]]);
          Vec3 h;
          if (findOld(oi, oj, h)) {
            spring_[k] = h;
            touching_[k] = 1;
          } else if (findOld(oj, oi, h)) {
            spring_[k] = -h;
            touching_[k] = 1;
          }
        }
      }
    }
  }
  const std::vector<double>& r = store.radius;
  entryConstants_.resize(neighbour.size());
  std::size_t longest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    longest = std::max<std::size_t>(longest, start[i + 1] - start[i]);
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::size_t j = neighbour[k];
      entryConstants_[k] = {r[i] * r[j] / (r[i] + r[j]), 1.0 / (store.inverseMass[i] + store.inverseMass[j]),
                            rollingTorqueCap(dt_, store.inverseInertia[i] + store.inverseInertia[j])};
    }
  }
  candidateStride_ = longest + 8;
  candidates_.resize(candidateStride_ * static_cast<std::size_t>(threads_));
  wasTouching_.resize(candidateStride_ * static_cast<std::size_t>(threads_));
  // Balance threads by pair count.
  threadBegin_.assign(static_cast<std::size_t>(threads_) + 1, n);
  threadBegin_[0] = 0;
  for (int th = 1; th < threads_; ++th) {
    const std::uint32_t target = static_cast<std::uint32_t>(neighbour.size() * static_cast<std::size_t>(th) /
                                                            static_cast<std::size_t>(threads_));
    threadBegin_[static_cast<std::size_t>(th)] =
        static_cast<std::size_t>(std::lower_bound(start.begin(), start.end() - 1, target) - start.begin());
  }
}

// Not vectorised (GCC): with the laws as shared functions the cost model judged the sliding +
// rolling pair loop just worth vectorising (1780 vs 1784), and the vectorised loop is slower and
// fuses other products into FMAs: on the 400-sphere settling bed, 1 thread, contact 1.19 s and
// results off the pre-split engine in the last bits (chaotic, porosity 0.4313 -> 0.4276);
// scalar: contact 1.05 s, the same as before the split, and the pre-split results bit for bit
// (docs/dem.md, 'Layout').
template <unsigned Laws_T>
__attribute__((optimize("no-tree-vectorize"))) void
ContactKernel::pairRange(std::size_t begin, std::size_t end, ParticleStore& store, const NeighbourList& list,
                         Vec3* fOut, Vec3* tOut, std::size_t& contactsOut, double& worstOut) {
  constexpr bool Friction = (Laws_T & kSlidingFriction) != 0;
  constexpr bool Rolling = (Laws_T & kRollingFriction) != 0;
  constexpr bool Vdw = (Laws_T & kVanDerWaals) != 0;
  std::size_t nContacts = 0;
  double worst = -std::numeric_limits<double>::infinity();
  const VanDerWaalsParams vdw = vanDerWaals_;
  const int nMat = materialCount_;
  const Vec3* shiftOf = list.box().imageShift.data();
  const Vec3* xs = store.position.data();
  const Vec3* vs = store.velocity.data();
  const Vec3* ws = store.angularVelocity.data();
  const double* rs = store.radius.data();
  const int* mat = store.material.data();
  const MaterialPair* table = pairTable_.data();
  const std::uint32_t* start = list.start().data();
  const std::uint32_t* js = list.neighbour().data();
  const std::uint8_t* shifts = list.imageCode().data();
  Vec3* hist = Friction ? spring_.data() : nullptr;
  std::uint8_t* touching = Friction ? touching_.data() : nullptr;
  const std::size_t scratch = candidateStride_ * static_cast<std::size_t>(omp_get_thread_num());
  std::uint8_t* wasTouching = Friction ? wasTouching_.data() + scratch : nullptr;
  const double dt = dt_;
  const double reachExtra = Vdw ? reachExtra_ : 0.0;
  const EntryConstants* constants = entryConstants_.data();
  std::uint32_t* cand = candidates_.data() + scratch;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 xi = xs[i], vi = vs[i], wi = ws[i];
    const double ri = rs[i];
    const MaterialPair* row = table + mat[i] * nMat;
    Vec3 fi{}, ti{};
    // Pass 1 (branch-free): select the entries within reach.
    std::uint32_t m = 0;
    for (std::uint32_t k = start[i]; k < start[i + 1]; ++k) {
      const std::uint32_t j = js[k];
      const Vec3 d = xs[j] + shiftOf[shifts[k]] - xi;
      const double reach = ri + rs[j] + reachExtra;
      const bool near = norm2(d) < reach * reach;
      if constexpr (Friction) {
        // Springs are valid only where touching[k] is set; it is cleared here and set again in
        // pass 2 for the pairs still in contact, so separated pairs restart from zero.
        wasTouching[m] = touching[k];
        touching[k] = 0;
      }
      cand[m] = k;
      m += near ? 1u : 0u;
    }
    // Pass 2: the interacting pairs.
    for (std::uint32_t c = 0; c < m; ++c) {
      const std::uint32_t k = cand[c];
      const std::uint32_t j = js[k];
      const Vec3 d = xs[j] + shiftOf[shifts[k]] - xi; // from i to j
      const double d2 = norm2(d);
      const double rj = rs[j];
      const double rsum = ri + rj;
      const double dist = std::sqrt(d2);
      const Vec3 nrm = d * (1.0 / dist);
      const double overlap = rsum - dist;
      Vec3 force{}; // on i
      if constexpr (Vdw)
        force = nrm * vanDerWaalsPairForce(vdw, ri, rj, overlap); // attractive, along +n for i
      if (overlap > 0.0) {
        ++nContacts;
        worst = std::max(worst, overlap / std::min(ri, rj));
        const MaterialPair& mp = row[mat[j]];
        const EntryConstants& ec = constants[k];
        const double rStar = ec.rStar;
        const HertzContactScale scale = hertzContactScale(rStar, ec.mStar, overlap);
        // Relative velocity of j with respect to i at the contact point (the middle of the overlap).
        const double armI = ri - 0.5 * overlap, armJ = rj - 0.5 * overlap;
        const Vec3 vrel = vs[j] - vi - cross(wi * armI + ws[j] * armJ, nrm);
        const double vn = dot(vrel, nrm);
        const double fn = hertzNormalForce(mp.normal, scale, overlap, vn); // > 0 repulsive
        force -= nrm * fn;
        const double absFn = std::max(fn, 0.0); // no friction from the tensile damping tail
        if constexpr (Friction) {
          const TangentialContact tangential = mindlinTangentialForce(
              mp.tangential, scale, nrm, vrel, vn, wasTouching[c] ? hist[k] : Vec3{}, dt, absFn);
          hist[k] = tangential.spring;
          touching[k] = 1;
          force += tangential.force;
          const Vec3 nxf = cross(nrm, tangential.force);
          ti += nxf * armI;
          tOut[j] += nxf * armJ;
        }
        if constexpr (Rolling) {
          const Vec3 rolling =
              rollingResistanceTorque(mp.rolling, rStar, absFn, wi - ws[j], nrm, ec.rollingCap);
          ti -= rolling;
          tOut[j] += rolling;
        }
      }
      fi += force;
      fOut[j] -= force;
    }
    fOut[i] += fi;
    tOut[i] += ti;
  }
  contactsOut += nContacts;
  worstOut = std::max(worstOut, worst);
}

template <unsigned Laws_T> void ContactKernel::pairPass(ParticleStore& store, const NeighbourList& list) {
  const std::size_t n = store.size();
  std::size_t nContacts = 0;
  double worst = -std::numeric_limits<double>::infinity();
  std::vector<Vec3>& f = store.force;
  std::vector<Vec3>& t = store.torque;
  if (threads_ == 1) {
    pairRange<Laws_T>(0, n, store, list, f.data(), t.data(), nContacts, worst);
  } else {
#pragma omp parallel num_threads(threads_) reduction(+ : nContacts) reduction(max : worst)
    {
      const int th = omp_get_thread_num();
      Vec3* fo = th == 0 ? f.data() : bufferForce_[static_cast<std::size_t>(th - 1)].data();
      Vec3* to = th == 0 ? t.data() : bufferTorque_[static_cast<std::size_t>(th - 1)].data();
      pairRange<Laws_T>(threadBegin_[static_cast<std::size_t>(th)],
                        threadBegin_[static_cast<std::size_t>(th) + 1], store, list, fo, to, nContacts,
                        worst);
#pragma omp barrier
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        for (int b = 0; b < threads_ - 1; ++b) {
          Vec3& bf = bufferForce_[static_cast<std::size_t>(b)][i];
          Vec3& bt = bufferTorque_[static_cast<std::size_t>(b)][i];
          f[i] += bf;
          t[i] += bt;
          bf = Vec3{};
          bt = Vec3{};
        }
    }
  }
  contacts_ = nContacts;
  maxOverlap_ = worst;
}

template <unsigned Laws_T> void ContactKernel::wallPass(ParticleStore& store) {
  constexpr bool Friction = (Laws_T & kSlidingFriction) != 0;
  constexpr bool Rolling = (Laws_T & kRollingFriction) != 0;
  constexpr bool Vdw = (Laws_T & kVanDerWaals) != 0;
  wallContacts_.fill(0);
  wallWorst_.fill(-std::numeric_limits<double>::infinity());
  forEachRange(threads_, store.size(), [&](std::size_t th, std::size_t begin, std::size_t end) {
    const std::size_t nw = wallPoint_.size();
    const VanDerWaalsParams vdw = vanDerWaals_;
    const double reachExtra = Vdw ? reachExtra_ : 0.0;
    const double dt = dt_;
    const Vec3* xs = store.position.data();
    const Vec3* vs = store.velocity.data();
    const Vec3* ws = store.angularVelocity.data();
    Vec3* fs = store.force.data();
    Vec3* ts = store.torque.data();
    const double* rs = store.radius.data();
    const double* im = store.inverseMass.data();
    const double* ii = store.inverseInertia.data();
    const double* ms = store.mass.data();
    const int* mat = store.material.data();
    Vec3* hist = Friction ? store.wallSpring.data() : nullptr;
    std::size_t localContacts = 0;
    double localWorst = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < nw; ++k) {
      const Vec3 nwk = wallNormal_[k], pk = wallPoint_[k];
      const Vec3 nrm = -nwk; // from the particle towards the wall
      const MaterialPair* row = wallTable_.data() + k * static_cast<std::size_t>(materialCount_);
      for (std::size_t i = begin; i < end; ++i) {
        const double ri = rs[i];
        const double s = dot(xs[i] - pk, nwk); // centre height above the wall
        if (s >= ri + reachExtra || im[i] == 0.0) {
          // Out of reach (or fixed: fixed particles do not touch walls).
          if constexpr (Friction)
            hist[i * nw + k] = Vec3{};
          continue;
        }
        const double overlap = ri - s;
        Vec3 force{};
        if constexpr (Vdw)
          force = nrm * vanDerWaalsWallForce(vdw, ri, overlap);
        if (overlap > 0.0) {
          ++localContacts;
          localWorst = std::max(localWorst, overlap / ri);
          const MaterialPair& mp = row[mat[i]];
          const HertzContactScale scale = hertzContactScale(ri, ms[i], overlap); // R* = R_i, m* = m_i
          const Vec3 vi = vs[i], wi = ws[i];
          const Vec3 vrel = -vi - cross(wi * ri, nrm); // wall at rest
          const double vn = dot(vrel, nrm);
          const double fn = hertzNormalForce(mp.normal, scale, overlap, vn);
          force -= nrm * fn;
          const double absFn = std::max(fn, 0.0); // no friction from the tensile damping tail
          Vec3 torque{};
          if constexpr (Friction) {
            const TangentialContact tangential =
                mindlinTangentialForce(mp.tangential, scale, nrm, vrel, vn, hist[i * nw + k], dt, absFn);
            hist[i * nw + k] = tangential.spring;
            force += tangential.force;
            torque = cross(nrm, tangential.force) * ri;
          }
          if constexpr (Rolling)
            torque -= rollingResistanceTorque(mp.rolling, ri, absFn, wi, nrm, rollingTorqueCap(dt, ii[i]));
          ts[i] += torque;
        } else if constexpr (Friction) {
          hist[i * nw + k] = Vec3{};
        }
        fs[i] += force;
      }
    }
    wallContacts_[th] = localContacts;
    wallWorst_[th] = localWorst;
  });
  for (std::size_t th = 0; th < static_cast<std::size_t>(threads_); ++th) {
    contacts_ += wallContacts_[th];
    maxOverlap_ = std::max(maxOverlap_, wallWorst_[th]);
  }
}

void ContactKernel::checkOverlap(const ParticleStore& store, const NeighbourList& list, std::size_t step,
                                 double limit) const {
  if (maxOverlap_ <= limit)
    return;
  // Cold path: find the worst contact and name it.
  const std::vector<Vec3>& x = store.position;
  const std::vector<double>& r = store.radius;
  double worst = -1.0;
  std::size_t a = 0;
  std::string with;
  for (std::size_t i = 0; i < store.size() && hasPairs(); ++i)
    for (std::uint32_t k = list.start()[i]; k < list.start()[i + 1]; ++k) {
      const std::size_t j = list.neighbour()[k];
      const double d = norm(x[j] + list.box().imageShift[list.imageCode()[k]] - x[i]);
      const double ov = (r[i] + r[j] - d) / std::min(r[i], r[j]);
      if (ov > worst) {
        worst = ov;
        a = i;
        with = "particle " + std::to_string(store.sceneIndex[j]);
      }
    }
  for (std::size_t i = 0; i < store.size(); ++i)
    for (std::size_t k = 0; k < wallPoint_.size(); ++k) {
      const double ov = (r[i] - dot(x[i] - wallPoint_[k], wallNormal_[k])) / r[i];
      if (ov > worst && store.inverseMass[i] > 0.0) {
        worst = ov;
        a = i;
        with = "wall '" + wallName_[k] + "'";
      }
    }
  std::ostringstream msg;
  msg << "step " << step << ": particle " << store.sceneIndex[a] << " overlap " << percent(worst)
      << " of radius with " << with << " exceeds " << percent(limit)
      << ": reduce run.rayleigh_fraction (or run.time_step) or raise the stiffness (young_modulus)";
  throw InstabilityError(msg.str(), step, store.sceneIndex[a]);
}

double ContactKernel::elasticEnergy(const ParticleStore& store, const NeighbourList& list) const {
  double e = 0.0;
  if (!hasPairs())
    return 0.0;
  const std::vector<Vec3>& x = store.position;
  const std::vector<double>& r = store.radius;
  for (std::size_t i = 0; i < store.size(); ++i) {
    for (std::uint32_t k = list.start()[i]; k < list.start()[i + 1]; ++k) {
      const std::size_t j = list.neighbour()[k];
      const double overlap = r[i] + r[j] - norm(x[j] + list.box().imageShift[list.imageCode()[k]] - x[i]);
      if (overlap > 0.0) {
        const double rStar = r[i] * r[j] / (r[i] + r[j]);
        e += hertzElasticEnergy(pairConstants(store.material[i], store.material[j]).normal, rStar, overlap);
      }
    }
    for (std::size_t k = 0; k < wallPoint_.size(); ++k) {
      const double overlap = r[i] - dot(x[i] - wallPoint_[k], wallNormal_[k]);
      if (overlap > 0.0 && store.inverseMass[i] > 0.0) {
        const MaterialPair& mp = wallTable_[k * static_cast<std::size_t>(materialCount_) +
                                            static_cast<std::size_t>(store.material[i])];
        e += hertzElasticEnergy(mp.normal, r[i], overlap);
      }
    }
  }
  return e;
}

std::vector<ContactView> ContactKernel::contacts(const ParticleStore& store,
                                                 const NeighbourList& list) const {
  std::vector<ContactView> out;
  if (!hasPairs())
    return out;
  const std::vector<Vec3>& x = store.position;
  const std::vector<double>& r = store.radius;
  for (std::size_t i = 0; i < store.size(); ++i) {
    for (std::uint32_t k = list.start()[i]; k < list.start()[i + 1]; ++k) {
      const std::size_t j = list.neighbour()[k];
      const Vec3 image = x[j] + list.box().imageShift[list.imageCode()[k]];
      const double overlap = r[i] + r[j] - norm(image - x[i]);
      if (overlap > 0.0) {
        const double rStar = r[i] * r[j] / (r[i] + r[j]);
        const double force = pairConstants(store.material[i], store.material[j]).normal.hertz43E *
                             std::sqrt(rStar * overlap) * overlap;
        out.push_back({store.sceneIndex[i], store.sceneIndex[j], x[i], image, overlap, force});
      }
    }
    for (std::size_t k = 0; k < wallPoint_.size(); ++k) {
      const double distance = dot(x[i] - wallPoint_[k], wallNormal_[k]);
      const double overlap = r[i] - distance;
      if (overlap > 0.0 && store.inverseMass[i] > 0.0) {
        const MaterialPair& mp = wallTable_[k * static_cast<std::size_t>(materialCount_) +
                                            static_cast<std::size_t>(store.material[i])];
        const double force = mp.normal.hertz43E * std::sqrt(r[i] * overlap) * overlap;
        out.push_back({store.sceneIndex[i], -1, x[i], x[i] - distance * wallNormal_[k], overlap, force});
      }
    }
  }
  return out;
}

} // namespace dem
