// The MPI module's sweep (app/mpi_module.h): dynamic scheduling, one case at a time.
#include "app/mpi_module.h"

#include <mpi.h>

#include <cstdlib>

namespace {

constexpr int kAskTag = 1;   // a worker asks for a case (payload: the case it finished, or -1)
constexpr int kCaseTag = 2;  // rank 0 answers with a case index, or -1 to stop

}  // namespace

int occsim_mpi_sweep(const std::vector<std::size_t>& todo,
                     const std::function<void(std::size_t)>& run_case) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank == 0) {
    std::size_t next = 0;
    int stopped = 0;
    while (stopped < size - 1) {
      long finished = -1;
      MPI_Status status;
      MPI_Recv(&finished, 1, MPI_LONG, MPI_ANY_SOURCE, kAskTag, MPI_COMM_WORLD, &status);
      long answer = -1;
      if (next < todo.size())
        answer = static_cast<long>(todo[next++]);
      else
        ++stopped;
      MPI_Send(&answer, 1, MPI_LONG, status.MPI_SOURCE, kCaseTag, MPI_COMM_WORLD);
    }
  } else {
    long finished = -1;
    for (;;) {
      MPI_Send(&finished, 1, MPI_LONG, 0, kAskTag, MPI_COMM_WORLD);
      long index = -1;
      MPI_Recv(&index, 1, MPI_LONG, 0, kCaseTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index < 0) break;
      run_case(static_cast<std::size_t>(index));
      finished = index;
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return rank;
}

void occsim_mpi_abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return
}
