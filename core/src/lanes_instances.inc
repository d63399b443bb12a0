// The ensemble engine (ensemble_engine.h) for one instruction set, VSCLAB_LANE_ARCH: included by
// lanes_avx2.cpp and lanes_avx512.cpp, each compiled with its instruction set
// (vsclab_lane_units in core/CMakeLists.txt). The blocks' lane paths are instantiated in the
// units that vsclab_lane_components writes (the same file).
#include "vsclab/core/lane_batch.h"
// (lane_batch.h first: the engine's templates see its lane::Ops specialisations)
#include "ensemble_engine.h"

namespace vsclab::detail {
template std::unique_ptr<const Ensemble> make_lane_ensemble<VSCLAB_LANE_ARCH>(EnsembleSetup);
}  // namespace vsclab::detail
