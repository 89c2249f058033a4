// The MPI communicator of Comm::world() (the whole job, or this process alone inside a
// SoloScope), for the few core/ files that call MPI themselves.
#pragma once

#include <mpi.h>

#include "core/Comm.hpp"

namespace shrike {

inline MPI_Comm mpiWorld() {
  return *static_cast<MPI_Comm*>(Comm::world().raw());
}

}  // namespace shrike
