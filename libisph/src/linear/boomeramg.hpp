#pragma once
/// \file boomeramg.hpp
/// The one configuration of hypre's BoomerAMG, shared by the one-rank and the distributed CG.
/// Internal to libisph's linear solvers (it names hypre's types).
#include <HYPRE_parcsr_ls.h>

namespace isph {

/// hypre's BoomerAMG as CG's preconditioner: one symmetric V-cycle (HMIS coarsening, extended+i
/// interpolation, forward Gauss-Seidel down and backward up, the coarsest level solved directly;
/// docs/performance.md). The caller destroys it (HYPRE_BoomerAMGDestroy).
HYPRE_Solver make_boomeramg();

} // namespace isph
