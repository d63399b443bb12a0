#pragma once
/// \file plant.h
/// The controlled plant: a continuous block whose input is the applied (saturated) actuator
/// force and whose output is the controlled quantity (the contact force for the pantograph).

#include "vsclab/core/block.h"

namespace vsclab {

class Plant : public ContinuousBlock {
 public:
  using ContinuousBlock::ContinuousBlock;
  /// True while a unilateral contact is open (the pantograph has left the wire). Plants without
  /// a contact never lose it. Counted by the `contact_loss_fraction` metric.
  bool contact_lost(double t, ConstSpan x) const { return do_contact_lost(t, x); }

 private:
  virtual bool do_contact_lost(double, ConstSpan) const { return false; }
};

}  // namespace vsclab
