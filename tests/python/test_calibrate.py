"""`pamsim calibrate` on synthetic truth, the CI-sized version of examples/calibrate/synthetic.toml
(issue 11 item 4): examples/calibrate/make-synthetic-log makes a 20 s excitation log from a truth
with perturbed [E] parameters and disturbances on; four of the first and the valve dead band are fitted. Noise-free, each is recovered within 5 %;
with sensor noise, each truth lies in its reported 95 % interval (the HAC one, here equal to the
naive one within 30 %: the noise is white). The fitted parameter set is
valid SSV for FMPy and runs in `pamsim run --parameter-set`.
"""
import csv
import pathlib
import subprocess
import sys

import pytest

from conftest import ROOT
from test_pamsim_fmpy import pamsim_binary

SCRIPT = ROOT / "examples" / "calibrate" / "make-synthetic-log"
DURATION = 20.0

# name, lower, upper, log scale, start (None: the datasheet value, the geometric middle)
FITTED = [
    ("axis[2].viscous_friction", 0.1, 0.4, True, None),
    ("axis[4].coulomb_friction", 0.05, 0.2, True, None),
    ("muscle.dead_volume", 1e-5, 4e-5, True, None),
    ("valve.time_constant", 0.001, 0.004, True, None),
    ("valve.dead_band", 0.0, 0.3, False, 0.05),  # a disturbance, off in the datasheet set
]

SIGNALS = [("joint[%d].angle" % i, "angle[%d]" % i, 4e-4) for i in (2, 3, 4)] + [
    ("muscle[%d].%s.pressure" % (i, side), "pressure[%d].%s" % (i, side), 3000.0)
    for i in (2, 3, 4) for side in "ab"
]


def config_text(data):
    """The small config: the four fitted parameters start from the datasheet; the truth's other
    perturbed parameters are given their true values (known here, not fitted)."""
    fitted = {"pam_arm_plant." + name for name, *_ in FITTED}
    known = ", ".join(f'"{name}" = {value!r}' for name, value in truth_values(data).items() if name not in fitted)
    text = f'system = "{ROOT / "dist" / "pam_arm_plant.fmu"}"\n\n[optimizer]\nlhs_samples = 2\nmax_evaluations = 120\n\n'
    for name, lower, upper, log, start in FITTED:
        text += f'[[parameters]]\nname = "pam_arm_plant.{name}"\nlower = {lower!r}\nupper = {upper!r}\nlog = {str(log).lower()}\n'
        text += f'start = {start!r}\n\n' if start is not None else '\n'
    text += (f'[[experiments]]\nname = "excitation"\ninput = "{data / "excitation-input.csv"}"\n'
             f'measured = "{data / "measured-clean.csv"}"\nstop_time = {DURATION!r}\nstep = 0.01\n'
             f'parameters = {{ "pam_arm_plant.sensor_noise" = false, {known} }}\n\n')
    for model, measured, scale in SIGNALS:
        text += f'[[experiments.signals]]\nmodel = "pam_arm_plant.{model}"\nmeasured = "{measured}"\nscale = {scale!r}\n\n'
    return text


def truth_values(data):
    import xml.etree.ElementTree as ET
    values = {}
    namespace = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"
    for parameter in ET.parse(data / "truth.ssv").getroot().iter(namespace + "Parameter"):
        values[parameter.get("name")] = float(next(iter(parameter)).get("value"))
    return values


def fitted_rows(out):
    with open(out / "parameters.csv") as f:
        return {row["name"]: row for row in csv.DictReader(f)}


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory, plant_fmu):
    work = tmp_path_factory.mktemp("calibrate")
    data = work / "data"
    subprocess.run([sys.executable, str(SCRIPT), "--out-dir", str(data), "--duration", repr(DURATION),
                    "--pamsim", pamsim_binary(), "--fmu", plant_fmu], check=True)
    config = work / "synthetic-small.toml"
    config.write_text(config_text(data))
    return work, data, config


def calibrate(config, out, *extra):
    result = subprocess.run([pamsim_binary(), "calibrate", str(config), "--out-dir", str(out), "--no-progress",
                             *extra], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr + result.stdout
    return fitted_rows(out)


def test_noise_free_log_recovers_each_parameter_within_5_percent(synthetic):
    work, data, config = synthetic
    truth = truth_values(data)
    rows = calibrate(config, work / "clean")
    for name, *_ in FITTED:
        full = "pam_arm_plant." + name
        fitted = float(rows[full]["fitted"])
        assert abs(fitted - truth[full]) <= 0.05 * truth[full], (full, fitted, truth[full])


def test_noisy_log_has_each_truth_in_its_95_percent_interval(synthetic):
    work, data, config = synthetic
    truth = truth_values(data)
    rows = calibrate(config, work / "noisy", "--data", f"excitation={data / 'measured-noisy.csv'}")
    for name, *_ in FITTED:
        full = "pam_arm_plant." + name
        low, high = float(rows[full]["ci95_low"]), float(rows[full]["ci95_high"])
        assert low <= truth[full] <= high, (full, low, high, truth[full])
        # the interval is informative, not the whole search range
        assert high - low < 0.5 * truth[full], (full, low, high)
        # the sensor noise is white at the 10 ms grid, so the HAC (autocorrelation-consistent)
        # standard error agrees with the naive one; the simultaneous interval is the wider one
        hac, naive = float(rows[full]["standard_error"]), float(rows[full]["naive_standard_error"])
        assert 0.7 < hac / naive < 1.3, (full, hac, naive)
        assert float(rows[full]["simultaneous95_low"]) < low and high < float(rows[full]["simultaneous95_high"])


def test_fitted_parameter_set_is_read_by_fmpy_and_pamsim(synthetic, plant_fmu, tmp_path):
    from fmpy.ssp.ssd import read_ssv
    work, data, config = synthetic
    out = work / "clean"
    if not (out / "fitted.ssv").exists():
        calibrate(config, out)
    parameters = read_ssv(str(out / "fitted.ssv"))
    names = {p.name for p in parameters.parameters}
    assert names == {"pam_arm_plant." + name for name, *_ in FITTED}
    result = subprocess.run([pamsim_binary(), "run", plant_fmu, "--parameter-set", str(out / "fitted.ssv"),
                             "--stop-time", "0.1", "--step", "0.01", "--no-progress"],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def test_a_missing_measured_column_is_named(synthetic, tmp_path):
    work, data, config = synthetic
    broken = tmp_path / "broken.csv"
    with open(data / "measured-clean.csv") as f:
        broken.write_text(f.read().replace('"angle[3]"', '"angle_3"', 1))
    result = subprocess.run([pamsim_binary(), "calibrate", str(config), "--out-dir", str(tmp_path / "out"),
                             "--data", f"excitation={broken}"], capture_output=True, text=True)
    assert result.returncode == 2
    assert "angle[3]" in result.stderr and "broken.csv" in result.stderr, result.stderr
