#pragma once
/// \file mpi_session.hpp
/// The process's MPI session: the linear solvers' engine (hypre) needs MPI even on one process.

namespace isph {

/// Starts MPI (under a launcher, or as a single process) once per process, with hypre, and
/// finalises both at exit.
void start_mpi();

} // namespace isph
