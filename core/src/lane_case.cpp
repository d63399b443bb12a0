#include "lane_case.h"

#include "case_run.h"

namespace vsclab::detail {

LaneCase::LaneCase(const Simulator& sim, bool own_metrics)
    : run_(std::make_unique<CaseRun>(CaseRun::impl_of(sim), own_metrics)) {
  Workspace& w = run_->workspace();
  signals_ = {w.y_true.data(),     w.act_out.data(),
              w.plant_in.data(),   w.plant_drive.data(),
              w.cmd.data(),        w.sigma.data(),
              w.y_meas.data(),     w.gains.empty() ? nullptr : w.gains.data(),
              w.memory.data(),     w.ref.data(),
              w.sigma_true.data(), w.plant_signals.data()};
}
LaneCase::~LaneCase() = default;

void LaneCase::initial_state(double* x) const { run_->simulator().chain->initial_state(x); }

void LaneCase::begin_step(std::int64_t k, double t, double* x) {
  run_->fill_reference(t);
  run_->measure_and_sample(k, t, x);
}

bool LaneCase::measure(std::int64_t k, double t) {
  run_->fill_reference(t);
  return run_->measure(k, t);
}

void LaneCase::sample(std::int64_t k, double t, double* x) {
  run_->simulator().sample_controller(k, t, x, run_->workspace());
}

void LaneCase::controller_inputs(double t) {
  run_->simulator().controller_inputs(t, run_->workspace());
}

const double* LaneCase::references(double t) {
  run_->fill_reference(t);
  return signals_.ref;
}

const double* LaneCase::output_disturbances(double t) {
  run_->simulator().sense(t, run_->workspace());
  return run_->workspace().d_out.data();
}

void LaneCase::account(std::int64_t k, double t, const double* x) { run_->account(k, t, x); }
void LaneCase::metric_signals(double t, const double* x) { run_->metric_signals(t, x); }
const std::vector<double>& LaneCase::aux(double t, const double* x) { return run_->aux(t, x); }
void LaneCase::progress(std::int64_t k, double t) { run_->progress(k, t); }

void LaneCase::disturb_input(double t) {
  run_->simulator().chain->disturb_input(t, run_->workspace());
}

void LaneCase::controller_derivatives(double t, const double* x, double* dx) const {
  run_->controller_derivatives(t, x, dx);
}

bool LaneCase::interrupted(std::int64_t k, double t, const std::atomic<bool>* cancel) {
  return run_->interrupted(k, t, cancel);
}

void LaneCase::fail_diverged(const double* x, double t, std::int64_t k) {
  run_->simulator().fail_diverged(x, t, k, run_->result());
}

bool LaneCase::ok() const { return run_->result().ok; }
RunResult LaneCase::finish() { return run_->finish(); }
RunResult LaneCase::finish(Metrics metrics) { return run_->finish(std::move(metrics)); }

}  // namespace vsclab::detail
