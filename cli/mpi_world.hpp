// The few collective operations the command line needs to run one campaign
// or one study over the ranks of an MPI job (`mpirun -n P fcstudy ...`,
// `srun fcstudy ...`). This header and cli/mpi_world.cpp are the only MPI
// code: a build without MPI (FC_MPI off) or a process not started by an MPI
// launcher sees a world of one rank, and every caller's single-process path
// is then exactly what it was.
#pragma once

#include <string>
#include <vector>

namespace fc::cli::mpi {

struct World {
  int rank = 0;
  int size = 1;
  bool several() const { return size > 1; }
};

// This process's place in the job. The first call starts MPI (and registers
// its finalization at exit) if the build has MPI and a launcher started the
// process; otherwise, and on later calls, it just answers.
World world();

// Whether `ok` holds on every rank (a barrier too). A world of one: `ok`.
bool all(bool ok);

// Rank 0 gets every rank's `bytes`, in rank order (its own first); the
// other ranks get an empty vector. A world of one: { bytes }.
std::vector<std::string> gather(const std::string& bytes);

}  // namespace fc::cli::mpi
