"""A third-party-style plant for the FMI tests: a first-order lag longitudinal car,
``da/dt = (a_cmd - a) / tau``, integrated exactly over each step, never reversing.
Not our plant: it shares no code with fuzzyacc."""

import math

from pythonfmu import Fmi2Causality, Fmi2Initial, Fmi2Slave, Fmi2Variability, Real


class LagCar(Fmi2Slave):
    description = "first-order lag longitudinal car"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.a_cmd, self.tau, self.v0 = 0.0, 0.4, 0.0
        self.v, self.a, self.x = 0.0, 0.0, 0.0
        self.register_variable(Real("a_cmd", causality=Fmi2Causality.input))
        for name in ("tau", "v0"):
            self.register_variable(
                Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
            )
        for name in ("v", "a", "x"):
            self.register_variable(
                Real(name, causality=Fmi2Causality.output, initial=Fmi2Initial.exact)
            )

    def exit_initialization_mode(self):
        self.v = self.v0

    def do_step(self, current_time, step_size):
        decay = math.exp(-step_size / self.tau)
        da = self.a - self.a_cmd
        dv = self.a_cmd * step_size + da * self.tau * (1 - decay)
        self.x += (
            self.v * step_size
            + 0.5 * self.a_cmd * step_size**2
            + da * self.tau * (step_size - self.tau * (1 - decay))
        )
        self.v += dv
        self.a = self.a_cmd + da * decay
        if self.v < 0:  # stopped: it does not roll back
            self.v, self.a = 0.0, 0.0
        return True
