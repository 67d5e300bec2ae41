#pragma once
// ISPH over MPI ranks (schemes/isph.hpp, IsphRanks): each rank assembles the pressure rows of the
// particles it holds as one process does (its halo is wide enough for every row of its own
// particles); here the rows of its own particles become that rank's block of one distributed
// matrix, solved by hypre (Debian's libhypre-dev) with the case's Krylov method (BiCGSTAB or
// GMRES) and preconditioner (isph.preconditioner: "jacobi" is hypre's diagonal scaling, "ilut"
// hypre's ILUT on each rank's block, block Jacobi across the ranks), and the same retries.
//
// Groups tied to no known pressure (pin_untied_groups: a closed box, a droplet) may span ranks:
// their labels (the smallest global number of their members) and whether any row ties them travel
// through the halo, both ways, until no rank changes one; each such group's mean source is removed
// and its fluid particle of smallest identity takes p = 0 (one process takes the middle one in index
// order: either is a constant that moves nothing).
//
// The solve's sums run in an order that depends on the ranks and the preconditioner's blocks on the
// cut: a run on several ranks differs from one process, and from another rank count, within the
// solve's tolerance (isph.tolerance; docs/user-guide.md, "Runs on several ranks").

#include <memory>

#include "seiche/parallel/domain.hpp"
#include "seiche/schemes/isph.hpp"

namespace seiche::parallel {

// The ranks' side of a distributed ISPH run over `domain` (which must outlive it). A build
// without MPI throws (no run is ever distributed there).
template <int D>
std::unique_ptr<IsphRanks<D>> make_isph_ranks(Domain<D>& domain);

}  // namespace seiche::parallel
