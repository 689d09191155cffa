"""The third-party FMUs of issue 16 (tests/fmus/build_third_party.py) run in FMPy and compute
what their models say: measured = gain * (angle + offset), held at limit; samples counts the
steps. The same FMUs run in pamsim later (issue 16, item 3); these are the reference runs."""

import fmpy
import numpy as np
import pytest

STEPS = 10
STEP = 0.01


def run(path, **start_values):
    return fmpy.simulate_fmu(
        path,
        stop_time=STEPS * STEP,
        step_size=STEP,
        output_interval=STEP,
        start_values=start_values,
    )


@pytest.mark.parametrize("name", ["AngleSensor", "AngleSensor3"])
def test_the_angle_sensors_compute_their_model(third_party_fmus, name):
    result = run(third_party_fmus[name], angle=1.0, gain=3.0, increment=2)
    assert result["measured"][-1] == pytest.approx(3.0 * (1.0 + 0.1), rel=1e-12)
    assert result["samples"][-1] == 2 * STEPS
    assert not result["saturated"][-1]
    held = run(third_party_fmus[name], angle=10.0)
    assert held["measured"][-1] == pytest.approx(5.0, rel=1e-12)
    assert held["saturated"][-1]


def test_the_pythonfmu3_sensor_counts_in_64_bit_types(third_party_fmus):
    result = run(third_party_fmus["AngleSensor3"], big_step=2**40, mode=2, angle=1.0)
    assert result["big"][-1] == STEPS * 2**40
    assert result["ticks"][-1] == STEPS
    assert result["mode_out"][-1] == 2
    assert result["measured"][-1] == pytest.approx(-2.0 * 1.1, rel=1e-12)


def test_the_container_runs_the_controller_as_the_controller_runs(third_party_fmus, controller_fmu):
    inside = run(third_party_fmus["ControllerContainer"])
    alone = run(controller_fmu)
    names = [n for n in inside.dtype.names if n != "time"]
    assert names, "the container has outputs"
    for name in names:
        np.testing.assert_allclose(inside[name], alone[name], rtol=1e-12, err_msg=name)
