#pragma once
/// \file actuator.h
/// An actuator: turns the (filtered) command into the input applied to the plant. Continuous
/// block; the saturation that follows it is a separate, stateless element (saturation.h).

#include "vsclab/core/block.h"

namespace vsclab {

class Actuator : public ContinuousBlock {
 public:
  using ContinuousBlock::ContinuousBlock;
};

}  // namespace vsclab
