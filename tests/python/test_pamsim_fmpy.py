"""pamsim's Jacobi master against FMPy's simulate_ssp on the same .ssp: same outputs at every step.

FMPy's rows carry the time at the start of a step and the values after it; pamsim's first row is the
start time (values after initialisation) and each next row the time the values hold. So FMPy row k is
compared with pamsim row k + 1. FMPy's simulate_ssp ignores the SSD's ParameterBindings; the
parameters pamsim writes into resources/parameters.ssv are passed to it as `parameter_set`.

The pamsim binary: $PAMSIM, else target/release/pamsim or target/debug/pamsim under
$CARGO_TARGET_DIR or the workspace.
"""
import os
import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

fmpy_ssp = pytest.importorskip("fmpy.ssp.simulation")
from fmpy.ssp.ssd import read_ssv  # noqa: E402
from fmpy.util import read_csv  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
C_DIR = ROOT / "pamsim" / "tests" / "c"
HEADERS = ROOT / "fmi-import" / "c"


def pamsim_binary():
    if os.environ.get("PAMSIM"):
        return os.environ["PAMSIM"]
    roots = [pathlib.Path(os.environ["CARGO_TARGET_DIR"])] if os.environ.get("CARGO_TARGET_DIR") else []
    roots += [ROOT / "target"]
    for root in roots:
        for profile in ["release", "debug"]:
            candidate = root / profile / "pamsim"
            if candidate.is_file():
                return str(candidate)
    pytest.skip("pamsim binary not built")


def build_test_fmu(model, out_dir):
    library = out_dir / f"{model}.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O2", f"-DMODEL_{model.upper()}", "-I", str(HEADERS),
                    str(C_DIR / "test_fmu.c"), "-o", str(library)], check=True)
    fmu = out_dir / f"{model}.fmu"
    with zipfile.ZipFile(fmu, "w") as archive:
        archive.write(C_DIR / f"{model}.xml", "modelDescription.xml")
        archive.write(library, f"binaries/linux64/{model}.so")
    return fmu


def run_both(ssp, stop_time, step, tmp_path):
    csv = tmp_path / "pamsim.csv"
    subprocess.run([pamsim_binary(), "run", str(ssp), "--algorithm", "jacobi", "--stop-time", repr(stop_time),
                    "--step", repr(step), "--out", str(csv), "--no-progress"], check=True)
    ours = read_csv(csv)
    with zipfile.ZipFile(ssp) as archive:
        has_parameters = "resources/parameters.ssv" in archive.namelist()
    parameter_set = read_ssv(str(ssp), resource="resources/parameters.ssv") if has_parameters else None
    theirs = fmpy_ssp.simulate_ssp(str(ssp), stop_time=stop_time, step_size=step, parameter_set=parameter_set)
    return ours, theirs


def assert_same_every_step(ours, theirs):
    # pamsim's grid is start + n h and ends at the stop time (issue 20, finding 6); FMPy accumulates
    # time and may take one step past it (0.1 ten times is 0.9999999999999999 < 1): compare the
    # steps both took.
    steps = len(ours) - 1
    assert len(theirs) in (steps, steps + 1), (len(ours), len(theirs))
    theirs = theirs[:steps]
    np.testing.assert_allclose(ours["time"][1:-1], theirs["time"][1:], rtol=0, atol=1e-9)
    names = [n for n in theirs.dtype.names if n != "time"]
    assert names, "FMPy recorded no connector"
    for name in names:
        np.testing.assert_allclose(ours[name][1:], theirs[name].astype(np.float64), rtol=0, atol=1e-9, err_msg=name)


def test_feedback_loop_of_two_c_fmus_matches_fmpy(tmp_path):
    integrator = build_test_fmu("integrator", tmp_path)
    gain = build_test_fmu("gain", tmp_path)
    ssp = tmp_path / "loop.ssp"
    subprocess.run([pamsim_binary(), "ssp", "create", str(ssp), "--fmu", f"integrator={integrator}", "--fmu", f"gain={gain}",
                    "--connect", "integrator.y:gain.u", "--connect", "gain.y:integrator.u",
                    "--param", "gain.k=-0.7", "--param", "integrator.x0=2"], check=True)
    ours, theirs = run_both(ssp, 3.0, 0.01, tmp_path)
    assert_same_every_step(ours, theirs)
    assert abs(ours["integrator.y"][0] - 2.0) < 1e-12, "parameters reached both masters"


def test_ssd_written_by_pamsim_is_valid_for_fmpy(tmp_path):
    gain = build_test_fmu("gain", tmp_path)
    ssp = tmp_path / "one.ssp"
    subprocess.run([pamsim_binary(), "ssp", "create", str(ssp), "--fmu", f"a={gain}", "--fmu", f"b={gain}",
                    "--connect", "a.y:b.u", "--param", "a.k=3", "--stop-time", "2", "--step", "0.01"], check=True)
    from fmpy.ssp.ssd import read_ssd
    ssd = read_ssd(str(ssp))  # validates against the SSP 1.0 schema
    assert [c.name for c in ssd.system.elements] == ["a", "b"]


REHAB = ROOT / "dist" / "rehab-ilc.ssp"


@pytest.mark.skipif(not REHAB.is_file(), reason="dist/rehab-ilc.ssp not built (scripts/build-fmus)")
def test_rehab_ilc_demo_matches_fmpy_at_every_step(tmp_path):
    """The demo system, shortened to 2 trials (60 s at its 0.01 s step): every connector of plant and
    controller equal to 1e-9 at every step, FMPy given the .ssv's parameters as parameter_set."""
    with zipfile.ZipFile(REHAB) as archive:
        ssd = archive.read("SystemStructure.ssd").decode()
    import re
    assert float(re.search(r'stopTime="([^"]+)"', ssd).group(1)) == 600.0, "20 trials of 30 s"
    step = float(re.search(r'stepSize="([^"]+)"', ssd).group(1))
    assert step == 0.01
    parameters = read_ssv(str(REHAB), resource="resources/parameters.ssv")
    assert {"controller.mode", "controller.trajectory", "controller.ilc.max_trials"} <= {p.name for p in parameters.parameters}, parameters
    ours, theirs = run_both(REHAB, 60.0, step, tmp_path)
    assert_same_every_step(ours, theirs)
    assert "controller.rmse[4]" in theirs.dtype.names and "plant.joint[4].angle" in theirs.dtype.names
    # Both learned the same: the controller's RMSE after trial 1 and the trial counter agree.
    np.testing.assert_array_equal(ours["controller.trial"][1:], theirs["controller.trial"][:len(ours) - 1])
    assert ours["controller.trial"][-1] == 3 and ours["controller.rmse[1]"][-1] > 0
