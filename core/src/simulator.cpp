#include "vsclab/core/simulator.h"

#include <fmt/format.h>

#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/explicit_generic_rk.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <array>
#include <cmath>
#include <functional>
#include <utility>
#include <limits>

#include "vsclab/core/block_kernel.h"
#include "vsclab/core/error.h"
#include "vsclab/core/spectrum.h"

namespace vsclab {
namespace {

namespace odeint = boost::numeric::odeint;

// Explicit midpoint rule (RK2): k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1), x⁺ = x + h k2.
struct MidpointA1 : boost::array<double, 1> {
  MidpointA1() { (*this)[0] = 0.5; }
};
struct MidpointB : boost::array<double, 2> {
  MidpointB() { (*this)[0] = 0.0, (*this)[1] = 1.0; }
};
struct MidpointC : boost::array<double, 2> {
  MidpointC() { (*this)[0] = 0.0, (*this)[1] = 0.5; }
};
template <class State>
class Midpoint : public odeint::explicit_generic_rk<2, 2, State, double, State, double> {
 public:
  Midpoint()
      : odeint::explicit_generic_rk<2, 2, State, double, State, double>(
            boost::fusion::make_vector(MidpointA1()), MidpointB(), MidpointC()) {}
};
template <class State>
using Euler = odeint::euler<State>;
template <class State>
using Rk4 = odeint::runge_kutta4<State>;

/// Stacked states of up to this many entries are stepped as std::array<double, n>: odeint then
/// uses its array_algebra, loops of a compile-time length over a local array (unrolled, no
/// aliasing to assume, no resizing), instead of range_algebra over a heap std::vector. The
/// operations, element by element, are the same: the trajectory is bit-identical. Larger
/// states keep std::vector.
constexpr std::size_t kMaxFixedStates = 16;

enum class StepperKind { Euler, Midpoint, Rk4 };

StepperKind stepper_kind(const std::string& name) {
  if (name == "euler") return StepperKind::Euler;
  if (name == "midpoint") return StepperKind::Midpoint;
  return StepperKind::Rk4;
}

/// Number of steps h in `period`, which must be a positive integer multiple of h. The error
/// names the table the key belongs to (`component`: "run", "controller", "sensor"), so a study
/// loader can point at the line that set it.
std::int64_t multiple_of_step(double period, double h, const char* component, const char* key) {
  const double ratio = period / h;
  const auto n = static_cast<std::int64_t>(std::llround(ratio));
  if (n < 1 || std::fabs(ratio - static_cast<double>(n)) > 1e-6 * ratio)
    throw ParamError(component, key, fmt::format("{}", period),
                     fmt::format("must be a positive integer multiple of step_s = {} s", h));
  return n;
}

std::vector<std::string> channel_names(const std::string& base, int n) {
  if (n == 1) return {base};
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back(fmt::format("{}_{}", base, i));
  return out;
}

/// Online metrics of channel 0 over the evaluation window (metrics.h).
class MetricsAccumulator {
 public:
  MetricsAccumulator(const RunSettings& s, double reach_band, std::vector<std::string> aux_names)
      : s_(s), reach_band_(reach_band) {
    m_.aux_at_max.reserve(aux_names.size());
    m_.aux_names = std::move(aux_names);
    // The error over the window, for its spectrum; means over blocks of steps keep at most 2^16
    // values (a 2^16-point FFT: resolution 1/window, Nyquist ≥ 2.5 kHz for 10 s at h = 1e-4).
    const double window_steps = (s.t_end_s - s.t_eval_start_s) / s.step_s + 1.0;
    block_ = static_cast<std::int64_t>(std::ceil(window_steps / static_cast<double>(1 << 16)));
    errors_.reserve(static_cast<std::size_t>(window_steps / static_cast<double>(block_)) + 2);
    if (s.profile_window_s > 0.0) {
      // Every window's record, with room for its aux values, made here: opening a window in the
      // loop then moves a ready vector in and allocates nothing.
      const auto windows = static_cast<std::size_t>((s.t_end_s - s.t_eval_start_s) / s.profile_window_s) + 2;
      m_.profile.reserve(windows);
      window_aux_.resize(windows);
      for (auto& v : window_aux_) v.reserve(m_.aux_names.size());
    }
  }

  /// Returns true when the plant's aux signals at this sample are wanted (a new maximum of the
  /// run, of a profile window or of an exceedance interval); the caller then calls store_aux().
  bool add(double t, double r, double y, double cmd, double plant_in, bool lost, bool saturated) {
    const double e = y - r;
    const double ae = std::fabs(e);
    if (ae > reach_band_) ever_outside_ = true, settled_ = false;
    else if (!settled_) settled_ = true, settle_t_ = t;
    last_t_ = t;
    if (t < s_.t_eval_start_s - 1e-12 * std::max(1.0, std::fabs(t))) return false;
    if (n_ == 0) first_t_ = t;
    ++n_;
    bool want = false;
    if (n_ == 1 || ae > m_.max_abs_error) {
      m_.max_abs_error = ae, m_.t_max_abs_error_s = t;
      want = pending_max_ = true;
    }
    sum_e2_ += e * e;
    block_sum_ += e;
    if (++block_n_ == block_) errors_.push_back(block_sum_ / static_cast<double>(block_)), block_sum_ = 0.0, block_n_ = 0;
    const double d = y - mean_;  // Welford
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (y - mean_);
    m_.min_force = n_ == 1 ? y : std::min(m_.min_force, y);
    m_.max_force = n_ == 1 ? y : std::max(m_.max_force, y);
    if (lost) {
      ++lost_;
      if (!was_lost_) m_.contact_loss_events += 1;
    }
    was_lost_ = lost;
    if (saturated) ++saturated_;
    sum_cmd2_ += cmd * cmd;
    m_.command_peak = std::max(m_.command_peak, std::fabs(cmd));
    if (n_ > 1) tv_ += std::fabs(cmd - last_cmd_);
    last_cmd_ = cmd;
    sum_in2_ += plant_in * plant_in;
    m_.effort_peak = std::max(m_.effort_peak, std::fabs(plant_in));
    if (s_.exceed_band > 0.0) {
      if (ae > s_.exceed_band) {
        ++exceed_;
        if (!in_exceed_) {
          in_exceed_ = true;
          m_.exceedances.push_back({t, t, t, ae, {}});
          want = pending_exceed_ = true;
        } else if (ae > m_.exceedances.back().peak_abs_error) {
          m_.exceedances.back().peak_abs_error = ae;
          m_.exceedances.back().t_peak_s = t;
          want = pending_exceed_ = true;
        }
        m_.exceedances.back().t_end_s = t;
      } else {
        in_exceed_ = false;
      }
    }
    if (s_.profile_window_s > 0.0) {
      // The window index floor((t − t_eval_start)/w + 1e-9) changes only at a window boundary:
      // it is evaluated at the first sample at or after window_check_t_, a time safely before
      // the next boundary (1e-6 w ahead), and holds in between. Same windows, no division and
      // no floor per step.
      bool opened = false;
      if (!(t < window_check_t_)) [[unlikely]] {
        opened = check_window(t, ae);
        want |= opened;
      }
      if (!opened && ae > m_.profile.back().max_abs_error) {
        m_.profile.back().max_abs_error = ae, m_.profile.back().t_peak_s = t;
        want = pending_window_ = true;
      }
      window_e2_ += e * e;
      ++window_n_;
    }
    return want;
  }

  /// At a window boundary: the window index, and a new window if it changed (then true).
  [[gnu::noinline]] bool check_window(double t, double ae) {
    const double w = s_.profile_window_s;
    const double raw = std::floor((t - s_.t_eval_start_s) / w + 1e-9);
    window_check_t_ = s_.t_eval_start_s + (raw + 1.0 - 1e-6) * w;
    double idx = raw;
    // The last sample (t = t_end) belongs to the last full window, not to a window of its own.
    if (idx > 0 && s_.t_eval_start_s + idx * w >= s_.t_end_s - 1e-9 * w) idx -= 1;
    const double start = s_.t_eval_start_s + w * idx;
    if (!m_.profile.empty() && !(start > m_.profile.back().t_start_s + 0.5 * w)) return false;
    close_window();
    m_.profile.push_back({start, start + w, t, ae, 0.0, {}});
    if (m_.profile.size() <= window_aux_.size()) m_.profile.back().aux_at_peak = std::move(window_aux_[m_.profile.size() - 1]);
    m_.profile.back().t_end_s = std::min(start + w, s_.t_end_s);
    pending_window_ = true;
    return true;
  }

  /// Copies the aux values into the pending targets (no allocation once their sizes are set).
  void store_aux(const std::vector<double>& values) {
    if (pending_max_) m_.aux_at_max.assign(values.begin(), values.end());
    if (pending_exceed_) m_.exceedances.back().aux_at_peak.assign(values.begin(), values.end());
    if (pending_window_) m_.profile.back().aux_at_peak.assign(values.begin(), values.end());
    pending_max_ = pending_exceed_ = pending_window_ = false;
  }

  Metrics finish() {
    close_window();
    const double n = static_cast<double>(n_);
    m_.eval_samples = n;
    if (n_ == 0) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (const auto& info : metric_infos())
        if (std::string_view(info.name) != "eval_samples") m_.*info.member = nan;
      m_.eval_samples = 0;
      return m_;
    }
    m_.rms_error = std::sqrt(sum_e2_ / n);
    m_.mean_force = mean_;
    m_.std_force = std::sqrt(m2_ / n);
    m_.stat_min_force = mean_ - 3.0 * m_.std_force;
    m_.stat_max_force = mean_ + 3.0 * m_.std_force;
    m_.contact_loss_fraction = static_cast<double>(lost_) / n;
    m_.saturation_fraction = static_cast<double>(saturated_) / n;
    m_.exceed_fraction = static_cast<double>(exceed_) / n;
    m_.command_rms = std::sqrt(sum_cmd2_ / n);
    m_.effort_rms = std::sqrt(sum_in2_ / n);
    m_.eval_duration_s = last_t_ - first_t_;
    m_.command_tv_per_s = m_.eval_duration_s > 0 ? tv_ / m_.eval_duration_s : 0.0;
    m_.chatter_frequency_hz = dominant_frequency_hz(errors_, s_.step_s * static_cast<double>(block_), s_.chatter_min_hz);
    // Reaching time: the error must be inside the band from then to the end of the run.
    if (!settled_) m_.reaching_time_s = std::numeric_limits<double>::quiet_NaN();
    else m_.reaching_time_s = (ever_outside_ ? settle_t_ : s_.t0_s) - s_.t0_s;
    return std::move(m_);  // called once, at the end: the records are handed over, not copied
  }

 private:
  void close_window() {
    if (!m_.profile.empty() && window_n_ > 0) m_.profile.back().rms_error = std::sqrt(window_e2_ / window_n_);
    window_e2_ = 0.0, window_n_ = 0;
  }

  const RunSettings& s_;
  double reach_band_;
  double window_e2_ = 0.0;
  std::vector<double> errors_;
  std::vector<std::vector<double>> window_aux_;  ///< the profile windows' aux storage, sized up front
  std::int64_t block_ = 1, block_n_ = 0;
  double block_sum_ = 0.0;
  std::int64_t window_n_ = 0;
  double window_check_t_ = -std::numeric_limits<double>::infinity();  ///< re-evaluate the window index from here
  bool pending_max_ = false, pending_exceed_ = false, pending_window_ = false;
  Metrics m_;
  std::int64_t n_ = 0, lost_ = 0, saturated_ = 0, exceed_ = 0;
  double sum_e2_ = 0, mean_ = 0, m2_ = 0, sum_cmd2_ = 0, sum_in2_ = 0, tv_ = 0, last_cmd_ = 0;
  double first_t_ = 0, last_t_ = 0, settle_t_ = 0;
  bool was_lost_ = false, in_exceed_ = false, ever_outside_ = false, settled_ = false;
};

}  // namespace

struct Simulator::Impl {
  ClosedLoop loop;
  RunSettings s;
  StepperKind stepper = StepperKind::Rk4;
  int n_total = 0, off_a = 0, off_c = 0;
  std::vector<int> off_f;  // filter state offsets
  std::vector<int> fout_off;  // filter output offsets in the flat output buffer
  int fout_total = 0;
  std::int64_t steps = 0, ctrl_every = 1, sensor_every = 1, noise_every = 0, decimation = 1;
  double reach_band = 0.0;
  std::vector<std::string> columns, aux_names;

  // Raw views of the loop's blocks and their sizes, set once by the constructor: the per-stage
  // path reads no shared_ptr, no vector of offsets and no virtual size getter.
  const Plant* plant_ = nullptr;
  const Actuator* actuator_ = nullptr;
  const Controller* controller_ = nullptr;
  int np = 0, na = 0, nc = 0, nu = 0;  ///< plant, actuator, controller states; plant inputs
  double sat_lo = 0.0, sat_hi = 0.0;  ///< the saturation's bounds
  // The blocks' kernels (block_kernel.h): registered ones call the blocks' hooks directly.
  BlockKernel plant_kernel_ = nullptr, actuator_kernel_ = nullptr;
  std::vector<BlockKernel> filter_kernels_;

  const Plant& plant() const { return *plant_; }
  const Actuator& actuator() const { return *actuator_; }
  const Controller& controller() const { return *controller_; }

  /// A filter of the chain with its state slice and its input and output signals resolved.
  struct Link {
    const Filter* filter;
    BlockKernel kernel;  ///< the filter's output and derivative in one call (block_kernel.h)
    int x_off, nx;
    ConstSpan in;
    Span out;
  };

  struct Workspace {
    std::vector<double> cmd, ref, y_meas, y_true, fout, act_out, plant_in, memory, row, aux;
    std::vector<Link> links;  ///< into cmd and fout: set by link(), never resized after
    ConstSpan act_in;         ///< the actuator's input (cmd or the last filter's output)
  };

  Workspace make_workspace() const {
    Workspace w;
    w.cmd.assign(controller().num_outputs(), 0.0);
    w.ref.assign(controller().num_inputs(), s.reference);
    w.y_meas.assign(plant().num_outputs(), 0.0);
    w.y_true.assign(plant().num_outputs(), 0.0);
    w.fout.assign(fout_total, 0.0);
    w.act_out.assign(actuator().num_outputs(), 0.0);
    w.plant_in.assign(plant().num_inputs(), 0.0);
    w.memory.assign(controller().memory_size(), 0.0);
    w.row.assign(columns.size(), 0.0);
    w.aux.assign(aux_names.size(), 0.0);
    return w;
  }

  /// Resolves the chain's signals in `w` (whose buffers are not resized afterwards).
  void link(Workspace& w) const {
    w.links.clear();
    for (std::size_t i = 0; i < loop.filters.size(); ++i) {
      const Filter* f = loop.filters[i].get();
      w.links.push_back({f, filter_kernels_[i], off_f[i], f->num_states(), filter_input(w, i),
                         Span(w.fout).subspan(fout_off[i], f->num_outputs())});
    }
    w.act_in = actuator_input(w);
  }

  ConstSpan filter_input(const Workspace& w, std::size_t i) const {
    if (i == 0) return w.cmd;
    return ConstSpan(w.fout).subspan(fout_off[i - 1], loop.filters[i - 1]->num_outputs());
  }
  ConstSpan actuator_input(const Workspace& w) const { return filter_input(w, loop.filters.size()); }

  /// The saturation (saturation.h) of the actuator output into the plant input, one clamp per
  /// channel, without the aliasing checks of a general loop.
  static void saturate(const double* __restrict in, double* __restrict out, int n, double lo, double hi) {
    if (n == 1) out[0] = std::clamp(in[0], lo, hi);
    else
      for (int i = 0; i < n; ++i) out[i] = std::clamp(in[i], lo, hi);
  }

  /// The forward chain with the held command: filter outputs, actuator output, saturation.
  void forward(double t, const double* x, Workspace& w) const {
    for (const Link& l : w.links) l.kernel(*l.filter, t, x + l.x_off, l.in.data(), l.out.data(), nullptr);
    actuator_kernel_(*actuator_, t, x + off_a, w.act_in.data(), w.act_out.data(), nullptr);
    saturate(w.act_out.data(), w.plant_in.data(), nu, sat_lo, sat_hi);
  }

  /// ẋ of the stacked state with the held command and measurement. One pass along the chain:
  /// each filter's output and derivative from the same input (the output of the block before
  /// it), the actuator's likewise, the saturation, then the plant: one kernel call per block
  /// (block_kernel.h), so the forward chain is not walked twice.
  [[gnu::always_inline]] void derivatives(double t, const double* x, double* dx, Workspace& w) const {
    for (const Link& l : w.links) l.kernel(*l.filter, t, x + l.x_off, l.in.data(), l.out.data(), dx + l.x_off);
    actuator_kernel_(*actuator_, t, x + off_a, w.act_in.data(), w.act_out.data(), dx + off_a);
    saturate(w.act_out.data(), w.plant_in.data(), nu, sat_lo, sat_hi);
    plant_kernel_(*plant_, t, x, w.plant_in.data(), nullptr, dx);
    if (nc > 0) controller_->derivatives(t, ConstSpan(x + off_c, nc), w.y_meas, w.ref, w.cmd, Span(dx + off_c, nc));
  }

  /// "plant (pantograph) state x2 [index 2]" for a stacked-state index.
  std::string describe_state(int i) const {
    auto name = [](const std::vector<std::string>& names, int j) {
      return j < static_cast<int>(names.size()) ? names[j] : std::to_string(j);
    };
    if (i < off_a) return fmt::format("plant ({}) state {}", plant().type_name(), name(plant().state_names(), i));
    if (i < (loop.filters.empty() ? off_c : off_f[0]))
      return fmt::format("actuator ({}) state {}", actuator().type_name(),
                         name(actuator().state_names(), i - off_a));
    for (std::size_t f = 0; f < loop.filters.size(); ++f) {
      const int end = off_f[f] + loop.filters[f]->num_states();
      if (i < end)
        return fmt::format("filter {} ({}) state {}", f + 1, loop.filters[f]->type_name(),
                           name(loop.filters[f]->state_names(), i - off_f[f]));
    }
    return fmt::format("controller ({}) state {}", controller().type_name(),
                       name(controller().state_names(), i - off_c));
  }

  void fill_row(double t, const double* x, Workspace& w) const {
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
    if (s.record_states) put(ConstSpan(x, n_total));
    if (!aux_names.empty()) {
      plant().aux(t, ConstSpan(x, np), w.plant_in, w.aux);
      put(w.aux);
    }
  }

  /// One step of the stacked state in place, [t, t + h]: the run's odeint stepper, type-erased
  /// so that the loop below is compiled once and not once per stepper and state type.
  struct StepRef {
    void (*prepare_fn)(void*, double);
    bool (*step_fn)(void*, double, double);
    void* ctx;
    /// ẋ(t, x) for the next step, which also evaluates the chain (filter outputs, actuator
    /// output, plant input) at (t, x) with the held command: the step's first stage, done
    /// before the metrics and the recording, which read the chain, so it is not evaluated twice.
    void prepare(double t) const { prepare_fn(ctx, t); }
    /// Steps from t with the ẋ of prepare(t), then returns true when a state is NaN or beyond
    /// the divergence limit.
    bool operator()(double t, double h) const { return step_fn(ctx, t, h); }
  };

  /// The run with odeint's StepperT on the state type State (std::array<double, n_total> or
  /// std::vector<double>), both local to this call.
  template <template <class> class StepperT, class State>
  RunResult run_with(SignalSink* sink, const std::atomic<bool>* cancel) const {
    Workspace w = make_workspace();
    link(w);
    State xs{};
    if constexpr (requires { xs.resize(0); }) xs.assign(n_total, 0.0);
    struct Rhs {
      const Impl* impl;
      Workspace* w;
      [[gnu::always_inline]] void operator()(const State& x, State& dx, double t) const {
        impl->derivatives(t, x.data(), dx.data(), *w);
      }
    } rhs{this, &w};
    StepperT<State> st;
    State dxdt{};
    if constexpr (requires { dxdt.resize(0); }) dxdt.assign(n_total, 0.0);
    struct Ctx {
      StepperT<State>* stepper;
      Rhs* rhs;
      State* x;
      State* dxdt;
      double limit;
    } ctx{&st, &rhs, &xs, &dxdt, std::min(s.divergence_limit, std::numeric_limits<double>::max())};
    const StepRef step{[](void* c, double t) {
                         Ctx& k = *static_cast<Ctx*>(c);
                         (*k.rhs)(*k.x, *k.dxdt, t);
                       },
                       [](void* c, double t, double h) {
                         Ctx& k = *static_cast<Ctx*>(c);
                         // odeint's step from a given ẋ(t, x): the same stages as do_step(sys, x,
                         // t, h), which computes that ẋ itself first.
                         k.stepper->do_step(std::ref(*k.rhs), *k.x, *k.dxdt, t, h);
                         // NaN fails the comparison, ±inf exceeds the (finite) limit. A
                         // floating-point sum of magnitudes is at least the largest one (and NaN
                         // or inf if a state is): when it is within the limit, every state is,
                         // and the states are compared one by one only otherwise.
                         double sum = 0.0;
                         for (const double v : *k.x) sum += std::fabs(v);
                         if (sum <= k.limit) return false;
                         bool bad = false;
                         for (const double v : *k.x) bad |= !(std::fabs(v) <= k.limit);
                         return bad;
                       },
                       &ctx};
    return integrate(xs.data(), w, step, sink, cancel);
  }

  /// run_with for the stepper StepperT and the state type that fits n_total.
  template <template <class> class StepperT, std::size_t... I>
  RunResult run_sized(std::index_sequence<I...>, SignalSink* sink, const std::atomic<bool>* cancel) const {
    using Fn = RunResult (Impl::*)(SignalSink*, const std::atomic<bool>*) const;
    static constexpr Fn fixed[] = {&Impl::run_with<StepperT, std::array<double, I + 1>>...};
    if (n_total >= 1 && static_cast<std::size_t>(n_total) <= sizeof...(I)) return (this->*fixed[n_total - 1])(sink, cancel);
    return run_with<StepperT, std::vector<double>>(sink, cancel);
  }

  RunResult run(SignalSink* sink, const std::atomic<bool>* cancel) const {
    using Sizes = std::make_index_sequence<kMaxFixedStates>;
    switch (stepper) {
      case StepperKind::Euler: return run_sized<Euler>(Sizes{}, sink, cancel);
      case StepperKind::Midpoint: return run_sized<Midpoint>(Sizes{}, sink, cancel);
      case StepperKind::Rk4:
      default: return run_sized<Rk4>(Sizes{}, sink, cancel);
    }
  }

  /// The loop. `x` is the stacked state (n_total values), stepped in place by `step`.
  RunResult integrate(double* x, Workspace& w, StepRef step, SignalSink* sink, const std::atomic<bool>* cancel) const {
    plant().initial_state(Span(x, np));
    actuator().initial_state(Span(x + off_a, na));
    for (std::size_t i = 0; i < loop.filters.size(); ++i)
      loop.filters[i]->initial_state(Span(x + off_f[i], loop.filters[i]->num_states()));

    const std::vector<std::string> plant_aux = plant().aux_names();
    std::vector<double> aux_values(plant_aux.size());
    MetricsAccumulator acc(s, reach_band, plant_aux);
    RunResult res;
    if (sink) sink->begin(columns);
    const double h = s.step_s;
    const bool feedthrough = plant().direct_feedthrough();
    // Countdowns to the next sensor and controller samples, and the noise sample number
    // (k / noise_every, or k / sensor_every), kept without a division per step.
    std::int64_t to_sensor = 0, to_ctrl = 0, to_noise = noise_every, noise_j = 0, sensor_j = 0;
    for (std::int64_t k = 0;; ++k) {
      const double t = s.t0_s + static_cast<double>(k) * h;
      const bool sample_sensor = to_sensor-- == 0, sample_ctrl = to_ctrl-- == 0;
      if (sample_sensor) to_sensor = sensor_every - 1;
      if (sample_ctrl) to_ctrl = ctrl_every - 1;
      if (noise_every > 0 && k > 0 && --to_noise == 0) to_noise = noise_every, ++noise_j;
      // Without feedthrough y(t_k) does not read the plant input, and step.prepare() below
      // evaluates the chain with the command of this step: once per step.
      if (feedthrough) forward(t, x, w);
      plant_kernel_(*plant_, t, x, w.plant_in.data(), w.y_true.data(), nullptr);
      if (sample_sensor) {
        loop.sensor.measure(static_cast<std::uint64_t>(noise_every > 0 ? noise_j : sensor_j), w.y_true, w.y_meas);
        ++sensor_j;
      }
      if (sample_ctrl) {
        const ControllerSample cs{t, h * static_cast<double>(ctrl_every), w.y_meas, w.ref};
        if (k == 0) controller_->reset(cs, w.memory, Span(x + off_c, nc));
        controller_->sample(cs, w.memory, ConstSpan(x + off_c, nc), w.cmd);
      }
      step.prepare(t);
      const bool lost = plant_->contact_lost(t, ConstSpan(x, np));
      if (acc.add(t, w.ref[0], w.y_true[0], w.cmd[0], w.plant_in[0], lost, loop.saturation.active(w.act_out[0]))) {
        plant().aux(t, ConstSpan(x, np), w.plant_in, aux_values);
        acc.store_aux(aux_values);
      }
      if (sink && (k % decimation == 0 || k == steps)) {
        fill_row(t, x, w);
        sink->row(w.row);
      }
      res.t_stop_s = t;
      res.steps = k;
      if (k == steps) break;
      if (cancel && (k & 1023) == 0 && cancel->load(std::memory_order_relaxed)) {
        res.ok = false;
        res.interrupted = true;
        res.reason = fmt::format("interrupted at t = {} s", t);
        break;
      }
      const bool bad = step(t, h);
      for (int i = 0; bad && i < n_total; ++i) {
        if (!std::isfinite(x[i]) || std::fabs(x[i]) > s.divergence_limit) {
          res.ok = false;
          res.reason = fmt::format("{} became {} in the step from t = {} s to t = {} s (state index {})",
                                   describe_state(i), std::isfinite(x[i]) ? fmt::format("{} (beyond divergence_limit = {})", x[i], s.divergence_limit)
                                                                        : fmt::format("{}", x[i]),
                                   t, t + h, i);
          res.t_stop_s = t + h;
          res.steps = k + 1;
          break;
        }
      }
      if (!res.ok) break;
    }
    if (sink) {
      if (res.interrupted) sink->abort();
      else sink->end();
    }
    res.metrics = acc.finish();
    return res;
  }
};

Simulator::Simulator(ClosedLoop loop, RunSettings settings) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  RunSettings::schema().validate(settings);
  if (!loop.plant) throw ConfigError("closed loop: a plant is required");
  if (!loop.actuator) throw ConfigError("closed loop: an actuator is required (use \"ideal_gain\" for none)");
  if (!loop.controller) throw ConfigError("closed loop: a controller is required");
  for (std::size_t i = 0; i < loop.filters.size(); ++i)
    if (!loop.filters[i]) throw ConfigError(fmt::format("closed loop: filter {} is empty", i + 1));
  // Sizes along the loop.
  int width = loop.controller->num_outputs();
  std::string from = fmt::format("the controller ({})", loop.controller->type_name());
  auto expect = [&](int inputs, const std::string& who) {
    if (inputs != width)
      throw ConfigError(fmt::format("closed loop: {} has {} input(s) but {} gives {} output(s)", who, inputs, from, width));
  };
  for (std::size_t i = 0; i < loop.filters.size(); ++i) {
    const std::string who = fmt::format("filter {} ({})", i + 1, loop.filters[i]->type_name());
    expect(loop.filters[i]->num_inputs(), who);
    width = loop.filters[i]->num_outputs();
    from = who;
  }
  expect(loop.actuator->num_inputs(), fmt::format("the actuator ({})", loop.actuator->type_name()));
  width = loop.actuator->num_outputs();
  from = fmt::format("the actuator ({})", loop.actuator->type_name());
  expect(loop.plant->num_inputs(), fmt::format("the plant ({})", loop.plant->type_name()));
  width = loop.plant->num_outputs();
  from = fmt::format("the plant ({})", loop.plant->type_name());
  expect(loop.controller->num_inputs(), fmt::format("the controller ({})", loop.controller->type_name()));

  // Time grid.
  const auto& s = settings;
  if (!(s.t_end_s > s.t0_s))
    throw ParamError("run", "t_end_s", fmt::format("{}", s.t_end_s), fmt::format("must be > t0_s = {} s", s.t0_s));
  m.steps = multiple_of_step(s.t_end_s - s.t0_s, s.step_s, "run", "t_end_s - t0_s");
  if (!(s.t_eval_start_s >= s.t0_s && s.t_eval_start_s < s.t_end_s))
    throw ParamError("run", "t_eval_start_s", fmt::format("{}", s.t_eval_start_s),
                     fmt::format("must be in [t0_s, t_end_s) = [{}, {}) s", s.t0_s, s.t_end_s));
  ControllerSlotParams::schema().validate(loop.controller_slot);
  m.ctrl_every = loop.controller_slot.sample_period_s > 0.0
                     ? multiple_of_step(loop.controller_slot.sample_period_s, s.step_s, "controller", "sample_period_s")
                     : 1;
  m.sensor_every = loop.sensor.sample_period_s() > 0.0
                       ? multiple_of_step(loop.sensor.sample_period_s(), s.step_s, "sensor", "sample_period_s")
                       : 1;
  m.noise_every = loop.sensor.noise_period_s() > 0.0
                      ? multiple_of_step(loop.sensor.noise_period_s(), s.step_s, "sensor", "noise_period_s")
                      : 0;

  m.decimation = s.record_period_s > 0.0 ? multiple_of_step(s.record_period_s, s.step_s, "run", "record_period_s") : s.decimation;
  m.reach_band = s.reach_band > 0.0 ? s.reach_band : (s.reference != 0.0 ? 0.02 * std::fabs(s.reference) : 1e-3);
  m.stepper = stepper_kind(s.stepper);

  // State layout [plant | actuator | filters | controller].
  int off = loop.plant->num_states();
  m.off_a = off;
  off += loop.actuator->num_states();
  for (const auto& f : loop.filters) {
    m.off_f.push_back(off);
    off += f->num_states();
    m.fout_off.push_back(m.fout_total);
    m.fout_total += f->num_outputs();
  }
  m.off_c = off;
  off += loop.controller->num_states();
  m.n_total = off;

  // Recorded columns.
  auto add = [&](const std::vector<std::string>& names) { m.columns.insert(m.columns.end(), names.begin(), names.end()); };
  m.columns.push_back("t");
  add(channel_names("reference", loop.controller->num_inputs()));
  add(channel_names("y_measured", loop.plant->num_outputs()));
  add(channel_names("y", loop.plant->num_outputs()));
  add(channel_names("command", loop.controller->num_outputs()));
  for (std::size_t i = 0; i < loop.filters.size(); ++i)
    add(channel_names(fmt::format("filter{}", i + 1), loop.filters[i]->num_outputs()));
  add(channel_names("actuator", loop.actuator->num_outputs()));
  add(channel_names("plant_input", loop.plant->num_inputs()));
  if (s.record_states) {
    auto prefixed = [&](const std::string& p, const std::vector<std::string>& names) {
      for (const auto& n : names) m.columns.push_back(p + "." + n);
    };
    prefixed("plant", loop.plant->state_names());
    prefixed("actuator", loop.actuator->state_names());
    for (std::size_t i = 0; i < loop.filters.size(); ++i)
      prefixed(fmt::format("filter{}", i + 1), loop.filters[i]->state_names());
    prefixed("controller", loop.controller->state_names());
  }
  if (s.record_aux) m.aux_names = loop.plant->aux_names();
  add(m.aux_names);

  m.loop = std::move(loop);
  m.s = settings;
  m.plant_ = m.loop.plant.get(), m.actuator_ = m.loop.actuator.get(), m.controller_ = m.loop.controller.get();
  m.np = m.plant_->num_states(), m.na = m.actuator_->num_states(), m.nc = m.controller_->num_states();
  m.nu = m.plant_->num_inputs();
  m.plant_kernel_ = find_block_kernel(*m.plant_), m.actuator_kernel_ = find_block_kernel(*m.actuator_);
  for (const auto& f : m.loop.filters) m.filter_kernels_.push_back(find_block_kernel(*f));
  m.sat_lo = m.loop.saturation.lower(), m.sat_hi = m.loop.saturation.upper();
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;

const ClosedLoop& Simulator::loop() const { return impl_->loop; }
const RunSettings& Simulator::settings() const { return impl_->s; }
int Simulator::num_states() const { return impl_->n_total; }
std::int64_t Simulator::num_steps() const { return impl_->steps; }
double Simulator::reach_band() const { return impl_->reach_band; }
std::vector<std::string> Simulator::signal_names() const { return impl_->columns; }

RunResult Simulator::run(SignalSink* sink, const std::atomic<bool>* cancel) const { return impl_->run(sink, cancel); }

}  // namespace vsclab
