#include "chain.h"

#include <fmt/format.h>

namespace vsclab::detail {

Chain::Chain(const ClosedLoop& loop)
    : loop_(&loop),
      plant_(loop.plant.get()),
      actuator_(loop.actuator.get()),
      controller_(loop.controller.get()),
      np_(plant_->num_states()),
      na_(actuator_->num_states()),
      nc_(controller_->num_states()),
      nu_(plant_->num_inputs()),
      sat_lo_(loop.saturation.lower()),
      sat_hi_(loop.saturation.upper()) {
  int off = np_;
  off_a_ = off;
  off += na_;
  for (const auto& f : loop.filters) {
    off_f_.push_back(off);
    off += f->num_states();
    fout_off_.push_back(fout_total_);
    fout_total_ += f->num_outputs();
  }
  off_c_ = off;
  n_total_ = off + nc_;
  for (const auto& d : loop.input_disturbance) d_in_.push_back(d.get());
}

void Chain::init_workspace(Workspace& w, double reference, std::size_t row_size,
                           std::size_t aux_size, std::size_t sigma_size,
                           std::size_t plant_signals) const {
  const auto ny = static_cast<std::size_t>(plant_->num_outputs());
  w.cmd.assign(controller_->num_outputs(), 0.0);
  w.ref.assign(ny, 0.0);
  w.ref[0] = reference;
  w.y_meas.assign(ny, 0.0);
  w.y_true.assign(ny, 0.0);
  w.y_sensed.assign(ny, 0.0);
  w.d_out.assign(ny, 0.0);
  w.fout.assign(fout_total_, 0.0);
  w.act_out.assign(actuator_->num_outputs(), 0.0);
  w.plant_in.assign(plant_->num_inputs(), 0.0);
  w.plant_drive.assign(plant_->num_inputs(), 0.0);
  w.d_in.assign(plant_->num_inputs(), 0.0);
  w.memory.assign(controller_->memory_size(), 0.0);
  w.row.assign(row_size, 0.0);
  w.aux.assign(aux_size, 0.0);
  w.sigma.assign(sigma_size, 0.0);
  w.sigma_true.assign(sigma_size, 0.0);
  w.plant_signals.assign(plant_signals, 0.0);
  // Each filter reads the command or the previous filter's output; the buffers are not resized
  // after this, so the pointers hold for the run.
  ChainPass<double, ContinuousBlock>& p = w.pass;
  p.filters.clear();
  const double* in = w.cmd.data();
  for (std::size_t i = 0; i < loop_->filters.size(); ++i) {
    double* out = w.fout.data() + fout_off_[i];
    p.filters.push_back({loop_->filters[i].get(), static_cast<std::size_t>(off_f_[i]), in, out});
    in = out;
  }
  p.actuator = {actuator_, static_cast<std::size_t>(off_a_), in, w.act_out.data()};
  p.plant = plant_;
  p.plant_in = w.plant_in.data();
  p.plant_u = d_in_.empty() ? w.plant_in.data() : w.plant_drive.data();
  p.nu = static_cast<std::size_t>(nu_);
  p.lower = sat_lo_;
  p.upper = sat_hi_;
  p.disturbed = !d_in_.empty();
  p.controller_states = nc_ > 0;
}

void Chain::initial_state(double* x) const {
  plant_->initial_state(Span(x, np_));
  actuator_->initial_state(Span(x + off_a_, na_));
  for (std::size_t i = 0; i < loop_->filters.size(); ++i)
    loop_->filters[i]->initial_state(Span(x + off_f_[i], loop_->filters[i]->num_states()));
}

std::string Chain::describe_state(int i) const {
  auto name = [](const std::vector<std::string>& names, int j) {
    return j < static_cast<int>(names.size()) ? names[j] : std::to_string(j);
  };
  if (i < off_a_)
    return fmt::format("plant ({}) state {}", plant_->type_name(), name(plant_->state_names(), i));
  if (i < (loop_->filters.empty() ? off_c_ : off_f_[0]))
    return fmt::format("actuator ({}) state {}", actuator_->type_name(),
                       name(actuator_->state_names(), i - off_a_));
  for (std::size_t f = 0; f < loop_->filters.size(); ++f) {
    const Filter& filter = *loop_->filters[f];
    if (i < off_f_[f] + filter.num_states())
      return fmt::format("filter {} ({}) state {}", f + 1, filter.type_name(),
                         name(filter.state_names(), i - off_f_[f]));
  }
  return fmt::format("controller ({}) state {}", controller_->type_name(),
                     name(controller_->state_names(), i - off_c_));
}

}  // namespace vsclab::detail
