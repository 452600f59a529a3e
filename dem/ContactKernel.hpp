// ContactKernel: the contact forces of the DEM engine, particle-particle (over the half list of
// dem::NeighbourList) and particle-wall (infinite planes), with the contact history they need.
//
// Composition: the normal law (dem/contact/HertzNormal.hpp) acts at every contact; the optional
// laws below are one bit each of a compile-time mask, and the pair and wall loops are templates on
// that mask (`if constexpr` per law). The mask matching Scene::effects is computed once in the
// constructor and picks one instantiation of each loop (a table over all 2^kContactLawCount masks);
// no loop tests an effect flag. The laws themselves are the pure functions of dem/contact/, called
// by both loops:
//   HertzNormal.hpp        always (effect hertz_mindlin)
//   MindlinTangential.hpp  kSlidingFriction (sliding_friction)
//   RollingResistance.hpp  kRollingFriction (rolling_friction)
//   VanDerWaals.hpp        kVanDerWaals (van_der_waals): widens the reach by its cut-off
// Contact point: for a pair, the middle of the overlap (lever arms R_i - delta/2, R_j - delta/2, for
// the relative velocity and the torques), which makes the pair conserve angular momentum exactly
// (with lever arms R_i, R_j the moments leave a residual delta n x F_t). Against a wall the lever arm
// is R_i (the wall takes up angular momentum anyway; rigid-body theory uses R), R* = R_i, m* = m_i.
// Fixed particles do not touch walls.
// Contact history: the tangential spring of each list entry (carried over at a rebuild by matching
// pairs through their pre-build slots, adoptList) and of each particle-wall pair (the optional field
// ParticleStore::wallSpring, which moves with the particles through the sort). A spring restarts from
// zero when its contact opens.
// Threads: OpenMP over particle ranges balanced by pair count; thread 0 adds into the store's force
// arrays, thread k > 0 into its own buffer, summed afterwards (no atomics, no races).
#pragma once

#include "dem/ContactView.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/ParticleStore.hpp"
#include "dem/Scene.hpp"
#include "dem/ThreadRanges.hpp"
#include "dem/contact/MaterialPair.hpp"
#include "dem/contact/VanDerWaals.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dem {

// The optional contact laws, one bit each of the kernels' template mask.
enum ContactLaw : unsigned {
  kSlidingFriction = 1u << 0,
  kRollingFriction = 1u << 1,
  kVanDerWaals = 1u << 2,
};
inline constexpr unsigned kContactLawCount = 3;

class ContactKernel {
public:
  // Builds the material-pair tables and chooses the loops for scene.effects; allocates the wall
  // springs in `store` when sliding friction acts against walls.
  ContactKernel(const Scene& scene, double timeStep, int threads, ParticleStore& store);

  bool hasPairs() const { return pairPass_ != nullptr; } // hertz_mindlin listed
  bool hasWalls() const { return wallPass_ != nullptr; } // hertz_mindlin and at least one wall
  // How far beyond touching two surfaces interact (the van der Waals cut-off, else 0), m.
  double reachBeyondContact() const { return reachExtra_; }

  // After each NeighbourList::rebuild with pairs: carries the springs over, computes the per-entry
  // constants and balances the threads by pair count.
  void adoptList(const NeighbourList& list, const ParticleStore& store);
  // Add the contact forces and torques into store.force/torque. pairForces restarts the contact
  // diagnostics, wallForces adds to them, so call pairForces first.
  void pairForces(ParticleStore& store, const NeighbourList& list) { (this->*pairPass_)(store, list); }
  void wallForces(ParticleStore& store) { (this->*wallPass_)(store); }

  std::size_t contactCount() const { return contacts_; }
  double maxOverlapFraction() const { return maxOverlap_; }
  // Throws dem::InstabilityError naming the worst contact if maxOverlapFraction() > limit.
  void checkOverlap(const ParticleStore& store, const NeighbourList& list, std::size_t step,
                    double limit) const;
  // Hertz elastic energy of the current contacts, J (hertzElasticEnergy).
  double elasticEnergy(const ParticleStore& store, const NeighbourList& list) const;
  // The touching pairs and particle-wall contacts of the current positions (dem/ContactView.hpp).
  std::vector<ContactView> contacts(const ParticleStore& store, const NeighbourList& list) const;

private:
  using PairPassFn = void (ContactKernel::*)(ParticleStore&, const NeighbourList&);
  using WallPassFn = void (ContactKernel::*)(ParticleStore&);
  // Per list entry, computed at each build (they depend only on the pair and dt).
  struct EntryConstants {
    double rStar;      // R_i R_j / (R_i + R_j)
    double mStar;      // 1 / (1/m_i + 1/m_j)
    double rollingCap; // rollingTorqueCap(dt, 1/I_i + 1/I_j)
  };

  template <std::size_t... Laws_T> static constexpr auto pairPassTable(std::index_sequence<Laws_T...>);
  template <std::size_t... Laws_T> static constexpr auto wallPassTable(std::index_sequence<Laws_T...>);
  template <unsigned Laws_T> void pairPass(ParticleStore& store, const NeighbourList& list);
  template <unsigned Laws_T> void wallPass(ParticleStore& store);
  template <unsigned Laws_T>
  void pairRange(std::size_t begin, std::size_t end, ParticleStore& store, const NeighbourList& list,
                 Vec3* forceOut, Vec3* torqueOut, std::size_t& contactsOut, double& worstOut);
  const MaterialPair& pairConstants(int materialI, int materialJ) const {
    return pairTable_[static_cast<std::size_t>(materialI * materialCount_ + materialJ)];
  }

  double dt_;
  int threads_;
  int materialCount_;
  std::vector<MaterialPair> pairTable_; // [mi * materialCount_ + mj]
  std::vector<MaterialPair> wallTable_; // [wall * materialCount_ + m]
  std::vector<Vec3> wallPoint_, wallNormal_;
  std::vector<std::string> wallName_;
  VanDerWaalsParams vanDerWaals_;
  double reachExtra_ = 0.0;
  bool keepHistory_ = false;
  PairPassFn pairPass_ = nullptr;
  WallPassFn wallPass_ = nullptr;

  // Contact history of the list entries (and of the previous build while it is carried over).
  std::vector<Vec3> spring_, previousSpring_;
  std::vector<std::uint8_t> touching_, previousTouching_; // per entry: spring valid (in contact)
  std::vector<EntryConstants> entryConstants_;
  // Per-thread scratch of the pair loop, candidateStride_ entries per thread.
  std::vector<std::uint32_t> candidates_;
  std::vector<std::uint8_t> wasTouching_;
  std::size_t candidateStride_ = 0;
  std::vector<std::size_t> threadBegin_;
  std::vector<std::vector<Vec3>> bufferForce_, bufferTorque_;
  ThreadSlots<std::size_t> wallContacts_;
  ThreadSlots<double> wallWorst_;

  // Diagnostics of the last evaluation.
  std::size_t contacts_ = 0;
  double maxOverlap_;
};

} // namespace dem
