"""An angle sensor as a third-party exporter would make it: FMI 2.0 Co-Simulation, built with
PythonFMU 0.7 (`tests/fmus/build_third_party.py`). Every variable type PythonFMU 0.7 offers
(Real, Integer, Boolean, String) as input, output, tunable and fixed parameter.

Each step: measured = gain * (angle + offset) (sign flipped when `invert`), held at `limit`;
`samples` counts the steps (by `increment`), `saturated` says whether the limit holds it, and
`status` is `label` followed by ":ok" or ":sat". `enabled` false freezes the outputs.
"""

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real, String


class AngleSensor(Fmi2Slave):
    author = "PAM arm toolkit tests"
    description = "Angle sensor (PythonFMU 0.7 fixture)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # Inputs.
        self.angle = 0.0
        self.step_input = 1
        self.enabled = True
        self.tag = "run"
        # Parameters: tunable and fixed of each type.
        self.gain = 2.0
        self.offset = 0.1
        self.increment = 1
        self.start_count = 0
        self.invert = False
        self.clip = True
        self.label = "sensor"
        self.unit_name = "rad"
        self.limit = 5.0
        # Outputs.
        self.measured = 0.0
        self.samples = 0
        self.saturated = False
        self.status = "sensor:ok"

        inp, out, par = Fmi2Causality.input, Fmi2Causality.output, Fmi2Causality.parameter
        tunable, fixed = Fmi2Variability.tunable, Fmi2Variability.fixed
        # FMI 2.0's default variability is continuous, which only a Real may be: PythonFMU
        # writes what it is given, so the other inputs and outputs say discrete.
        discrete = Fmi2Variability.discrete
        self.register_variable(Real("angle", causality=inp))
        self.register_variable(Integer("step_input", causality=inp, variability=discrete))
        self.register_variable(Boolean("enabled", causality=inp, variability=discrete))
        self.register_variable(String("tag", causality=inp, variability=discrete))
        self.register_variable(Real("gain", causality=par, variability=tunable))
        self.register_variable(Real("offset", causality=par, variability=fixed))
        self.register_variable(Real("limit", causality=par, variability=fixed))
        self.register_variable(Integer("increment", causality=par, variability=tunable))
        self.register_variable(Integer("start_count", causality=par, variability=fixed))
        self.register_variable(Boolean("invert", causality=par, variability=tunable))
        self.register_variable(Boolean("clip", causality=par, variability=fixed))
        self.register_variable(String("label", causality=par, variability=tunable))
        self.register_variable(String("unit_name", causality=par, variability=fixed))
        self.register_variable(Real("measured", causality=out))
        self.register_variable(Integer("samples", causality=out, variability=discrete))
        self.register_variable(Boolean("saturated", causality=out, variability=discrete))
        self.register_variable(String("status", causality=out, variability=discrete))

    def exit_initialization_mode(self):
        self.samples = self.start_count

    def do_step(self, current_time, step_size):
        if not self.enabled:
            return True
        value = self.gain * (self.angle + self.offset)
        if self.invert:
            value = -value
        self.saturated = self.clip and abs(value) > self.limit
        if self.saturated:
            value = self.limit if value > 0 else -self.limit
        self.measured = value
        self.samples += self.increment * self.step_input
        self.status = f"{self.label}:{'sat' if self.saturated else 'ok'}"
        return True
