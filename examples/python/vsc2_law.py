"""The generalized sub-optimal 2-VSC of eq. (16), written in Python: the worked example of
docs/python.md ("Controllers in Python"). tests/python/test_controllers.py checks that it
reproduces the built-in `vsc2` (controllers/src/suboptimal_2vsc.cpp) on the paper's Test 2, and
examples/python/controller_cost.py measures its cost per step against it.

    import vsclab
    from vsc2_law import Vsc2
    vsclab.register_controller("py_vsc2", Vsc2)
    # then controller = { type = "py_vsc2", V = 3000.0, beta = 0.9 } in a study
"""

import vsclab


def sgn(v):
    """vsclab's sgn (core/include/vsclab/core/sign.h): 1, -1, and 0 at 0 and for NaN."""
    return 1.0 if v > 0.0 else -1.0 if v < 0.0 else 0.0


class Vsc2(vsclab.Controller):
    """the sub-optimal 2-VSC v = -V sgn(e - beta e_M) of eq. (16), in Python"""
    schema = {"V": vsclab.Param(3000.0, unit="command unit", doc="control magnitude V of eq. (16)",
                                min=0.0, min_open=True),
              "beta": vsclab.Param(0.9, doc="anticipation factor beta of eq. (16)",
                                   min=0.5, max=1.0, min_open=True, max_open=True)}

    def __init__(self, V, beta):
        # acts on sigma (the error, without a surface); memory: e_{k-1}, e_M, the last sign of
        # e_k - e_{k-1}
        super().__init__(num_inputs=1, num_outputs=1, memory_size=3, input="sigma",
                         memory_names=["e_prev", "e_M", "last_sign"])
        self.V, self.beta = V, beta

    def reset(self, first, m, x):
        m[0] = m[1] = first.sigma[0]  # e_M starts at e(0)
        m[2] = 0.0                    # no difference seen yet

    def sample(self, s, m, x, u):
        e = s.sigma[0]
        d = sgn(e - m[0])
        if d != 0.0:
            if m[2] != 0.0 and d != m[2]:  # e_{k-1} was an extremum
                m[1] = m[0]
            m[2] = d
        m[0] = e
        u[0] = -self.V * sgn(e - self.beta * m[1])  # eq. (16)
