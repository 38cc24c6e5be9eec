#include "cli/mpi_world.hpp"

#include <algorithm>
#include <cstdlib>

#include "support/parallel.hpp"

#ifdef FC_MPI
#include <mpi.h>
#endif

namespace fc::cli::mpi {

#ifdef FC_MPI

namespace {

// Started by mpirun (OpenMPI, MPICH/Hydra) or by Slurm's srun with PMI/PMIx:
// only then is MPI started, so a plain `fcstudy` never pays for (or prints
// the warnings of) a singleton MPI start.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

void finish() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace

World world() {
  static const World w = [] {
    World out;
    if (!launched_by_mpi()) return out;
    int provided = 0;
    // The OpenMP loops run inside one rank; only the main thread calls MPI.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit(finish);
    MPI_Comm_rank(MPI_COMM_WORLD, &out.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &out.size);
    // The ranks of this node share its cores: --threads 0 (every core) is
    // each rank's share of them.
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, out.rank, MPI_INFO_NULL, &node);
    int on_node = 1;
    MPI_Comm_size(node, &on_node);
    MPI_Comm_free(&node);
    set_processes_sharing_cores(on_node);
    return out;
  }();
  return w;
}

bool all(bool ok) {
  if (!world().several()) return ok;
  int mine = ok ? 1 : 0, every = 0;
  MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return every != 0;
}

std::vector<std::string> gather(const std::string& bytes) {
  const World w = world();
  if (!w.several()) return {bytes};
  // Sizes first (as 64-bit counts), then each rank's bytes by point-to-point
  // messages in chunks below INT_MAX, so no message is limited to 2 GB.
  const long long size = static_cast<long long>(bytes.size());
  std::vector<long long> sizes(static_cast<std::size_t>(w.size));
  MPI_Gather(&size, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  constexpr long long kChunk = 1 << 30;
  if (w.rank != 0) {
    for (long long at = 0; at < size; at += kChunk)
      MPI_Send(bytes.data() + at, static_cast<int>(std::min(kChunk, size - at)), MPI_CHAR, 0, 0, MPI_COMM_WORLD);
    return {};
  }
  std::vector<std::string> out(static_cast<std::size_t>(w.size));
  out[0] = bytes;
  for (int r = 1; r < w.size; ++r) {
    std::string& s = out[static_cast<std::size_t>(r)];
    s.resize(static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)]));
    for (long long at = 0; at < sizes[static_cast<std::size_t>(r)]; at += kChunk)
      MPI_Recv(&s[static_cast<std::size_t>(at)], static_cast<int>(std::min(kChunk, sizes[static_cast<std::size_t>(r)] - at)),
               MPI_CHAR, r, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  return out;
}

#else  // a build without MPI: always a world of one

World world() { return {}; }
bool all(bool ok) { return ok; }
std::vector<std::string> gather(const std::string& bytes) { return {bytes}; }

#endif

}  // namespace fc::cli::mpi
