// Sweeps over MPI ranks (built only with OpenMPI): dynamic scheduling, one case at a time.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace occsim::app {

// Returns true if this process was started by mpirun with more than one rank.
bool mpi_launched();

// Runs `run_case` for every index of `todo` on ranks 1..N-1, handed out by rank 0 as ranks ask
// for work; returns this process's rank once every case is done. Initializes and finalizes MPI.
int mpi_sweep(const std::vector<std::size_t>& todo,
              const std::function<void(std::size_t)>& run_case);

// Ends every rank of the sweep at once with exit code `code` (MPI_Abort), for a failure that
// stops the whole sweep (a case could not write its outputs).
[[noreturn]] void mpi_abort(int code);

}  // namespace occsim::app
