#pragma once
// Where a rank of a distributed run brings its halo up to date: the particles of neighbouring
// ranks within one support of its own, whose staged fields the next pair pass reads. An
// evaluation of the rates calls the hook at each point where the fields a pass reads become final
// on this rank (HaloPoint); the hook would send this rank's boundary particles' staged values
// and receive the halo's into the stage. One process has no halo: no hook is set, and each point
// costs one test.

#include <functional>

#include "seiche/schemes/pair_stage.hpp"

namespace seiche {

enum class HaloPoint {
  Staged,           // the state equation's pressure and the staged fields (PairStage), before any pair pass
  WallState,        // the Adami walls' extrapolated pressure, density and ghost velocity
  DensityGradient,  // the renormalised density gradient of Antuono's diffusion
};

template <int D>
using HaloHook = std::function<void(HaloPoint, PairStage<D>&)>;

}  // namespace seiche
