#pragma once
/// \file filter.h
/// A filter in the chain between the controller and the actuator (an integrator for chattering
/// avoidance, a pre-filter, a general transfer function). Filters are applied in series.

#include "vsclab/core/block.h"

namespace vsclab {

class Filter : public ContinuousBlock {
 public:
  using ContinuousBlock::ContinuousBlock;
};

}  // namespace vsclab
