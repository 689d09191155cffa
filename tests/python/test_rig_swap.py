"""The swap from simulation to the rig: dist/rehab-ilc.ssp (controller + simulated plant) and
dist/rig-ilc.ssp (controller + pam_arm_rig talking DCP to the rig emulator in lock-step mode) give the
same outputs at every step of a full 20-trial ILC run, to 1e-9."""
import pathlib
import subprocess
import time

import numpy as np
import pytest

from test_pamsim_fmpy import pamsim_binary

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = ROOT / "dist"


def read(csv):
    with open(csv) as f:
        header = [name.strip('"') for name in f.readline().strip().split(",")]
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    return {name: data[:, i] for i, name in enumerate(header)}


@pytest.fixture
def emulator():
    # Every intermediate DCP state lasts a while, as on a DCPLib-based rig, but briefly: 60 000 steps
    # pass through COMPUTING and SENDING_D (the default 2 ms would add about 4 minutes).
    rig = subprocess.Popen([pamsim_binary(), "rig", "--bind", "127.0.0.1:0", "--mode", "nrt", "--transition-ms", "0.2"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 10
    address = None
    while time.time() < deadline and address is None:
        line = rig.stdout.readline()
        if "listening on" in line:
            address = line.split("listening on")[1].split()[0]
    if address is None:
        rig.kill()
        pytest.fail("the rig emulator did not start")
    yield address
    rig.kill()
    rig.wait(timeout=10)


def test_rig_ilc_equals_rehab_ilc_over_a_full_ilc_run(emulator, tmp_path):
    for ssp in ("rehab-ilc.ssp", "rig-ilc.ssp"):
        assert (DIST / ssp).exists(), f"dist/{ssp} missing: run scripts/build-fmus"
    sim_csv, rig_csv = tmp_path / "sim.csv", tmp_path / "rig.csv"
    subprocess.run([pamsim_binary(), "run", str(DIST / "rehab-ilc.ssp"), "--out", str(sim_csv), "--no-progress"],
                   check=True, timeout=300)
    subprocess.run([pamsim_binary(), "run", str(DIST / "rig-ilc.ssp"), "--param", f"rig.rig.address={emulator}",
                    "--out", str(rig_csv), "--no-progress"], check=True, timeout=300)
    sim, rig = read(sim_csv), read(rig_csv)
    # 20 trials of 30 s at 0.01 s (Jacobi accumulates time as FMPy does, which may add one step at the end).
    assert len(sim["time"]) == len(rig["time"]) >= 60001
    compared = 0
    for name, values in sim.items():
        other = "rig." + name[len("plant."):] if name.startswith("plant.") else name
        assert other in rig, f"{other} missing in the rig run"
        difference = np.max(np.abs(values - rig[other]))
        assert difference <= 1e-9, f"{name} differs by {difference}"
        compared += 1
    assert compared > 50
    trials = rig["controller.trial"]
    assert trials[-1] == 21


def test_killing_the_emulator_mid_run_ends_the_run_with_an_error_within_the_timeout(tmp_path):
    """SIGKILL of the rig process: pam_arm_rig's doStep times out (rig.timeout = 2 s, one DCP step is
    bounded by two exchanges) and pamsim stops with the FMU's message instead of hanging."""
    rig = subprocess.Popen([pamsim_binary(), "rig", "--bind", "127.0.0.1:0", "--mode", "nrt"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = rig.stdout.readline()
    address = line.split("listening on")[1].split()[0]
    run = subprocess.Popen([pamsim_binary(), "run", str(DIST / "rig-ilc.ssp"), "--param", f"rig.rig.address={address}",
                            "--out", str(tmp_path / "rig.csv"), "--no-progress"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    time.sleep(1.5)
    assert run.poll() is None, "the run is still going when the rig dies"
    rig.kill()
    rig.wait(timeout=10)
    killed_at = time.time()
    output, _ = run.communicate(timeout=30)
    waited = time.time() - killed_at
    print(f"pamsim ended {waited:.2f} s after the kill with exit code {run.returncode}")
    assert run.returncode != 0, output
    assert waited < 2 * 2.0 + 2.0, f"ended {waited:.1f} s after the kill"
    assert "the link to the rig" in output and "timed out" in output, output[-2000:]
