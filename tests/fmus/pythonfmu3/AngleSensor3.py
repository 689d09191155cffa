"""The angle sensor of `tests/fmus/pythonfmu/AngleSensor.py` as an FMI 3.0 Co-Simulation FMU,
built with pythonfmu3 0.3.4 (`tests/fmus/build_third_party.py`): every variable type pythonfmu3
offers (Float64, Int32, Int64, UInt64, Boolean, String, Enumeration) as input, output, tunable
and fixed parameter.

Each step: measured = gain * (angle + offset) (sign flipped in mode "inverted"), held at
`limit`; `samples` counts the steps (by `increment`), `ticks` the steps as UInt64, `big` adds
`step_input` as Int64, `saturated` says whether the limit holds it, `status` is `label` followed
by ":ok" or ":sat", and `mode_out` echoes the mode.
"""

from enum import Enum

from pythonfmu3 import (
    Boolean,
    CoSimulation,
    Enumeration,
    EnumerationType,
    Fmi3Causality,
    Fmi3Slave,
    Fmi3Variability,
    Float64,
    Int32,
    Int64,
    String,
    UInt64,
)


class Mode(Enum):
    normal = 1
    inverted = 2


def enumeration(name, **kwargs):
    """An Enumeration variable. pythonfmu3 0.3.4's `Enumeration` lacks what its own Int64 access
    reads: `dimensions` (fmi3GetInt64, an AttributeError while it builds the FMU) and `size`
    (fmi3SetInt64, fmi3Fatal in a run). A scalar's are given here."""
    variable = Enumeration(name, **kwargs)
    variable.dimensions = []
    variable.size = lambda _variables: 1
    return variable


class AngleSensor3(Fmi3Slave, CoSimulation):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.author = "PAM arm toolkit tests"
        self.description = "Angle sensor (pythonfmu3 fixture)"
        self.time = 0.0
        # Inputs.
        self.angle = 0.0
        self.step_input = 1
        self.enabled = True
        self.tag = "run"
        self.mode = 1
        # Parameters: tunable and fixed of each type.
        self.gain = 2.0
        self.offset = 0.1
        self.limit = 5.0
        self.increment = 1
        self.start_count = 0
        self.big_step = 1000
        self.clip = True
        self.hold = False
        self.label = "sensor"
        self.unit_name = "rad"
        self.tick_step = 1
        # Outputs.
        self.measured = 0.0
        self.samples = 0
        self.big = 0
        self.ticks = 0
        self.saturated = False
        self.status = "sensor:ok"
        self.mode_out = 1

        inp, out, par = Fmi3Causality.input, Fmi3Causality.output, Fmi3Causality.parameter
        tunable, fixed = Fmi3Variability.tunable, Fmi3Variability.fixed
        modes = EnumerationType("Mode", values=Mode)
        self.register_variable(
            Float64("time", causality=Fmi3Causality.independent, variability=Fmi3Variability.continuous)
        )
        self.register_variable(Float64("angle", causality=inp, start=0.0))
        self.register_variable(Int32("step_input", causality=inp, start=1))
        self.register_variable(Boolean("enabled", causality=inp, start=True))
        self.register_variable(String("tag", causality=inp, start="run"))
        self.register_variable(enumeration("mode", causality=inp, start=1), var_type=modes)
        self.register_variable(Float64("gain", causality=par, variability=tunable, start=2.0))
        self.register_variable(Float64("offset", causality=par, variability=fixed, start=0.1))
        self.register_variable(Float64("limit", causality=par, variability=fixed, start=5.0))
        self.register_variable(Int32("increment", causality=par, variability=tunable, start=1))
        self.register_variable(Int32("start_count", causality=par, variability=fixed, start=0))
        self.register_variable(Int64("big_step", causality=par, variability=tunable, start=1000))
        self.register_variable(UInt64("tick_step", causality=par, variability=fixed, start=1))
        self.register_variable(Boolean("hold", causality=par, variability=tunable, start=False))
        self.register_variable(Boolean("clip", causality=par, variability=fixed, start=True))
        self.register_variable(String("label", causality=par, variability=tunable, start="sensor"))
        self.register_variable(String("unit_name", causality=par, variability=fixed, start="rad"))
        self.register_variable(Float64("measured", causality=out))
        self.register_variable(Int32("samples", causality=out))
        self.register_variable(Int64("big", causality=out))
        self.register_variable(UInt64("ticks", causality=out))
        self.register_variable(Boolean("saturated", causality=out))
        self.register_variable(String("status", causality=out))
        self.register_variable(enumeration("mode_out", causality=out), var_type=modes)

    def exit_initialization_mode(self):
        self.samples = self.start_count

    def do_step(self, current_time, step_size):
        self.time = current_time + step_size
        if not self.enabled or self.hold:
            return True
        value = self.gain * (self.angle + self.offset)
        if self.mode == Mode.inverted.value:
            value = -value
        self.saturated = self.clip and abs(value) > self.limit
        if self.saturated:
            value = self.limit if value > 0 else -self.limit
        self.measured = value
        self.samples += self.increment * self.step_input
        self.big += self.big_step * self.step_input
        self.ticks += self.tick_step
        self.status = f"{self.label}:{'sat' if self.saturated else 'ok'}"
        self.mode_out = self.mode
        return True
