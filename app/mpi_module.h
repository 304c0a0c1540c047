// The MPI part of occsim sweeps, built apart as a module (liboccsim_mpi.so, loaded at run time:
// io/shared_library.h) so that only sweeps under mpirun load OpenMPI; linked into the program,
// it costs every occsim process 3 ms at start. app/sweep_mpi.h calls it; the module defines the
// entry points below (app/mpi_module.cpp).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace occsim::app {

struct MpiModule {
  // app::mpi_sweep's work (app/sweep_mpi.h).
  using Sweep = int(const std::vector<std::size_t>& todo,
                    const std::function<void(std::size_t)>& run_case);
  // MPI_Abort of every rank with exit code `code`; does not return.
  using Abort = void(int code);
  Sweep* sweep = nullptr;
  Abort* abort = nullptr;
};

// Returns the module's entry points, loading it (and OpenMPI, its symbols global for OpenMPI's
// own components) the first time; throws std::runtime_error naming it if it cannot be loaded.
const MpiModule& mpi_module();

}  // namespace occsim::app

// The module's entry points (C names, for dlsym).
extern "C" occsim::app::MpiModule::Sweep occsim_mpi_sweep;
extern "C" occsim::app::MpiModule::Abort occsim_mpi_abort;
