"""The FMI 3.0 FMUs (dist/fmi3/, the same shared library as the FMI 2.0 ones): their descriptions are valid
against the standards' XSD schemas (both standards, golden files and archives), fmpy.validation finds no
problem, and FMPy runs each of them with results equal to the FMI 2.0 FMU's bit for bit in Co-Simulation."""
import contextlib
import os
import pathlib
import subprocess
import time
import zipfile

import fmpy
import lxml.etree as etree
import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from test_pamsim_fmpy import pamsim_binary

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"
GOLDEN = ROOT / "modelDescription"
SCHEMA = pathlib.Path(fmpy.__file__).parent / "schema"
FMUS = ["pam_arm_plant", "pam_arm_controller", "pam_arm_rig"]


def fmu(name, standard):
    path = DIST / ("fmi3" if standard == 3 else "") / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run scripts/build-fmus first")
    return str(path)


@pytest.fixture(scope="module")
def schemas():
    return {
        "2.0": etree.XMLSchema(etree.parse(str(SCHEMA / "fmi2" / "fmi2ModelDescription.xsd"))),
        "3.0": etree.XMLSchema(etree.parse(str(SCHEMA / "fmi3" / "fmi3ModelDescription.xsd"))),
    }


def schema_problems(schemas, xml_bytes):
    document = etree.fromstring(xml_bytes)
    schema = schemas[document.get("fmiVersion")]
    schema.validate(document)
    return [f"line {e.line}: {e.message}" for e in schema.error_log]


@pytest.mark.parametrize("name", FMUS)
@pytest.mark.parametrize("standard", [2, 3])
def test_archived_description_is_valid_against_the_xsd(schemas, name, standard):
    with zipfile.ZipFile(fmu(name, standard)) as archive:
        xml = archive.read("modelDescription.xml")
        platform = "x86_64-linux" if standard == 3 else "linux64"
        assert f"binaries/{platform}/{name}.so" in archive.namelist()
    assert etree.fromstring(xml).get("fmiVersion") == f"{standard}.0"
    assert schema_problems(schemas, xml) == []


@pytest.mark.parametrize("path", sorted(GOLDEN.glob("*.xml")) + sorted((GOLDEN / "fmi3").glob("*.xml")),
                         ids=lambda p: f"{p.parent.name}/{p.name}")
def test_golden_description_is_valid_against_the_xsd(schemas, path):
    assert schema_problems(schemas, path.read_bytes()) == []


def test_the_xsd_check_can_fail(schemas):
    """A unit exponent spelt as fmi-schema 0.8 writes it (`a`, not `A`) is refused: the check is real."""
    xml = (GOLDEN / "fmi3" / "pam_arm_plant.xml").read_bytes().replace(b' A="-1"', b' a="-1"', 1)
    assert any("'a'" in p for p in schema_problems(schemas, xml))


@pytest.mark.parametrize("name", FMUS)
def test_validate_fmu_finds_no_problem_in_the_fmi3_fmu(name):
    assert validate_fmu(fmu(name, 3)) == []


@pytest.mark.parametrize("name", FMUS)
def test_same_variables_in_both_standards(name):
    md2, md3 = read_model_description(fmu(name, 2)), read_model_description(fmu(name, 3))
    v2 = {v.name: v for v in md2.modelVariables}
    v3 = {v.name: v for v in md3.modelVariables}
    # FMI 3.0 declares the event indicators of Model Exchange as variables (FMI 2.0 by their number).
    indicators = {f"event_indicator[{k}]" for k in range(1, md2.numberOfEventIndicators + 1)}
    assert {u.variable.name for u in md3.eventIndicators} == indicators
    assert set(v3) == set(v2) | {"time"} | indicators
    assert v3["time"].causality == "independent" and v3["time"].valueReference == 0
    kinds = {"Real": "Float64", "Integer": "Int32", "Enumeration": "Enumeration", "Boolean": "Boolean",
             "String": "String"}
    def unit(w):  # FMI 3.0: through the declared Float64Type, as the Reference FMUs give units
        return (w.unit or (w.declaredType.unit if w.declaredType else None),
                w.displayUnit or (w.declaredType.displayUnit if w.declaredType else None))

    for n, v in v2.items():
        w = v3[n]
        assert (kinds[v.type], v.causality, v.variability, v.start, (v.unit, v.displayUnit), v.min, v.max) == \
               (w.type, w.causality, w.variability, w.start, unit(w), w.min, w.max), n
    assert md3.coSimulation.hasEventMode is False


def test_plant_runs_bit_identically_in_both_standards():
    """A valve step that drives joint 2 into its upper end stop, then back: every output at every point."""
    t = np.arange(0.0, 8.01, 0.5)
    signals = np.zeros(len(t), dtype=[("time", np.float64)] + [(f"valve[{i}].u", np.float64) for i in range(1, 5)])
    signals["time"] = t
    for i in range(1, 5):
        signals[f"valve[{i}].u"] = 5.0
    signals["valve[2].u"] = np.where((t >= 0.5) & (t < 6.0), 10.0, 3.0)
    results = [simulate_fmu(fmu("pam_arm_plant", s), fmi_type="CoSimulation", stop_time=8.0,
                            output_interval=0.01, input=signals) for s in (2, 3)]
    fmi2, fmi3 = results
    assert fmi2.dtype.names == fmi3.dtype.names and len(fmi2) == len(fmi3) == 801
    for column in fmi2.dtype.names:
        assert np.array_equal(fmi2[column], fmi3[column]), column
    stop = read_model_description(fmu("pam_arm_plant", 2))
    upper = float(next(v.start for v in stop.modelVariables if v.name == "axis[2].angle_max"))
    assert fmi2["joint[2].angle"].max() > upper - 0.05, "the run reaches the end stop"


class Slave:
    """One CS instance of either standard, with name-based access to Real/Float64 variables."""

    def __init__(self, path, name, **start):
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmi3 = self.md.fmiVersion.startswith("3")
        cls = FMU3Slave if self.fmi3 else FMU2Slave
        self.fmu = cls(guid=self.md.guid, unzipDirectory=extract(path),
                       modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        for key, value in start.items():
            if isinstance(value, str):
                self.fmu.setString([self.vr[key]], [value])
            else:
                self.set([key], [value])
        self.fmu.exitInitializationMode()

    def get(self, names):
        vrs = [self.vr[n] for n in names]
        return self.fmu.getFloat64(vrs) if self.fmi3 else self.fmu.getReal(vrs)

    def set(self, names, values):
        vrs = [self.vr[n] for n in names]
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(vrs, list(values))

    def step(self, t, h):
        self.fmu.doStep(t, h)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


ANGLES = [f"joint[{i}].angle" for i in range(1, 5)]
VALVES = [f"valve[{i}].u" for i in range(1, 5)]


def closed_loop(standard, steps, plant="pam_arm_plant", **plant_start):
    """Controller and plant (or rig) stepped together; the valve commands and angles at every step."""
    plant = Slave(fmu(plant, standard), "plant", **plant_start)
    controller = Slave(fmu("pam_arm_controller", standard), "controller")
    history = []
    for k in range(steps):
        t = k * 0.01
        controller.set(ANGLES, plant.get(ANGLES))
        controller.step(t, 0.01)
        valves = controller.get(VALVES)
        plant.set(VALVES, valves)
        plant.step(t, 0.01)
        history.append(list(valves) + list(plant.get(ANGLES)) + list(controller.get([f"rmse[{i}]" for i in range(1, 5)])))
    trial = (controller.fmu.getInt32 if standard == 3 else controller.fmu.getInteger)([controller.vr["trial"]])[0]
    plant.close()
    controller.close()
    return np.array(history), trial


def test_controller_and_plant_run_bit_identically_in_both_standards():
    """Two ILC trials of rehabilitation trajectory 1 (30 s each): every command, angle and RMSE."""
    (fmi2, trial2), (fmi3, trial3) = closed_loop(2, 6000), closed_loop(3, 6000)
    assert trial2 == trial3 == 3
    assert np.array_equal(fmi2, fmi3)
    assert np.all(fmi2[-1, 8:] < fmi2[2999, 8:]), "the second trial is better: ILC learns"


@contextlib.contextmanager
def rig_emulator():
    rig = subprocess.Popen([pamsim_binary(), "rig", "--bind", "127.0.0.1:0", "--mode", "nrt",
                            "--transition-ms", "0.2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline, address = time.time() + 10, None
        while time.time() < deadline and address is None:
            line = rig.stdout.readline()
            if "listening on" in line:
                address = line.split("listening on")[1].split()[0]
        if address is None:
            pytest.fail("the rig emulator did not start")
        yield address
    finally:
        rig.kill()
        rig.wait(timeout=10)


def test_rig_runs_bit_identically_in_both_standards():
    """The controller with the rig FMU against a fresh emulator, 300 steps, in each standard."""
    runs = []
    for standard in (2, 3):
        with rig_emulator() as address:
            history, _ = closed_loop(standard, 300, plant="pam_arm_rig", **{"rig.address": address})
            runs.append(history)
    assert np.array_equal(runs[0], runs[1])
    assert np.any(runs[0][:, 4:8] != runs[0][0, 4:8]), "the arm moved"


def test_fmu_state_restores_and_serializes_exactly_in_fmi3():
    plant = Slave(fmu("pam_arm_plant", 3), "plant")
    plant.set(["valve[2].u"], [8.0])
    for k in range(50):
        plant.step(k * 0.01, 0.01)
    state = plant.fmu.getFMUState()
    serialized = plant.fmu.serializeFMUState(state)
    first = []
    for k in range(50, 100):
        plant.step(k * 0.01, 0.01)
        first.append(plant.get(ANGLES))
    plant.fmu.setFMUState(plant.fmu.deserializeFMUState(serialized))
    again = []
    for k in range(50, 100):
        plant.step(k * 0.01, 0.01)
        again.append(plant.get(ANGLES))
    assert first == again
    assert plant.fmu.getFloat64([0]) == [1.0], "value reference 0 is time"
    plant.fmu.freeFMUState(state)
    plant.close()


def test_wrong_type_and_event_mode_are_refused_with_a_message():
    messages = []

    def log(environment, status, category, message):
        messages.append((status, message.decode()))

    md = read_model_description(fmu("pam_arm_controller", 3))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU3Slave(guid=md.guid, unzipDirectory=extract(fmu("pam_arm_controller", 3)),
                      modelIdentifier="pam_arm_controller", instanceName="c")
    with pytest.raises(Exception):
        slave.instantiate(eventModeUsed=True, logMessage=log)
    assert any("hasEventMode" in m for _, m in messages), messages
    slave.instantiate(logMessage=log)
    slave.enterInitializationMode(startTime=0.0)
    with pytest.raises(Exception):
        slave.getFloat64([vr["mode"]])
    assert any(f"value reference {vr['mode']} is the Enumeration variable mode, not Float64" in m
               for _, m in messages), messages
    assert slave.getInt64([vr["mode"]]) == [3]
    with pytest.raises(Exception):
        slave.enterEventMode()
    slave.freeInstance()
