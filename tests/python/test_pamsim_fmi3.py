"""Issue 16, item 4 (the engine side): FMI 3.0 Co-Simulation FMUs run in pamsim.

* The pythonfmu3 FMU of tests/fmus/build_third_party.py alone equals FMPy's simulate_fmu (1e-12
  relative, same grid).
* In an SSP beside the PythonFMU 0.7 FMU (FMI 2.0): FMPy 0.3.32's simulate_ssp loads every
  component as an FMI 2.0 FMU (`FMU2Slave`), so it cannot run an FMI 3.0 component; the system
  is compared component-wise instead: FMPy's own FMU2Slave and FMU3Slave stepped by the loop of
  simulate_ssp (Jacobi, connections starting at 0, SSD order) against pamsim's Jacobi.
* The rig FMU in FMI 3.0 in dist/rig-ilc.ssp against the rig emulator gives the CSV of the FMI
  2.0 rig byte for byte.

The Python FMUs need the venv's libpython preloaded (docs/interop.md)."""

import pathlib
import subprocess
import zipfile

import fmpy
import numpy as np
import pytest

from test_fmi3 import Slave, rig_emulator
from test_pamsim_fmpy import pamsim_binary
from test_pamsim_third_party import pamsim, read

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"
STOP = 0.1
STEP = 0.01
START = {"gain": 3.0, "increment": 2, "big_step": 5, "angle": 1.0, "tick_step": 3}


def test_the_pythonfmu3_sensor_alone_equals_fmpy(third_party_fmus, tmp_path):
    fmu = third_party_fmus["AngleSensor3"]
    out = tmp_path / "pamsim.csv"
    params = [a for n, v in START.items() for a in ("--param", f"AngleSensor3.{n}={v}")]
    code, stdout, stderr = pamsim("run", fmu, "--stop-time", STOP, "--step", STEP, "--algorithm",
                                  "gauss-seidel", "--out", out, *params)
    assert code == 0, stdout + stderr
    header, ours = read(out)
    theirs = fmpy.simulate_fmu(fmu, stop_time=STOP, step_size=STEP, output_interval=STEP,
                               start_values=START)
    assert ours.shape[0] == len(theirs), (ours[:, 0], theirs["time"])
    np.testing.assert_allclose(ours[:, 0], theirs["time"], rtol=1e-12, atol=1e-15)
    compared = []
    for column, title in enumerate(header[1:], start=1):
        variable = title.split(".", 1)[1]
        if variable in theirs.dtype.names:
            np.testing.assert_allclose(ours[:, column], theirs[variable].astype(float), rtol=1e-12,
                                       err_msg=variable)
            compared.append(variable)
    # Float64, Int32, Int64, UInt64, Boolean and Enumeration outputs.
    assert {"measured", "samples", "big", "ticks", "saturated", "mode_out"} <= set(compared), compared
    assert ours[-1, header.index("AngleSensor3.big")] == 50.0, "Int64 parameter applied"


class Component(Slave):
    """One FMU of the component-wise reference, stepped by FMPy (test_fmi3.py's Slave), with
    get/set by each variable's own type."""

    GET2 = {"Real": "getReal", "Integer": "getInteger", "Enumeration": "getInteger", "Boolean": "getBoolean"}
    GET3 = {"Float64": "getFloat64", "Int32": "getInt32", "Int64": "getInt64", "UInt64": "getUInt64",
            "Enumeration": "getInt64", "Boolean": "getBoolean"}

    def __init__(self, name, path):
        super().__init__(path, name)
        self.name = name
        self.variables = {v.name: v for v in self.md.modelVariables}

    def get(self, name):
        v = self.variables[name]
        getter = (self.GET3 if self.fmi3 else self.GET2)[v.type]
        return float(getattr(self.fmu, getter)([v.valueReference])[0])

    def set(self, name, value):
        v = self.variables[name]
        setter = (self.GET3 if self.fmi3 else self.GET2)[v.type].replace("get", "set")
        cast = bool if v.type == "Boolean" else (float if v.type in ("Real", "Float64") else int)
        getattr(self.fmu, setter)([v.valueReference], [cast(value)])

    def outputs(self):
        return [v.name for v in self.md.modelVariables
                if v.causality == "output" and v.type not in ("String", "Binary")]


def fmpy_jacobi(fmus, connections, steps):
    """simulate_ssp's loop (FMPy 0.3.32) over FMU2Slave and FMU3Slave: every connection carries 0
    into the first step; each step sets the inputs from the values after the previous step, steps
    every component in order, then reads the outputs. The rows after each step, by column name."""
    components = [Component(name, path) for name, path in fmus]
    by_name = {c.name: c for c in components}
    carried = {c: 0.0 for c in connections}
    rows = []
    for n in range(steps):
        for (start, output, end, input_), value in carried.items():
            by_name[end].set(input_, value)
        for c in components:
            c.fmu.doStep(currentCommunicationPoint=n * STEP, communicationStepSize=STEP)
        rows.append({f"{c.name}.{o}": c.get(o) for c in components for o in c.outputs()})
        carried = {k: by_name[k[0]].get(k[1]) for k in connections}
    for c in components:
        c.close()
    return rows


def test_the_pythonfmu3_sensor_beside_an_fmi2_fmu_in_an_ssp_equals_fmpy_component_wise(third_party_fmus, tmp_path):
    """sensor (PythonFMU, FMI 2.0) measured -> sensor3 (pythonfmu3, FMI 3.0) angle, and back
    sensor3.samples (Int32) -> sensor.step_input (Integer): a Real and an integer connection across
    the standards."""
    fmus = [("sensor", third_party_fmus["AngleSensor"]), ("sensor3", third_party_fmus["AngleSensor3"])]
    connections = [("sensor", "measured", "sensor3", "angle"), ("sensor3", "samples", "sensor", "step_input")]
    ssp = tmp_path / "mixed.ssp"
    args = ["ssp", "create", ssp, "--stop-time", STOP, "--step", STEP]
    for name, path in fmus:
        args += ["--fmu", f"{name}={path}"]
    for start, output, end, input_ in connections:
        args += ["--connect", f"{start}.{output}:{end}.{input_}"]
    code, stdout, stderr = pamsim(*args)
    assert code == 0, stdout + stderr
    out = tmp_path / "pamsim.csv"
    code, stdout, stderr = pamsim("run", ssp, "--algorithm", "jacobi", "--out", out)
    assert code == 0, stdout + stderr
    header, ours = read(out)
    theirs = fmpy_jacobi(fmus, connections, round(STOP / STEP))
    assert ours.shape[0] == len(theirs) + 1
    compared = 0
    for column, title in enumerate(header[1:], start=1):
        if title in theirs[0]:
            expected = np.array([row[title] for row in theirs])
            np.testing.assert_allclose(ours[1:, column], expected, rtol=1e-12, atol=1e-300, err_msg=title)
            compared += 1
    assert compared >= 8, header
    assert np.any(ours[1:, header.index("sensor3.measured")] != 0), "the connection carried values"


def with_fmi3(ssp, component, out):
    """`ssp` with resources/<component>.fmu replaced by dist/fmi3/pam_arm_<component>.fmu."""
    with zipfile.ZipFile(ssp) as source, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as target:
        for info in source.infolist():
            data = source.read(info.filename)
            if info.filename == f"resources/{component}.fmu":
                data = (DIST / "fmi3" / f"pam_arm_{component}.fmu").read_bytes()
            target.writestr(info.filename, data)
    return out


def test_the_fmi3_rig_in_rig_ilc_gives_the_fmi2_rigs_csv(tmp_path):
    shipped = DIST / "rig-ilc.ssp"
    if not shipped.is_file() or not (DIST / "fmi3" / "pam_arm_rig.fmu").is_file():
        pytest.skip("dist/ not built (scripts/build-fmus)")
    systems = {"fmi2": shipped, "fmi3": with_fmi3(shipped, "rig", tmp_path / "rig3.ssp")}
    csv = {}
    for name, system in systems.items():
        with rig_emulator() as address:
            csv[name] = tmp_path / f"{name}.csv"
            done = subprocess.run([pamsim_binary(), "run", str(system), "--param", f"rig.rig.address={address}",
                                   "--stop-time", "3", "--out", str(csv[name]), "--no-progress"],
                                  capture_output=True, text=True, timeout=300)
            assert done.returncode == 0, done.stdout + done.stderr
    assert csv["fmi2"].read_bytes() == csv["fmi3"].read_bytes()
    header, rows = read(csv["fmi3"])
    assert rows.shape[0] == 301 and np.any(rows[-1, 1:] != rows[0, 1:]), "the arm moved"


def build_fmi3_me_fmu(model, out_dir):
    """tests/c/<model>.c and <model>.xml as an FMI 3.0 FMU (binaries/x86_64-linux)."""
    from test_pamsim_fmpy import C_DIR
    library = out_dir / f"{model}.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O2", str(C_DIR / f"{model}.c"), "-o", str(library)], check=True)
    fmu = out_dir / f"{model}.fmu"
    with zipfile.ZipFile(fmu, "w") as archive:
        archive.write(C_DIR / f"{model}.xml", "modelDescription.xml")
        archive.write(library, f"binaries/x86_64-linux/{model}.so")
    return fmu


@pytest.mark.parametrize("tolerance", ["1e-6", "1e-8"])
def test_the_fmi3_bouncing_ball_in_model_exchange_bounces_where_cvode_puts_it(tmp_path, tolerance):
    """FMI 3.0 Model Exchange (tests/c/bouncingball3.c, the FMI 2.0 double's model): pamsim's
    integrator against FMPy's ModelExchange run (CVode, relative tolerance 1e-10), as
    test_pamsim_model_exchange.py does for FMI 2.0: bounce times within 1e-6 s."""
    from test_pamsim_model_exchange import bounce_times, on_grid, run_fmpy, run_pamsim
    fmu = build_fmi3_me_fmu("bouncingball3", tmp_path)
    ours, our_events = run_pamsim(fmu, tmp_path / "bb3.csv", "--tolerance", tolerance)
    theirs, their_events = run_fmpy(fmu, 3.0)
    assert len(our_events) == len(their_events) == len(bounce_times()) == 11
    np.testing.assert_allclose(our_events, their_events, rtol=0, atol=1e-6)
    np.testing.assert_allclose(our_events, bounce_times(), rtol=0, atol=1e-7)
    for name in ["h", "v"]:
        np.testing.assert_allclose(on_grid(ours, theirs, name, "bouncingball3"), theirs[name], rtol=0, atol=1e-6)
