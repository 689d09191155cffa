"""Issue 16, item 3 (the pamsim side): the third-party FMUs of tests/fmus/build_third_party.py run
in pamsim, alone and in an SSP, with results equal to FMPy's simulate_fmu / simulate_ssp on the
same grid (Co-Simulation: 1e-12 relative).

PythonFMU's and pythonfmu3's binaries call into libpython without linking it (they expect to be
loaded into a Python process, as in FMPy): pamsim is run with the venv's libpython preloaded
(LD_PRELOAD), see docs/interop.md. The FMI 3.0 FMU (pythonfmu3) is validated here; its runs,
alone and in an SSP, are compared with FMPy in test_pamsim_fmi3.py."""

import csv
import os
import pathlib
import subprocess
import sysconfig

import fmpy
import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp

from test_pamsim_fmpy import pamsim_binary

STOP = 0.1
STEP = 0.01
PARAMETERS = {"angle": 1.0, "gain": 3.0, "increment": 2}


def python_environment():
    """The environment in which a PythonFMU binary finds the interpreter it calls."""
    library = pathlib.Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("LDLIBRARY")
    env = dict(os.environ, LD_PRELOAD=str(library))
    env["PYTHONHOME"] = sysconfig.get_config_var("prefix")
    return env


def pamsim(*args):
    done = subprocess.run([pamsim_binary(), *map(str, args)], capture_output=True, text=True,
                          env=python_environment(), timeout=300)
    return done.returncode, done.stdout, done.stderr


def read(path):
    with open(path, newline="") as file:
        rows = list(csv.reader(file))
    header = rows[0]
    return header, np.array([[float(v) for v in row] for row in rows[1:]])


@pytest.mark.parametrize("name", ["AngleSensor", "ControllerContainer"])
def test_an_fmi2_third_party_fmu_alone_equals_fmpy(third_party_fmus, name, tmp_path):
    fmu = third_party_fmus[name]
    start = PARAMETERS if name == "AngleSensor" else {}
    out = tmp_path / "pamsim.csv"
    params = [a for n, v in start.items() for a in ("--param", f"{name}.{n}={v}")]
    # Gauss-Seidel's grid is FMPy simulate_fmu's: start + n * step (Jacobi's is simulate_ssp's).
    code, stdout, stderr = pamsim("run", fmu, "--stop-time", STOP, "--step", STEP, "--algorithm",
                                  "gauss-seidel", "--out", out, *params)
    assert code == 0, stdout + stderr
    header, ours = read(out)
    theirs = fmpy.simulate_fmu(fmu, stop_time=STOP, step_size=STEP, output_interval=STEP,
                               start_values=start)
    assert ours.shape[0] == len(theirs), (ours[:, 0], theirs["time"])
    np.testing.assert_allclose(ours[:, 0], theirs["time"], rtol=1e-12, atol=1e-15)
    compared = 0
    for column, title in enumerate(header[1:], start=1):
        variable = title.split(".", 1)[1]
        if variable in theirs.dtype.names:
            np.testing.assert_allclose(ours[:, column], theirs[variable].astype(float), rtol=1e-12,
                                       err_msg=variable)
            compared += 1
    assert compared > 0, header


def test_the_python_sensor_and_the_container_in_an_ssp_equal_fmpy(third_party_fmus, tmp_path):
    """The two FMI 2.0 third-party FMUs side by side in one SSP (the sensor's output feeds the
    container's first Real input), pamsim's Jacobi against FMPy's simulate_ssp."""
    sensor = third_party_fmus["AngleSensor"]
    container = third_party_fmus["ControllerContainer"]
    md = fmpy.read_model_description(container)
    target = next(v.name for v in md.modelVariables if v.causality == "input" and v.type == "Real")
    ssp = tmp_path / "third-party.ssp"
    code, stdout, stderr = pamsim("ssp", "create", ssp, "--fmu", f"sensor={sensor}", "--fmu",
                                  f"container={container}", "--connect", f"sensor.measured:container.{target}",
                                  "--stop-time", STOP, "--step", STEP)
    assert code == 0, stdout + stderr
    out = tmp_path / "pamsim.csv"
    code, stdout, stderr = pamsim("run", ssp, "--out", out)
    assert code == 0, stdout + stderr
    header, ours = read(out)
    theirs = simulate_ssp(str(ssp), stop_time=STOP, step_size=STEP)
    # FMPy's row k holds the values after step k (its start time): pamsim's row k + 1.
    rows = min(len(theirs), ours.shape[0] - 1)
    assert rows >= 10, (ours.shape, len(theirs))
    compared = 0
    for column, title in enumerate(header[1:], start=1):
        if title in theirs.dtype.names:
            np.testing.assert_allclose(ours[1:rows + 1, column], theirs[title][:rows].astype(float),
                                       rtol=1e-12, atol=1e-300, err_msg=title)
            compared += 1
    assert compared > 1, (header, theirs.dtype.names)


def test_the_pythonfmu3_sensor_is_opened_and_instantiated_by_pamsim(third_party_fmus):
    """FMI 3.0: the description read and validated, the x86_64-linux binary checked, loaded and
    instantiated (fmi3InstantiateCoSimulation with its instantiationToken)."""
    code, stdout, stderr = pamsim("validate", third_party_fmus["AngleSensor3"])
    assert code == 0, stdout + stderr
    assert "no problems found" in stdout, stdout
