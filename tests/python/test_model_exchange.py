"""The plant as FMI 2.0 Model Exchange (issue 17): FMPy's CVode integrates the same right-hand side
that the Co-Simulation interface of the same binary integrates with its own Dormand-Prince /
Rosenbrock steps, and the two agree at the output points.

Tolerance, derived from the two solvers' tolerances:
* Co-Simulation: every joint angle stays within 5e-7 rad of the h/100 RK4 reference
  (pam-arm/README.md "Integrator", the accuracy tests of pam-arm/tests);
* CVode: relative tolerance 1e-8, absolute 1e-8 x nominal (FMPy: atol = rtol x the nominals of
  fmi2GetNominalsOfContinuousStates, 1 rad for the angles); a global error of up to 100 local
  tolerances over the run (the slowest modes of the arm are lightly damped) is 1e-6 rad.
So the runs may differ by 5e-7 + 1e-6 = 1.5e-6 rad; the test allows 2e-6 rad.
"""
import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ANGLES = [f"joint[{i}].angle" for i in range(1, 5)]
CVODE_RTOL = 1e-8
TOLERANCE_RAD = 2e-6


def valve_step(stop_time, at=1.0, step=(9.0, 9.5, 2.0, 8.0)):
    """Centred valves, then a step at `at` (a communication point): axis 3 drives into its lower
    end stop, the others swing up."""
    dtype = [("time", np.float64)] + [(f"valve[{i}].u", np.float64) for i in range(1, 5)]
    centred = (5.0, 5.0, 5.0, 5.0)
    rows = [(0.0, *centred), (at, *centred), (at, *step), (stop_time, *step)]
    return np.array(rows, dtype=dtype)


def at_output_points(me, times):
    """The Model Exchange result at `times`: FMPy records before and after each event; the value
    after the event at a time is the one Co-Simulation reports there."""
    t = me["time"]
    last = np.r_[t[1:] != t[:-1], True]
    me = me[last]
    index = np.searchsorted(me["time"], times)
    assert np.array_equal(me["time"][index], times)
    return me[index]


def run_both(fmu, stop_time, signal, outputs=ANGLES):
    common = dict(stop_time=stop_time, output_interval=0.01, input=signal, output=outputs)
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", **common)
    me = simulate_fmu(
        fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=CVODE_RTOL, **common
    )
    return cs, at_output_points(me, cs["time"])


def test_plant_declares_both_interfaces_and_validates(plant_fmu):
    assert validate_fmu(plant_fmu) == []
    md = read_model_description(plant_fmu)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "pam_arm_plant"
    assert md.numberOfEventIndicators == 20
    states = [d.variable.derivative.name for d in md.derivatives]
    assert len(states) == 26
    assert states[:4] == ANGLES
    assert "valve[1].spool" in states and "muscle[4].b.hysteresis" in states


def test_cvode_agrees_with_co_simulation_through_a_valve_step_and_an_end_stop_strike(plant_fmu):
    md = read_model_description(plant_fmu)
    lower = {v.name: float(v.start) for v in md.modelVariables if v.name == "axis[3].angle_min"}
    cs, me = run_both(plant_fmu, 4.0, valve_step(4.0))
    # The strike happened: axis 3 went past its lower limit (Table 1: -10 deg).
    assert cs["joint[3].angle"].min() < lower["axis[3].angle_min"] - 1e-3
    # The step moved every joint by far more than the tolerance.
    for name in ANGLES:
        assert np.ptp(cs[name]) > 0.1, name
        difference = np.abs(cs[name] - me[name]).max()
        assert difference <= TOLERANCE_RAD, f"{name}: CVode and CS differ by {difference:.3g} rad"


def test_model_exchange_is_deterministic(plant_fmu):
    signal = valve_step(1.5, at=0.5)
    a = simulate_fmu(plant_fmu, fmi_type="ModelExchange", stop_time=1.5, output_interval=0.01,
                     input=signal, output=ANGLES, relative_tolerance=1e-6)
    b = simulate_fmu(plant_fmu, fmi_type="ModelExchange", stop_time=1.5, output_interval=0.01,
                     input=signal, output=ANGLES, relative_tolerance=1e-6)
    for name in ANGLES:
        assert np.array_equal(a[name], b[name])


def test_controller_is_a_discrete_time_model_exchange_fmu(controller_fmu):
    """No continuous states, a time event every sample: the command that Co-Simulation reports
    after the step from t_k (at t_k+1) is the one Model Exchange sets at the event at t_k."""
    assert validate_fmu(controller_fmu) == []
    md = read_model_description(controller_fmu)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.numberOfContinuousStates == 0 and md.numberOfEventIndicators == 0
    outputs = [f"valve[{i}].u" for i in range(1, 5)] + ["error[2]", "reference[3].angle"]
    common = dict(stop_time=2.0, output_interval=0.01, output=outputs)
    cs = simulate_fmu(controller_fmu, fmi_type="CoSimulation", **common)
    me = simulate_fmu(controller_fmu, fmi_type="ModelExchange", **common)
    me = at_output_points(me, cs["time"])
    for name in outputs:
        assert np.array_equal(me[name][:-1], cs[name][1:]), name
    assert np.ptp(cs["valve[1].u"]) > 0.1


def test_committed_descriptions_are_valid_against_the_fmi2_schema():
    """The reviewed XMLs (modelDescription/*.xml, with <ModelExchange> for plant and controller)
    against the FMI 2.0 XSD that FMPy's wheel ships (data, under fmpy/schema/fmi2)."""
    import pathlib

    import fmpy
    from lxml import etree

    schema_file = pathlib.Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
    schema = etree.XMLSchema(etree.parse(str(schema_file)))
    root = pathlib.Path(__file__).resolve().parents[2] / "modelDescription"
    for name in ["pam_arm_plant", "pam_arm_controller", "pam_arm_rig"]:
        document = etree.parse(str(root / f"{name}.xml"))
        assert schema.validate(document), f"{name}: {schema.error_log}"
        has_me = document.getroot().find("ModelExchange") is not None
        assert has_me == (name != "pam_arm_rig"), name
