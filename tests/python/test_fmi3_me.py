"""FMI 3.0 Model Exchange of the plant and the controller (issue 17, dist/fmi3/, the same shared library
as the FMI 2.0 FMUs): `<ModelExchange>` beside `<CoSimulation>`, valid against FMPy's copy of the FMI 3.0
XSD and clean in fmpy.validation; FMPy's CVode on the FMI 3.0 plant agrees with its own Co-Simulation
run through a valve step and an end-stop strike to the tolerance the FMI 2.0 test derives
(test_model_exchange.py: 2e-6 rad), and gives the FMI 2.0 Model Exchange run's results bit for bit (the
same right-hand side, the same solver, FMPy's same calls under the other standard's names).
The closed loop (plant + controller, both Model Exchange, FMI 3.0) is in test_closed_loop_me.py."""
import ctypes
import zipfile

import lxml.etree as etree
import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from test_fmi3 import fmu, schema_problems, schemas  # noqa: F401 (schemas is a fixture)
from test_model_exchange import (ANGLES, CVODE_RTOL, TOLERANCE_RAD, at_output_points, run_both,
                                 valve_step)

PLANT, CONTROLLER = "pam_arm_plant", "pam_arm_controller"


def test_plant_and_controller_declare_model_exchange_beside_co_simulation(schemas):  # noqa: F811
    for name, states, indicators in [(PLANT, 26, 20), (CONTROLLER, 0, 0)]:
        path = fmu(name, 3)
        with zipfile.ZipFile(path) as archive:
            assert schema_problems(schemas, archive.read("modelDescription.xml")) == []
        assert validate_fmu(path) == []
        md = read_model_description(path)
        assert md.fmiVersion == "3.0"
        assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == name
        assert md.numberOfContinuousStates == states, name
        assert md.numberOfEventIndicators == indicators, name
    md = read_model_description(fmu(PLANT, 3))
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states[:4] == ANGLES
    assert "valve[1].spool" in states and "muscle[4].b.hysteresis" in states
    with zipfile.ZipFile(fmu(PLANT, 3)) as archive:  # FMPy 0.3.32 reads FMI 2.0's attribute name
        root = etree.fromstring(archive.read("modelDescription.xml"))
    assert root.find("ModelExchange").get("providesDirectionalDerivatives") == "true"
    initial = {u.variable.name for u in md.initialUnknowns}
    assert set(states) <= initial and {d.variable.name for d in md.derivatives} <= initial
    # The rig stays Co-Simulation only (a real-time link).
    assert read_model_description(fmu("pam_arm_rig", 3)).modelExchange is None


def test_fmi3_cvode_agrees_with_fmi3_co_simulation_and_equals_fmi2_model_exchange():
    plant3, plant2 = fmu(PLANT, 3), fmu(PLANT, 2)
    md = read_model_description(plant3)
    lower = next(float(v.start) for v in md.modelVariables if v.name == "axis[3].angle_min")
    cs, me = run_both(plant3, 4.0, valve_step(4.0))
    assert cs["joint[3].angle"].min() < lower - 1e-3  # the end-stop strike happened
    for name in ANGLES:
        assert np.ptp(cs[name]) > 0.1, name
        difference = np.abs(cs[name] - me[name]).max()
        assert difference <= TOLERANCE_RAD, f"{name}: CVode and CS differ by {difference:.3g} rad"
    # Every recorded row (events included) equals the FMI 2.0 Model Exchange run's.
    common = dict(stop_time=4.0, output_interval=0.01, input=valve_step(4.0), output=ANGLES,
                  fmi_type="ModelExchange", solver="CVode", relative_tolerance=CVODE_RTOL)
    me3, me2 = simulate_fmu(plant3, **common), simulate_fmu(plant2, **common)
    assert np.array_equal(me3["time"], me2["time"])
    for name in ANGLES:
        assert np.array_equal(me3[name], me2[name]), name


def test_fmi3_controller_is_a_discrete_time_model_exchange_fmu():
    """No continuous states, a time event every sample: the command Co-Simulation reports after the
    step from t_k (at t_k+1) is the one Model Exchange sets at the event at t_k, as in FMI 2.0."""
    controller = fmu(CONTROLLER, 3)
    outputs = [f"valve[{i}].u" for i in range(1, 5)] + ["error[2]", "reference[3].angle"]
    common = dict(stop_time=2.0, output_interval=0.01, output=outputs)
    cs = simulate_fmu(controller, fmi_type="CoSimulation", **common)
    me = at_output_points(simulate_fmu(controller, fmi_type="ModelExchange", **common), cs["time"])
    for name in outputs:
        assert np.array_equal(me[name][:-1], cs[name][1:]), name
    assert np.ptp(cs["valve[1].u"]) > 0.1


def test_fmi3_model_exchange_reads_event_indicators_as_variables():
    """FMI 3.0 declares event indicators as variables (ModelStructure/EventIndicator): reading them
    with fmi3GetFloat64 gives what fmi3GetEventIndicators gives."""
    from test_closed_loop_me import Fmu

    plant = Fmu(fmu(PLANT, 3), "plant", model_exchange=True)
    plant.initialize()
    md = plant.md
    indicators = [u.variable.name for u in md.eventIndicators]
    assert indicators[0] == "event_indicator[1]" and len(indicators) == 20
    direct = np.zeros(20)
    plant.fmu.getEventIndicators(direct.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), 20)
    assert np.array_equal(np.array(plant.reals(indicators)), direct)
    assert np.all(np.isfinite(direct)) and np.any(direct != 0)
    plant.close()
