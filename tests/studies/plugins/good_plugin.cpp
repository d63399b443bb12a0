// A minimal valid plug-in for the tests: a constant-command controller named "test_constant".
#include "vsclab/controllers/passive.h"
#include "vsclab/core/plugin.h"

namespace {

/// The built-in Passive's law (u = u0) without its lane sample: a plug-in law written only for
/// one case, which the ensemble samples lane by lane (test_plugins.cpp).
class TestConstant final : public vsclab::Controller {
 public:
  explicit TestConstant(const vsclab::PassiveParams& p)
      : Controller("test_constant", 1, 1, 0, 0), u0_(p.u0) {}

 private:
  void do_reset(const vsclab::ControllerSample&, vsclab::Span, vsclab::Span) const override {}
  void do_sample(const vsclab::ControllerSample&, vsclab::Span, vsclab::ConstSpan,
                 vsclab::Span u) const override {
    u[0] = u0_;
  }
  double u0_;
};

void register_test(vsclab::Catalog& c) {
  typename vsclab::Registry<vsclab::Controller>::Entry e;
  e.name = "test_constant";
  e.description = "constant command (test plug-in)";
  e.params = vsclab::PassiveParams::schema().specs();
  e.factory = [](const vsclab::ParamMap& m) -> std::unique_ptr<const vsclab::Controller> {
    return std::make_unique<TestConstant>(vsclab::PassiveParams::schema().from_map(m));
  };
  c.controllers.add(std::move(e));
}
}  // namespace

VSCLAB_PLUGIN(register_test)
