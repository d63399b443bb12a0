// Fuzzes the component factories with random parameter maps: every registered component, each
// parameter given a value of a random kind (real with special values, integer, boolean, string,
// list). The factory must build the component or throw ConfigError; a built component must
// evaluate at its initial state without crashing.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "vsclab/core/error.h"
#include "vsclab/studies/builtin.h"

namespace {

struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  std::uint8_t byte() { return n ? (--n, *p++) : 0; }
  double real() {
    switch (byte() % 8) {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return std::numeric_limits<double>::infinity();
      case 2:
        return -std::numeric_limits<double>::infinity();
      case 3:
        return 0.0;
      case 4:
        return -1.0;
      default: {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = bits << 8 | byte();
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return d;
      }
    }
  }
};

vsclab::ParamValue value(Bytes& b) {
  switch (b.byte() % 5) {
    case 0:
      return b.real();
    case 1:
      return static_cast<std::int64_t>(static_cast<std::int8_t>(b.byte()));
    case 2:
      return static_cast<bool>(b.byte() & 1);
    case 3: {
      std::string s;
      for (int i = b.byte() % 12; i > 0; --i) s += static_cast<char>('a' + b.byte() % 26);
      return s;
    }
    default: {
      std::vector<double> xs;
      for (int i = b.byte() % 8; i > 0; --i) xs.push_back(b.real());
      return xs;
    }
  }
}

template <class R>
void exercise_block(const R& reg, const std::string& name, const vsclab::ParamMap& m) {
  decltype(reg.create(name, m)) c;
  try {
    c = reg.create(name, m);
  } catch (const vsclab::ConfigError&) {
    return;
  }
  std::vector<double> x(c->num_states()), dx(c->num_states()), u(c->num_inputs(), 0.0),
      y(c->num_outputs());
  c->initial_state(x);
  c->derivatives(0.0, x, u, dx);
  c->output(0.0, x, u, y);
}

void exercise_controller(const vsclab::Registry<vsclab::Controller>& reg, const std::string& name,
                         const vsclab::ParamMap& m) {
  std::unique_ptr<const vsclab::Controller> c;
  try {
    c = reg.create(name, m);
  } catch (const vsclab::ConfigError&) {
    return;
  }
  std::vector<double> mem(c->memory_size()), x(c->num_states()), dx(c->num_states()),
      u(c->num_outputs());
  std::vector<double> y(c->num_inputs(), 1.0), r(c->num_inputs(), 0.0);
  const std::vector<double> sigma(c->num_inputs(), 1.0);  // y - r
  const vsclab::ControllerSample s{0.0, 1e-4, y, r, sigma};
  c->reset(s, mem, x);
  c->sample(s, mem, x, u);
  c->derivatives(0.0, x, y, r, u, dx);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vsclab::Catalog& cat = vsclab::builtin_catalog();
  Bytes b{data, size};
  const int kind = b.byte() % 4;
  auto pick = [&](const auto& reg) {
    const auto names = reg.names();
    const std::string& name = names[b.byte() % names.size()];
    const auto& specs = reg.at(name).params;
    vsclab::ParamMap m;
    for (int i = b.byte() % 6; i > 0 && !specs.empty(); --i) {
      // Mostly known keys, sometimes an unknown one.
      const std::string key =
          (b.byte() % 16 == 0) ? std::string("no_such_key") : specs[b.byte() % specs.size()].name;
      m[key] = value(b);
    }
    return std::make_pair(name, m);
  };
  if (kind == 0) {
    const auto [n, m] = pick(cat.plants);
    exercise_block(cat.plants, n, m);
  } else if (kind == 1) {
    const auto [n, m] = pick(cat.actuators);
    exercise_block(cat.actuators, n, m);
  } else if (kind == 2) {
    const auto [n, m] = pick(cat.filters);
    exercise_block(cat.filters, n, m);
  } else {
    const auto [n, m] = pick(cat.controllers);
    exercise_controller(cat.controllers, n, m);
  }
  return 0;
}
