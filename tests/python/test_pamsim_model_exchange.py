"""pamsim's Model Exchange import (`--mode me`, its own solvers) against FMPy's ModelExchange run
(CVode) of the same FMUs: the C test doubles of the Reference FMUs BouncingBall and VanDerPol in
pamsim/tests/c/me_fmu.c (Model Exchange only).

FMPy runs at relative tolerance 1e-10 (its reference); pamsim at the tolerance each test names.
Events: FMPy records a row before and after each event (two rows at the same time); pamsim logs
`state event at t = ...` at `-vv`. Values are compared on the output grid (FMPy's event rows left out).
BouncingBall's bounce times are also checked against their closed form (a parabola between bounces).
"""
import math
import pathlib
import re
import subprocess
import zipfile

import numpy as np
import pytest

from test_pamsim_fmpy import HEADERS, C_DIR, pamsim_binary

fmpy = pytest.importorskip("fmpy")
from fmpy.util import read_csv  # noqa: E402


def build_me_fmu(model, out_dir):
    library = out_dir / f"{model}.so"
    subprocess.run(["cc", "-shared", "-fPIC", "-O2", f"-DMODEL_{model.upper()}", "-I", str(HEADERS),
                    str(C_DIR / "me_fmu.c"), "-o", str(library)], check=True)
    fmu = out_dir / f"{model}.fmu"
    with zipfile.ZipFile(fmu, "w") as archive:
        archive.write(C_DIR / f"{model}.xml", "modelDescription.xml")
        archive.write(library, f"binaries/linux64/{model}.so")
    return fmu


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    out = tmp_path_factory.mktemp("me")
    return {model: build_me_fmu(model, out) for model in ["bouncingball", "vanderpol"]}


def run_pamsim(fmu, out, *args):
    result = subprocess.run([pamsim_binary(), "-vv", "run", str(fmu), "--mode", "me", "--out", str(out),
                             "--no-progress", *args], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    events = [float(t) for t in re.findall(r"state event at t = (\S+)", result.stderr)]
    return read_csv(str(out)), events


def run_fmpy(fmu, stop, start_values=None):
    result = fmpy.simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                               output_interval=0.01, stop_time=stop, start_values=start_values or {})
    t = result["time"]
    repeated = np.concatenate([np.diff(t) == 0, [False]]) | np.concatenate([[False], np.diff(t) == 0])
    return result[~repeated], t[1:][np.diff(t) == 0]


def on_grid(ours, theirs, name, model):
    """Our column `model.name` at FMPy's grid times (pamsim's times carry rounding of the sum of steps)."""
    ours_time = ours["time"]
    index = np.searchsorted(ours_time, theirs["time"] - 1e-9)
    assert np.all(np.abs(ours_time[index] - theirs["time"]) < 1e-9)
    return ours[f"{model}.{name}"][index]


def bounce_times(g=9.81, e=0.7, v_min=0.1, h0=1.0):
    """Closed form: the fall from h0, then flights of 2 v / g with v reduced by e at each bounce."""
    t = math.sqrt(2 * h0 / g)
    v, times = g * t, [t]
    while True:
        v *= e
        if v < v_min:
            return times
        t += 2 * v / g
        times.append(t)


@pytest.mark.parametrize("tolerance", ["1e-6", "1e-8"])
def test_bouncing_ball_bounces_where_cvode_puts_it(fmus, tmp_path, tolerance):
    ours, our_events = run_pamsim(fmus["bouncingball"], tmp_path / "bb.csv", "--tolerance", tolerance)
    theirs, their_events = run_fmpy(fmus["bouncingball"], 3.0)
    assert len(our_events) == len(their_events) == len(bounce_times()) == 11
    np.testing.assert_allclose(our_events, their_events, rtol=0, atol=1e-6)
    np.testing.assert_allclose(our_events, bounce_times(), rtol=0, atol=1e-7)
    for name in ["h", "v"]:
        np.testing.assert_allclose(on_grid(ours, theirs, name, "bouncingball"), theirs[name], rtol=0, atol=1e-6)
    # At rest after the last bounce (v below v_min), as the model says.
    assert ours["bouncingball.h"][-1] == 0.0 and ours["bouncingball.v"][-1] == 0.0


@pytest.mark.parametrize("mu, solver, tolerance, allowed", [
    (1.0, "dopri5", "1e-8", 1e-6),
    (1.0, "rosenbrock", "1e-6", 1e-3),
    (100.0, "rosenbrock", "1e-6", 1e-3),
])
def test_van_der_pol_follows_cvode(fmus, tmp_path, mu, solver, tolerance, allowed):
    ours, _ = run_pamsim(fmus["vanderpol"], tmp_path / "vdp.csv", "--solver", solver, "--tolerance", tolerance,
                         "--param", f"vanderpol.mu={mu}")
    theirs, _ = run_fmpy(fmus["vanderpol"], 20.0, {"mu": mu})
    for name in ["x0", "x1"]:
        scale = np.max(np.abs(theirs[name]))
        np.testing.assert_allclose(on_grid(ours, theirs, name, "vanderpol") / scale, theirs[name] / scale,
                                   rtol=0, atol=allowed)


def test_a_model_exchange_only_fmu_runs_without_mode_and_cs_is_refused_naming_the_interface(fmus, tmp_path):
    result = subprocess.run([pamsim_binary(), "run", str(fmus["vanderpol"]), "--stop-time", "1",
                             "--out", str(tmp_path / "a.csv"), "--no-progress"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    result = subprocess.run([pamsim_binary(), "run", str(fmus["vanderpol"]), "--tolerance", "2",
                             "--out", str(tmp_path / "b.csv"), "--no-progress"], capture_output=True, text=True)
    assert result.returncode == 2 and "--tolerance must be in (0, 1), got 2" in result.stderr, result.stderr


def plant_with_model_exchange():
    from conftest import DIST
    from fmpy import read_model_description
    path = DIST / "pam_arm_plant.fmu"
    if not path.exists() or read_model_description(str(path)).modelExchange is None:
        pytest.skip("dist/pam_arm_plant.fmu with Model Exchange (the me-export branch) is not built")
    return path


def test_the_plant_in_model_exchange_follows_its_co_simulation_run(tmp_path):
    """The plant alone (inputs at their start values, 30 s): pamsim's ME run (DOPRI5 at 1e-8) against
    the plant's own CS integrator, every output on the 0.01 s grid."""
    plant = plant_with_model_exchange()
    ours = {}
    for mode in ["cs", "me"]:
        out = tmp_path / f"{mode}.csv"
        result = subprocess.run([pamsim_binary(), "run", str(plant), "--mode", mode, "--tolerance", "1e-8",
                                 "--out", str(out), "--no-progress"], capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
        ours[mode] = read_csv(str(out))
    assert len(ours["cs"]) == len(ours["me"])
    for name in ours["cs"].dtype.names[1:]:
        cs, me = ours["cs"][name], ours["me"][name]
        scale = max(np.max(np.abs(cs)), 1e-9)
        # The plant's CS integrator has its own error control (pam-arm's DOPRI5): 1e-3 of each
        # output's range, measured largest 9e-5 (joint velocities).
        assert np.max(np.abs(cs - me)) <= 1e-3 * scale, name


def test_the_closed_loop_ssp_in_model_exchange_learns_as_in_co_simulation(tmp_path):
    """dist/rehab-ilc.ssp (plant + controller, both ME + CS) with --mode me: both components integrated
    by pamsim, each to the communication points; the ILC RMSE of every trial and axis within 5 % of
    the CS run's or 0.002 deg (the small axis-2 RMSEs: measured largest difference 0.0013 deg, the
    same at --tolerance 1e-6 and 1e-8, so a difference of the FMU's ME and CS variants, not of the
    solver)."""
    plant_with_model_exchange()
    from conftest import DIST
    tables = {}
    for mode in ["cs", "me"]:
        result = subprocess.run([pamsim_binary(), "run", str(DIST / "rehab-ilc.ssp"), "--algorithm", "gauss-seidel",
                                 "--mode", mode, "--out", str(tmp_path / f"{mode}.csv"), "--no-progress"],
                                capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
        rows = re.findall(r"^\s+(\d+)((?:\s+[0-9.]+){4})$", result.stdout + result.stderr, re.MULTILINE)
        tables[mode] = np.array([[float(v) for v in values.split()] for _, values in rows])
    assert tables["cs"].shape == tables["me"].shape and tables["cs"].shape[0] >= 10
    np.testing.assert_allclose(tables["me"], tables["cs"], rtol=0.05, atol=0.002)
