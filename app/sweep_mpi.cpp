#include "app/sweep_mpi.h"

#include <cstdlib>

#include "app/mpi_module.h"
#include "io/shared_library.h"

namespace occsim::app {

bool mpi_launched() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size != nullptr && std::atoi(size) > 1;
}

const MpiModule& mpi_module() {
  static const MpiModule module = [] {
    const io::SharedLibrary library(OCCSIM_MPI_MODULE, true,
                                    "built with occsim when OpenMPI is installed");
    MpiModule m;
    m.sweep = library.function<MpiModule::Sweep>("occsim_mpi_sweep");
    m.abort = library.function<MpiModule::Abort>("occsim_mpi_abort");
    return m;
  }();
  return module;
}

int mpi_sweep(const std::vector<std::size_t>& todo,
              const std::function<void(std::size_t)>& run_case) {
  return mpi_module().sweep(todo, run_case);
}

void mpi_abort(int code) {
  mpi_module().abort(code);
  std::_Exit(code);  // the module's abort does not return; this satisfies [[noreturn]]
}

}  // namespace occsim::app
