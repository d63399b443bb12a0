#include "recorder.h"

#include <fmt/format.h>

namespace vsclab::detail {
namespace {

std::vector<std::string> channel_names(const std::string& base, int n) {
  if (n == 1) return {base};
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back(fmt::format("{}_{}", base, i));
  return out;
}

void add_prefixed(std::vector<std::string>& out, const std::string& prefix,
                  const std::vector<std::string>& names) {
  for (const auto& n : names) out.push_back(prefix + "." + n);
}

}  // namespace

Recorder::Recorder(const ClosedLoop& loop, const RunSettings& s)
    : loop_(&loop),
      states_(s.record_states),
      d_in_(!loop.input_disturbance.empty()),
      d_out_(!loop.output_disturbance.empty()),
      sigma_(loop.surface != nullptr) {
  auto add = [&](const std::vector<std::string>& names) {
    columns_.insert(columns_.end(), names.begin(), names.end());
  };
  columns_.push_back("t");
  add(channel_names("reference", loop.plant->num_outputs()));
  add(channel_names("y_measured", loop.plant->num_outputs()));
  add(channel_names("y", loop.plant->num_outputs()));
  add(channel_names("command", loop.controller->num_outputs()));
  for (std::size_t i = 0; i < loop.filters.size(); ++i)
    add(channel_names(fmt::format("filter{}", i + 1), loop.filters[i]->num_outputs()));
  add(channel_names("actuator", loop.actuator->num_outputs()));
  add(channel_names("plant_input", loop.plant->num_inputs()));
  if (d_in_) add(channel_names("d_input", loop.plant->num_inputs()));
  if (d_out_) add(channel_names("d_output", loop.plant->num_outputs()));
  if (sigma_) add(channel_names("sigma", loop.surface->num_outputs()));
  if (states_) {
    add_prefixed(columns_, "plant", loop.plant->state_names());
    add_prefixed(columns_, "actuator", loop.actuator->state_names());
    for (std::size_t i = 0; i < loop.filters.size(); ++i)
      add_prefixed(columns_, fmt::format("filter{}", i + 1), loop.filters[i]->state_names());
    add_prefixed(columns_, "controller", loop.controller->state_names());
    n_total_ =
        loop.plant->num_states() + loop.actuator->num_states() + loop.controller->num_states();
    for (const auto& f : loop.filters) n_total_ += f->num_states();
    // The controller memory is its discrete state (controller.h).
    add_prefixed(columns_, "memory", loop.controller->memory_names());
  }
  if (s.record_aux) {
    const std::vector<std::string> aux = loop.plant->aux_names();
    num_aux_ = aux.size();
    add(aux);
  }
}

void Recorder::fill_row(double t, const double* x, Workspace& w) const {
  std::size_t c = 0;
  auto put = [&](ConstSpan v) {
    for (double d : v) w.row[c++] = d;
  };
  w.row[c++] = t;
  put(w.ref);
  put(w.y_meas);
  put(w.y_true);
  put(w.cmd);
  put(w.fout);
  put(w.act_out);
  put(w.plant_in);
  if (d_in_) put(w.d_in);
  if (d_out_) put(w.d_out);
  if (sigma_) put(w.sigma);
  if (states_) {
    put(ConstSpan(x, static_cast<std::size_t>(n_total_)));
    put(w.memory);
  }
  if (num_aux_ > 0) {
    loop_->plant->aux(t, ConstSpan(x, static_cast<std::size_t>(loop_->plant->num_states())),
                      ConstSpan(w.pass.plant_u, w.plant_in.size()), w.aux);
    put(w.aux);
  }
}

}  // namespace vsclab::detail
