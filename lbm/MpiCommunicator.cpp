// MpiCommunicator: lbm::Communicator over MPI_COMM_WORLD (lbm/Decomposition.hpp), built when CMake
// found MPI (POREBENCH_HAVE_MPI); otherwise mpiWorld() is nullptr and every run is one rank.
#include "lbm/Decomposition.hpp"

#include <cstdio>
#include <cstdlib>
#include <vector>

#ifdef POREBENCH_HAVE_MPI
#include <mpi.h>
#endif

namespace lbm {

namespace {

// Started by mpirun (Open MPI, or a PMI-based launcher): only then is MPI initialised, so a plain
// `porebench` never loads the MPI runtime's start-up.
bool launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

} // namespace

#ifdef POREBENCH_HAVE_MPI

namespace {

class MpiCommunicator final : public Communicator {
public:
  MpiCommunicator() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  // MPI_Allgather, then the sum in rank order: the same bits on every rank, whatever the library's
  // reduction tree.
  void sumOrdered(std::span<double> values) const override {
    const int n = static_cast<int>(values.size());
    if (n == 0)
      return;
    std::vector<double> all(static_cast<std::size_t>(n) * size_);
    MPI_Allgather(values.data(), n, MPI_DOUBLE, all.data(), n, MPI_DOUBLE, MPI_COMM_WORLD);
    for (int k = 0; k < n; ++k) {
      double s = 0.0;
      for (int r = 0; r < size_; ++r)
        s += all[static_cast<std::size_t>(r) * n + k];
      values[k] = s;
    }
  }

  void maxAll(std::span<double> values) const override {
    if (!values.empty())
      MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MAX,
                    MPI_COMM_WORLD);
  }

  void exchange(std::span<const double> up, std::span<const double> down, std::span<double> fromBelow,
                std::span<double> fromAbove, bool periodic) const override {
    const int above = rank_ + 1 < size_ ? rank_ + 1 : (periodic ? 0 : MPI_PROC_NULL);
    const int below = rank_ > 0 ? rank_ - 1 : (periodic ? size_ - 1 : MPI_PROC_NULL);
    MPI_Sendrecv(up.data(), static_cast<int>(up.size()), MPI_DOUBLE, above, 1, fromBelow.data(),
                 static_cast<int>(fromBelow.size()), MPI_DOUBLE, below, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    MPI_Sendrecv(down.data(), static_cast<int>(down.size()), MPI_DOUBLE, below, 2, fromAbove.data(),
                 static_cast<int>(fromAbove.size()), MPI_DOUBLE, above, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }

private:
  int rank_ = 0, size_ = 1;
};

} // namespace

const Communicator* mpiWorld() {
  static const Communicator* world = []() -> const Communicator* {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      if (!launchedByMpirun())
        return nullptr;
      MPI_Init(nullptr, nullptr);
      std::atexit([] {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised)
          MPI_Finalize();
      });
    }
    static const MpiCommunicator comm;
    return comm.size() > 1 ? &comm : nullptr;
  }();
  return world;
}

bool mpiAvailable() {
  return true;
}

#else

const Communicator* mpiWorld() {
  static const bool warned = [] {
    if (launchedByMpirun())
      std::fprintf(stderr,
                   "warning: porebench was built without MPI (CMake found none, or POREBENCH_MPI=OFF): "
                   "every rank runs the whole lattice\n");
    return true;
  }();
  (void)warned;
  return nullptr;
}
bool mpiAvailable() {
  return false;
}

#endif

} // namespace lbm
