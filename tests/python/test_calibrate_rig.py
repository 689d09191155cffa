"""The rig owner's workflow of docs/calibrate.md (issue 11 item 5), via examples/calibrate/rig-workflow:
the emulated rig with hidden parameters (`pamsim rig --parameter-set truth.ssv`) is logged through
dist/rig-ilc.ssp, the plant of dist/rehab-ilc.ssp is calibrated from the log, and the calibrated plant
predicts a held-out experiment (rehabilitation trajectory 2, not in the log) within twice the sensor
noise on every axis, no worse overall than the datasheet plant."""
import json
import subprocess
import sys

from conftest import DIST, ROOT
from test_pamsim_fmpy import pamsim_binary


def test_calibrated_plant_predicts_a_held_out_rig_experiment_within_twice_the_noise(tmp_path):
    for ssp in ("rehab-ilc.ssp", "rig-ilc.ssp"):
        assert (DIST / ssp).exists(), f"dist/{ssp} missing: run scripts/build-fmus"
    subprocess.run([sys.executable, str(ROOT / "examples" / "calibrate" / "rig-workflow"), "--out-dir", str(tmp_path),
                    "--stop-time", "30", "--pamsim", pamsim_binary(), "--dist", str(DIST)],
                   check=True, timeout=600, stdout=subprocess.DEVNULL)
    summary = json.loads((tmp_path / "summary.json").read_text())
    noise = summary["noise_std_rad"]
    calibrated, datasheet = summary["calibrated_rms_error_rad"], summary["datasheet_rms_error_rad"]
    for axis, error in enumerate(calibrated, start=1):
        assert error <= 2 * noise, (axis, error, noise)
    assert sum(e * e for e in calibrated) <= sum(e * e for e in datasheet), (calibrated, datasheet)
    assert (tmp_path / "calibration" / "fitted.ssv").exists()
