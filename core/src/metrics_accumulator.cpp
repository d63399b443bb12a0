#include "metrics_accumulator_impl.h"

namespace vsclab {

template struct BasicSignalStats<double>;
template class BasicMetricsAccumulator<double>;

}  // namespace vsclab
